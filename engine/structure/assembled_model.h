// The matrices of a discretized structure after elimination of fixed dofs, shared by beams and
// plane-strain meshes: M q'' + K q = L f on the free dofs (thesis A eq. (3-1)).
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <vector>

namespace ew::structure {

using SparseMatrix = Eigen::SparseMatrix<double>;  // column-major, int indices
using Triplets = std::vector<Eigen::Triplet<double>>;

struct AssembledModel {
  SparseMatrix K;  // n_free × n_free, symmetric positive semi-definite
  SparseMatrix M;  // n_free × n_free, symmetric positive definite
  std::vector<long> free_dofs;     // full-numbering index of each free dof
  std::vector<long> full_to_free;  // free index of every full dof, −1 where fixed or unused
  double mass = 0.0;               // total mass of the structure (kg)

  long size() const { return K.rows(); }
  /// Free index of full dof `dof`, or −1 if that dof is fixed.
  long FreeIndex(long dof) const { return full_to_free.at(dof); }
};

/// Free numbering from the full one: dof d is free when used[d] and not fixed[d]. Fills
/// free_dofs and full_to_free of `model` (matrices left empty).
void NumberFreeDofs(const std::vector<bool>& used, const std::vector<bool>& fixed,
                    AssembledModel& model);

/// Builds the free-dof matrices from full-numbering triplets. `fixed[d]` marks constrained dofs;
/// dofs that no triplet touches (nodes inside a hole) are removed too, since they carry neither
/// mass nor stiffness.
AssembledModel EliminateDofs(long n_full, const Triplets& K, const Triplets& M,
                             const std::vector<bool>& fixed, double mass);

}  // namespace ew::structure
