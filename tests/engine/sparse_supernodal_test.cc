// The engine's supernodal Cholesky (engine/sparse) against dense factorizations: solutions,
// orderings, amalgamation, and what it reports for bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "sparse/matrix_market.h"
#include "sparse/supernodal_cholesky.h"

namespace ew::sparse {
namespace {

/// 5-point Laplacian of an nx × ny grid plus `shift` on the diagonal, with `dofs` unknowns per
/// node coupled on every edge (a pattern like the plane-strain block's, which has 2).
SparseMatrix GridMatrix(int nx, int ny, int dofs, double shift) {
  std::vector<Eigen::Triplet<double>> t;
  auto id = [&](int i, int j, int d) { return (j * nx + i) * dofs + d; };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coupling(-0.1, 0.1);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (int d = 0; d < dofs; ++d) {
        t.emplace_back(id(i, j, d), id(i, j, d), 4.0 + shift);
        for (int e = 0; e < d; ++e) {  // symmetric coupling of the unknowns of one node
          const double c = coupling(rng);
          t.emplace_back(id(i, j, d), id(i, j, e), c);
          t.emplace_back(id(i, j, e), id(i, j, d), c);
        }
        if (i + 1 < nx) {
          t.emplace_back(id(i, j, d), id(i + 1, j, d), -1.0);
          t.emplace_back(id(i + 1, j, d), id(i, j, d), -1.0);
        }
        if (j + 1 < ny) {
          t.emplace_back(id(i, j, d), id(i, j + 1, d), -1.0);
          t.emplace_back(id(i, j + 1, d), id(i, j, d), -1.0);
        }
      }
  const int n = nx * ny * dofs;
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

double RelativeResidual(const SparseMatrix& A, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
  return (A * x - b).norm() / b.norm();
}

TEST(SupernodalCholesky, SolvesLikeADenseCholeskyWithAmdAndAGivenOrder) {
  const SparseMatrix A = GridMatrix(17, 23, 2, 0.01);
  const long n = A.rows();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  const Eigen::VectorXd dense = Eigen::MatrixXd(A).llt().solve(b);
  std::vector<int> reverse(n);
  for (long k = 0; k < n; ++k) reverse[k] = static_cast<int>(n - 1 - k);
  for (const auto& ordering : {std::vector<int>{}, reverse}) {
    SupernodalCholesky llt;
    ASSERT_TRUE(llt.Analyze(A, ordering)) << llt.message();
    ASSERT_TRUE(llt.Factorize(A)) << llt.message();
    const Eigen::VectorXd x = llt.Solve(b);
    EXPECT_LT(RelativeResidual(A, x, b), 1e-13);
    EXPECT_LT((x - dense).norm(), 1e-11 * dense.norm());
    EXPECT_GT(llt.supernodes(), 0);
    EXPECT_LT(llt.supernodes(), n);  // amalgamated
    EXPECT_GE(llt.factor_entries(), n);
  }
}

TEST(SupernodalCholesky, NoAmalgamationLowerTriangleOnlyAndRefactorization) {
  const SparseMatrix A = GridMatrix(9, 31, 3, 0.5);
  const SparseMatrix lower = A.triangularView<Eigen::Lower>();
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows());
  SupernodalOptions exact;
  exact.relax_small = exact.relax_medium = 1;
  exact.relax_medium_zeros = exact.relax_zeros = 0.0;
  SupernodalCholesky a(exact), c;
  ASSERT_TRUE(a.Analyze(A) && a.Factorize(A)) << a.message();
  ASSERT_TRUE(c.Analyze(lower) && c.Factorize(lower)) << c.message();  // only row >= col is read
  EXPECT_LT(RelativeResidual(A, a.Solve(b), b), 1e-13);
  EXPECT_LT(RelativeResidual(A, c.Solve(b), b), 1e-13);
  EXPECT_LE(a.factor_entries(), c.factor_entries());  // amalgamation only adds explicit zeros
  // Same pattern, other values: the analysis is reused.
  SparseMatrix A2 = A;
  A2.diagonal().array() += 1.0;
  ASSERT_TRUE(c.Factorize(SparseMatrix(A2.triangularView<Eigen::Lower>()))) << c.message();
  EXPECT_LT(RelativeResidual(A2, c.Solve(b), b), 1e-13);
}

TEST(SupernodalCholesky, DisconnectedBlocksAndTinyMatrices) {
  // Two independent grids (an elimination forest) and a 1 × 1 matrix.
  const SparseMatrix G = GridMatrix(5, 7, 2, 0.1);
  const long m = G.rows();
  std::vector<Eigen::Triplet<double>> t;
  for (int c = 0; c < G.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(G, c); it; ++it) {
      t.emplace_back(it.row(), it.col(), it.value());
      t.emplace_back(it.row() + m, it.col() + m, 2 * it.value());
    }
  SparseMatrix A(2 * m, 2 * m);
  A.setFromTriplets(t.begin(), t.end());
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(2 * m, 1.0, 3.0);
  SupernodalCholesky llt;
  ASSERT_TRUE(llt.Analyze(A) && llt.Factorize(A)) << llt.message();
  EXPECT_LT(RelativeResidual(A, llt.Solve(b), b), 1e-13);
  SparseMatrix one(1, 1);
  one.insert(0, 0) = 4.0;
  ASSERT_TRUE(llt.Analyze(one) && llt.Factorize(one));
  EXPECT_DOUBLE_EQ(llt.Solve(Eigen::VectorXd::Constant(1, 2.0))(0), 0.5);
}

TEST(SupernodalCholesky, ReportsIndefiniteMatricesAndBadInput) {
  SparseMatrix A = GridMatrix(6, 6, 1, 0.0);
  A.coeffRef(20, 20) = -1.0;
  SupernodalCholesky llt;
  ASSERT_TRUE(llt.Analyze(A)) << llt.message();
  EXPECT_FALSE(llt.Factorize(A));
  EXPECT_NE(llt.message().find("the matrix is not positive definite"), std::string::npos)
      << llt.message();
  std::vector<int> bad(36, 0);
  EXPECT_FALSE(llt.Analyze(A, bad));
  EXPECT_EQ(llt.message(), "ordering: expected a permutation of 0 ... 35");
  EXPECT_FALSE(llt.Analyze(SparseMatrix(3, 4)));
  EXPECT_EQ(llt.message(), "expected a square matrix, got 3 x 4");
  ASSERT_TRUE(llt.Analyze(A));
  EXPECT_FALSE(llt.Factorize(GridMatrix(6, 7, 1, 0.0)));
  EXPECT_EQ(llt.message(), "Factorize: expected the pattern given to Analyze (36 unknowns, 96 lower entries)");
  SupernodalOptions o;
  o.relax_medium = 2;
  EXPECT_EQ(o.Validate(), "relax_medium: expected at least relax_small (4), got 2");
  SupernodalCholesky with_bad_options(o);
  EXPECT_FALSE(with_bad_options.Analyze(A));
  EXPECT_EQ(with_bad_options.message(), o.Validate());
}

TEST(MatrixMarket, WritesTheLowerTriangleOfASymmetricMatrixExactly) {
  SparseMatrix A(3, 3);
  A.insert(0, 0) = 2.0;
  A.insert(1, 0) = 0.1;
  A.insert(0, 1) = 0.1;
  A.insert(2, 2) = 1e300;
  A.makeCompressed();
  const std::string path = (std::filesystem::temp_directory_path() / "ew_mm_test.mtx").string();
  ASSERT_EQ(WriteMatrixMarket(path, A, true), "");
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(),
            "%%MatrixMarket matrix coordinate real symmetric\n3 3 3\n1 1 2\n2 1 "
            "0.10000000000000001\n3 3 1.0000000000000001e+300\n");
  ASSERT_EQ(WriteMatrixMarket(path, A, false), "");
  std::ifstream in2(path);
  std::string header, size;
  std::getline(in2, header);
  std::getline(in2, size);
  EXPECT_EQ(header, "%%MatrixMarket matrix coordinate real general");
  EXPECT_EQ(size, "3 3 4");
  std::remove(path.c_str());
  EXPECT_EQ(WriteMatrixMarket("/nonexistent/dir/a.mtx", A, true),
            "cannot open /nonexistent/dir/a.mtx for writing");
}

}  // namespace
}  // namespace ew::sparse
