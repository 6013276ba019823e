// The LAPACK routine DTRTRI as CSDP calls it (lib/chol.c: dtrtri_("U", "N", &n, A, &n, &info)).
// Natively it is Debian's reference LAPACK, in WASM our implementation on Eigen
// (scripts/wasm-deps/lapack_dtrtri.cc, Eigen's LAPACK has no DTRTRI): the same expectations hold
// both to LAPACK's semantics. Invalid arguments are not tested: reference XERBLA stops the program.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#ifdef EIGENWORK_HAVE_CSDP
extern "C" void dtrtri_(const char* uplo, const char* diag, const int* n, double* a,
                        const int* lda, int* info);

namespace {

using Mat = Eigen::MatrixXd;
constexpr double kSentinel = -12345.0;  // in every entry DTRTRI must not write

// An n × n triangular matrix with diagonal in [1, 2] and off-diagonal entries in [−1, 1]
// (well conditioned enough for n ≤ 10 that ‖T X − I‖ is at rounding level).
Mat Triangular(int n, bool upper) {
  Mat T = Mat::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double v = std::sin(1.0 + 3 * i + 7 * j);  // deterministic, in [−1, 1]
      if (i == j) T(i, j) = 1.5 + 0.5 * v;
      else if ((i < j) == upper) T(i, j) = v;
    }
  return T;
}

// Column-major storage with leading dimension lda > n; every entry outside the `uplo` triangle
// (and the diagonal, for unit triangular) holds kSentinel.
struct Storage {
  int n, lda;
  std::vector<double> a;
  double& operator()(int i, int j) { return a[static_cast<size_t>(j) * lda + i]; }
};
Storage Store(const Mat& T, bool upper, bool unit, int lda) {
  const int n = static_cast<int>(T.rows());
  Storage s{n, lda, std::vector<double>(static_cast<size_t>(lda) * n, kSentinel)};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (((i < j) == upper && i != j) || (i == j && !unit)) s(i, j) = T(i, j);
  return s;
}

void ExpectInverse(bool upper, bool unit) {
  SCOPED_TRACE(std::string(upper ? "upper" : "lower") + (unit ? ", unit diagonal" : ""));
  const int n = 7, lda = 9;
  Mat T = Triangular(n, upper);
  if (unit) T.diagonal().setOnes();
  Storage s = Store(T, upper, unit, lda);
  int info = -1;
  dtrtri_(upper ? "U" : "L", unit ? "U" : "N", &n, s.a.data(), &lda, &info);
  ASSERT_EQ(info, 0);
  Mat X = Mat::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const bool in_triangle = i == j || (i < j) == upper;
      if (i == j && unit) {
        EXPECT_EQ(s(i, j), kSentinel) << "unit diagonal written at " << i;
        X(i, j) = 1.0;
      } else if (in_triangle) {
        X(i, j) = s(i, j);
      } else {
        EXPECT_EQ(s(i, j), kSentinel) << "other triangle written at (" << i << ", " << j << ")";
      }
    }
  for (int i = n; i < lda; ++i)
    for (int j = 0; j < n; ++j) EXPECT_EQ(s(i, j), kSentinel) << "padding row " << i << " written";
  EXPECT_LT((T * X - Mat::Identity(n, n)).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((X * T - Mat::Identity(n, n)).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(CsdpLapack, DtrtriInvertsUpperTriangular) { ExpectInverse(true, false); }
TEST(CsdpLapack, DtrtriInvertsLowerTriangular) { ExpectInverse(false, false); }
TEST(CsdpLapack, DtrtriInvertsUnitUpperTriangular) { ExpectInverse(true, true); }
TEST(CsdpLapack, DtrtriInvertsUnitLowerTriangular) { ExpectInverse(false, true); }

TEST(CsdpLapack, DtrtriReportsTheFirstZeroPivot) {
  const int n = 5;
  Mat T = Triangular(n, true);
  T(2, 2) = 0.0;
  T(4, 4) = 0.0;
  Storage s = Store(T, true, false, n);
  const std::vector<double> before = s.a;
  int info = 0;
  dtrtri_("U", "N", &n, s.a.data(), &n, &info);
  EXPECT_EQ(info, 3);  // 1-based index of the first exactly zero diagonal entry
  EXPECT_EQ(s.a, before);
}

TEST(CsdpLapack, DtrtriOfAnEmptyMatrixSucceeds) {
  const int n = 0, lda = 1;
  double a = kSentinel;
  int info = -1;
  dtrtri_("U", "N", &n, &a, &lda, &info);
  EXPECT_EQ(info, 0);
  EXPECT_EQ(a, kSentinel);
}

}  // namespace
#endif  // EIGENWORK_HAVE_CSDP
