// Calls from CSDP to the BLAS/LAPACK subroutines of Eigen's BLAS and LAPACK, for the WASM build.
//
// CSDP declares these subroutines K&R-style as `void dgemm_();` (Fortran subroutines return
// nothing); Eigen defines them returning int. Natively the unused return value is harmless, but in
// WebAssembly every call must match its callee's signature exactly: wasm-ld reports "function
// signature mismatch" and replaces such a call with a trap. scripts/build-wasm-deps.sh therefore
// compiles CSDP with -Ddgemm_=ew_csdp_dgemm_ (and likewise for the three others) and links these
// void-returning functions, which call Eigen's with its prototypes. The functions CSDP declares
// with a return value (ddot_, dnrm2_, dasum_, idamax_) match Eigen's and need no bridge; DTRTRI,
// absent from Eigen's LAPACK, is scripts/wasm-deps/lapack_dtrtri.cc.
extern "C" {
// Eigen 3.4: blas/level2_impl.h, blas/level3_impl.h, lapack/cholesky.cpp.
int dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
           const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
           const double* beta, double* c, const int* ldc);
int dgemv_(const char* trans, const int* m, const int* n, const double* alpha, const double* a,
           const int* lda, const double* x, const int* incx, const double* beta, double* y,
           const int* incy);
int dpotrf_(char* uplo, int* n, double* a, int* lda, int* info);
int dpotrs_(char* uplo, int* n, int* nrhs, double* a, int* lda, double* b, int* ldb, int* info);

void ew_csdp_dgemm_(const char* transa, const char* transb, const int* m, const int* n,
                    const int* k, const double* alpha, const double* a, const int* lda,
                    const double* b, const int* ldb, const double* beta, double* c,
                    const int* ldc) {
  dgemm_(transa, transb, m, n, k, alpha, a, lda, b, ldb, beta, c, ldc);
}
void ew_csdp_dgemv_(const char* trans, const int* m, const int* n, const double* alpha,
                    const double* a, const int* lda, const double* x, const int* incx,
                    const double* beta, double* y, const int* incy) {
  dgemv_(trans, m, n, alpha, a, lda, x, incx, beta, y, incy);
}
void ew_csdp_dpotrf_(char* uplo, int* n, double* a, int* lda, int* info) {
  dpotrf_(uplo, n, a, lda, info);
}
void ew_csdp_dpotrs_(char* uplo, int* n, int* nrhs, double* a, int* lda, double* b, int* ldb,
                     int* info) {
  dpotrs_(uplo, n, nrhs, a, lda, b, ldb, info);
}
}
