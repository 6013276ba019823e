// Supernodal sparse Cholesky factorization A = P' L Lᵀ P of a symmetric positive definite matrix,
// multifrontal, with the dense work (LLᵀ of each supernode's diagonal block, triangular solve,
// rank update) done by Eigen's blocked dense kernels. Built everywhere (native and WASM); it is
// the shift-invert factorization of engine/modal (K − σM, σ < 0).
//
// Symbolic analysis: elimination tree of the permuted matrix, postorder, column counts,
// fundamental supernodes, then relaxed amalgamation (small supernodes merged into their parent
// at the price of a few explicit zeros, so that the dense kernels get blocks of useful size).
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <memory>
#include <string>
#include <vector>

namespace ew::sparse {

using SparseMatrix = Eigen::SparseMatrix<double>;  // column-major, int indices

struct SupernodalOptions {
  /// Relaxed amalgamation: a supernode is merged into its parent when the merged block has at
  /// most `relax_small` columns, or at most `relax_medium` columns with at most
  /// `relax_medium_zeros` of its stored entries explicit zeros, or any size with at most
  /// `relax_zeros` zeros.
  /// Defaults: on the 201 × 401 block 1.7e7 stored entries (1.5e7 without amalgamation),
  /// 10 000 supernodes instead of 60 000.
  int relax_small = 4;
  int relax_medium = 16;
  double relax_medium_zeros = 0.3;
  double relax_zeros = 0.02;

  /// Empty if valid, otherwise a message naming the option and the violated constraint.
  std::string Validate() const;
};

/// An uninitialized array of doubles for the large work areas of the factorization. On Linux it
/// asks for transparent huge pages (madvise): on the development VM the first touch of fresh
/// memory costs about 10 µs per 4 KiB page, 0.5 s for the 150 MB factor of the 201 × 401 block,
/// against 0.02–0.3 s with 2 MiB pages (docs/validation_notes/block_with_hole.md).
class DoubleBuffer {
 public:
  void Allocate(long size);  // discards the contents
  double* data() const { return data_.get(); }
  long size() const { return size_; }

 private:
  struct Free {
    void operator()(double* p) const;
  };
  std::unique_ptr<double, Free> data_;
  long size_ = 0;
};

class SupernodalCholesky {
 public:
  explicit SupernodalCholesky(SupernodalOptions options = {}) : options_(options) {}

  /// Symbolic analysis of the pattern of A (n × n; only entries with row ≥ column are read, so
  /// a full symmetric matrix or its lower triangle both work). `ordering[k]` is the index
  /// eliminated k-th (a permutation of 0 … n−1); empty: AMD (Eigen::AMDOrdering).
  /// Returns false, with message(), if A is not square or `ordering` is not a permutation.
  bool Analyze(const SparseMatrix& A, const std::vector<int>& ordering = {});

  /// Numeric factorization of a matrix with the pattern given to Analyze (the values may
  /// differ). Returns false, with message(), if A is not positive definite.
  bool Factorize(const SparseMatrix& A);

  /// x = A⁻¹ b for the factorized A; b and x of length rows() (may be the same array).
  void Solve(const double* b, double* x) const;
  Eigen::VectorXd Solve(const Eigen::VectorXd& b) const;
  /// The two halves of Solve, for A = Pᵀ L Lᵀ P: z = L⁻¹ P b (z in elimination order) and
  /// x = Pᵀ L⁻ᵀ z. Arrays of length rows(); in and out may be the same.
  void SolveL(const double* b, double* z) const;
  void SolveLt(const double* z, double* x) const;

  long rows() const { return n_; }
  /// Number of supernodes after amalgamation.
  long supernodes() const { return static_cast<long>(first_.size()) - 1; }
  /// Stored entries of L (the dense trapezoid of every supernode, explicit zeros included).
  long factor_entries() const { return factor_entries_; }
  /// Floating-point operations of one numeric factorization (of the stored blocks).
  double flops() const { return flops_; }
  const std::string& message() const { return message_; }

 private:
  SupernodalOptions options_;
  long n_ = 0;
  long nnz_lower_ = 0;           // entries with row ≥ column in the A given to Analyze
  std::vector<int> perm_;        // perm_[k]: original index of the k-th eliminated unknown
  // Permuted lower triangle, column by column in elimination order: row (elimination index)
  // and position of the value in A.valuePtr().
  std::vector<int> lower_start_, lower_row_;
  std::vector<long> lower_src_;
  // Supernode s owns columns first_[s] … first_[s + 1] − 1; rows_[row_start_[s] …] are its
  // front rows (its own columns, then the rows below, ascending); its block of L is
  // m × ncols, column-major, at values_[value_start_[s]]; its children (supernodes whose
  // update matrix it receives) are kids_[kids_start_[s] …], in postorder.
  std::vector<int> first_, row_start_, rows_, parent_, kids_start_, kids_;
  std::vector<long> value_start_;
  long factor_entries_ = 0;
  long max_front_ = 1, max_stack_ = 1;  // doubles: largest front m², deepest update stack
  DoubleBuffer values_;                 // left uninitialized until Factorize
  double flops_ = 0.0;
  std::string message_;
};

}  // namespace ew::sparse
