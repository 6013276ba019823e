// DTRTRI (inverse of a triangular matrix, LAPACK's interface and semantics) on Eigen, for the
// WASM build. Eigen's own LAPACK (eigen3 source package, folder lapack/) provides DPOTRF and
// DPOTRS but not DTRTRI, which CSDP calls to invert the Cholesky factors of X and Z (chol_inv in
// its lib/chol.c). scripts/build-wasm-deps.sh compiles this file into the same archive as Eigen's
// LAPACK. The native build uses Debian's reference LAPACK instead; tests/engine/lapack_test.cc
// holds both to the same expectations.
//
// Semantics as in reference LAPACK 3.x: on exit the `uplo` triangle of A (n × n, column-major,
// leading dimension lda) holds its inverse; the other strict triangle is not referenced, and
// with diag = 'U' neither is the (unit) diagonal. info = −i: argument i is invalid (reported
// through XERBLA); info = i > 0: A(i, i) is exactly zero and A is left unchanged.
#include <Eigen/Core>
#include <cctype>

extern "C" {
int xerbla_(const char* name, int* info, int name_length);  // Eigen's blas/xerbla.cpp

// Fortran subroutine: returns nothing (a value-returning definition would not match CSDP's call
// signature, and wasm-ld turns a mismatched call into a trap).
void dtrtri_(const char* uplo, const char* diag, const int* n, double* a, const int* lda,
             int* info) {
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor>;
  const char u = static_cast<char>(std::toupper(static_cast<unsigned char>(*uplo)));
  const char d = static_cast<char>(std::toupper(static_cast<unsigned char>(*diag)));
  const bool upper = u == 'U', unit = d == 'U';
  *info = 0;
  if (!upper && u != 'L') *info = -1;
  else if (!unit && d != 'N') *info = -2;
  else if (*n < 0) *info = -3;
  else if (*lda < (*n > 1 ? *n : 1)) *info = -5;
  if (*info != 0) {
    int arg = -*info;
    xerbla_("DTRTRI", &arg, 6);
    return;
  }
  const int size = *n;
  if (size == 0) return;
  Eigen::Map<Matrix, 0, Eigen::OuterStride<>> A(a, size, size, Eigen::OuterStride<>(*lda));
  if (!unit)
    for (int i = 0; i < size; ++i)
      if (A(i, i) == 0.0) {
        *info = i + 1;
        return;
      }
  // The inverse of a triangular matrix is triangular of the same kind: solve T X = I and write
  // back only the triangle LAPACK writes.
  Matrix X = Matrix::Identity(size, size);
  if (upper && unit) {
    A.triangularView<Eigen::UnitUpper>().solveInPlace(X);
    A.triangularView<Eigen::StrictlyUpper>() = X;
  } else if (upper) {
    A.triangularView<Eigen::Upper>().solveInPlace(X);
    A.triangularView<Eigen::Upper>() = X;
  } else if (unit) {
    A.triangularView<Eigen::UnitLower>().solveInPlace(X);
    A.triangularView<Eigen::StrictlyLower>() = X;
  } else {
    A.triangularView<Eigen::Lower>().solveInPlace(X);
    A.triangularView<Eigen::Lower>() = X;
  }
}
}
