// The matrices of a discretized structure after elimination of fixed dofs, shared by beams and
// plane-strain meshes: M q'' + K q = L f on the free dofs (thesis A eq. (3-1)).
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <utility>
#include <vector>

namespace ew::structure {

using SparseMatrix = Eigen::SparseMatrix<double>;  // column-major, int indices
using Triplets = std::vector<Eigen::Triplet<double>>;

struct AssembledModel {
  AssembledModel() = default;
  AssembledModel(const AssembledModel&) = default;
  AssembledModel& operator=(const AssembledModel&) = default;
  // Eigen 3.4's SparseMatrix has no move operations (moving it copies every entry, 50 MB for the
  // 201 × 401 block), so the moves swap the matrices.
  AssembledModel(AssembledModel&& other) noexcept { *this = std::move(other); }
  AssembledModel& operator=(AssembledModel&& other) noexcept {
    K.swap(other.K);
    M.swap(other.M);
    free_dofs = std::move(other.free_dofs);
    full_to_free = std::move(other.full_to_free);
    mass = other.mass;
    return *this;
  }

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

/// Σₑ Lₑᵀ A Lₑ for elements that all have the same element matrix A (k × k, e.g. the Q4
/// rectangles of a uniform grid), assembled straight into compressed column storage:
/// `element_dofs` holds k free indices per element (−1: a fixed dof, skipped). The pattern is
/// computed first, then the entries are summed in element order, which gives the same values
/// (bit for bit) as setFromTriplets on the element triplets without storing them (16 bytes per
/// entry; 5 M triplets for K of the 201 × 401 block). `skip_zero_entries`: local entries with
/// A(r, c) = 0 are left out of the pattern.
SparseMatrix AssembleIdenticalElements(long n, const std::vector<long>& element_dofs,
                                       const Eigen::MatrixXd& A, bool skip_zero_entries);

/// Builds the free-dof matrices from full-numbering triplets. `fixed[d]` marks constrained dofs;
/// dofs that no triplet touches (nodes inside a hole) are removed too, since they carry neither
/// mass nor stiffness.
AssembledModel EliminateDofs(long n_full, const Triplets& K, const Triplets& M,
                             const std::vector<bool>& fixed, double mass);

}  // namespace ew::structure
