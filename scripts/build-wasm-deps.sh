#!/usr/bin/env bash
# Builds the libraries the WASM build needs from Debian source tarballs (fetched by
# install-deps.sh) into CACHE/wasm/ (scripts/cache-dir.sh: outside the clone, shared by every clone
# of the machine). Idempotent: a library is rebuilt only when its stamp is missing or differs. The
# stamp records the source package's tarball (its version), the compiler's version, the flags, and
# checksums of our own sources it includes. Compilations go through ccache when
# EM_COMPILER_WRAPPER=ccache (the Makefile sets it).
#
# Everything is compiled with -pthread: the browser workbench runs studies on worker threads
# (shared memory), and wasm-ld refuses to link objects without the atomics feature into it.
# Objects built this way link into the single-threaded node test programs as well.
set -euo pipefail
cd "$(dirname "$0")/.."
CACHE=$(bash scripts/cache-dir.sh)
export NODE_PATH=/usr/share/nodejs   # emcc's optimizer needs Debian's acorn (TOOLCHAIN.md #1)
PREFIX="$CACHE/wasm/prefix"
WASM_FLAGS="-O2 -pthread"
mkdir -p "$PREFIX/lib" "$PREFIX/stamps"
# One build at a time: the prefix is shared by every clone of the machine.
exec 9>"$CACHE/wasm/.lock"
flock 9

# Read the whole output and keep its first line: `emcc --version | head -n1` let head close the
# pipe while emcc still wrote, and emcc's BrokenPipeError failed the step (pipefail; seen in CI).
EMCC_VERSION=$(emcc --version)
EMCC_VERSION=${EMCC_VERSION%%$'\n'*}
# origin FOLDER: the tarball CACHE/src/FOLDER was unpacked from (install-deps.sh writes it).
origin() { cat "$CACHE/src/$1/.orig"; }
# up_to_date NAME KEY: true when NAME was built with the current compiler, flags and KEY (the
# source tarballs, and checksums of files of this repository it includes).
key() { echo "$EMCC_VERSION | $WASM_FLAGS | $1"; }
up_to_date() { [ -f "$PREFIX/stamps/$1" ] && [ "$(cat "$PREFIX/stamps/$1")" = "$(key "$2")" ]; }
stamp() { key "$2" > "$PREFIX/stamps/$1"; }

NLOPT_KEY="$(origin nlopt)"
if ! up_to_date nlopt "$NLOPT_KEY" || [ ! -f "$PREFIX/lib/libnlopt.a" ]; then
  echo "build-wasm-deps: building NLopt for WASM ($WASM_FLAGS)"
  rm -rf "$CACHE/wasm/nlopt-build"; mkdir -p "$CACHE/wasm/nlopt-build"
  (cd "$CACHE/wasm/nlopt-build" && \
   emcmake cmake "$CACHE/src/nlopt" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$PREFIX" \
     -DCMAKE_C_FLAGS="$WASM_FLAGS" -DCMAKE_CXX_FLAGS="$WASM_FLAGS" \
     -DBUILD_SHARED_LIBS=OFF -DNLOPT_PYTHON=OFF -DNLOPT_OCTAVE=OFF -DNLOPT_MATLAB=OFF \
     -DNLOPT_GUILE=OFF -DNLOPT_SWIG=OFF -DNLOPT_TESTS=OFF -DNLOPT_FORTRAN=OFF >/dev/null && \
   emmake make -j"$(nproc)" >/dev/null && emmake make install >/dev/null)
  stamp nlopt "$NLOPT_KEY"
fi

# ------------------------------------------------------------------------------------------------
# CSDP 6.2 (the SDP backend of engine/optim) on Eigen's BLAS and LAPACK. What emcc 3.1.6 needed:
#  * A BLAS/LAPACK: no Fortran compiler targets WASM, so Debian's reference BLAS/LAPACK are out.
#    Eigen's C++ implementations (eigen3 source package: blas/double.cpp, blas/xerbla.cpp,
#    lapack/double.cpp) compile with em++ unchanged (lapack/ needs -I on the Eigen tree for
#    <Eigen/Cholesky> and on blas/ for its common.h). CSDP calls (nm -D --undefined-only on
#    Debian's libsdp.so, and grep of lib/*.c): BLAS dasum, ddot, dnrm2, idamax, dgemv, dgemm;
#    LAPACK dpotrf, dpotrs, dtrtri. Eigen has all but DTRTRI, which is
#    scripts/wasm-deps/lapack_dtrtri.cc (on Eigen's triangular solve). Eigen's blas/f2c/*.c and
#    lapack/*.f hold nothing CSDP calls and are not built.
#  * Call signatures: CSDP declares dgemm_, dgemv_, dpotrf_, dpotrs_ K&R-style as `void f()`,
#    Eigen defines them returning int. wasm-ld then warns "function signature mismatch: dgemm_"
#    and links a trap in place of the call. CSDP is compiled with -Dname=ew_csdp_name for those
#    four, and scripts/wasm-deps/csdp_blas_bridge.cc (archived into libsdp.a) forwards the calls
#    with Eigen's prototypes. The value-returning ones (ddot_, ...) match and are called directly.
#  * CSDP's lib/*.c compile with emcc unchanged. Defines as Debian's libsdp: none of -DUSEOPENMP
#    (no OpenMP runtime in emscripten), -DUSESIGTERM, -DUSEGETTIME; no -DBIT64 (wasm32 has 32-bit
#    long). lib/user_exit.c stays in the archive: the engine's own user_exit (csdp_solver.cc) is
#    linked before libsdp.a, so that member is never pulled in.
#  * Headers: upstream include/*.h go to include/csdp/ (Debian's layout, so that
#    #include <csdp/declarations.h> is the same in both builds); they lack Debian's extern "C"
#    guards, which csdp_solver.cc supplies around the include.
# The link order is libsdp.a, libeigen_lapack.a, libeigen_blas.a (cmake/Dependencies.cmake).
EIGEN_SRC="$CACHE/src/eigen3"
CSDP_SRC="$CACHE/src/csdp"
for need in "$EIGEN_SRC/blas/double.cpp" "$EIGEN_SRC/lapack/double.cpp" "$CSDP_SRC/lib/easysdp.c"; do
  [ -f "$need" ] || { echo "build-wasm-deps: $need is missing: run scripts/install-deps.sh" >&2; exit 1; }
done
sums() { sha1sum "$@" | cut -c1-12 | tr '\n' ' ' | sed 's/ $//'; }

EIGEN_KEY="$(origin eigen3) -DNDEBUG $(sums scripts/wasm-deps/lapack_dtrtri.cc)"
if ! up_to_date eigen-blas-lapack "$EIGEN_KEY" || [ ! -f "$PREFIX/lib/libeigen_blas.a" ] \
   || [ ! -f "$PREFIX/lib/libeigen_lapack.a" ]; then
  echo "build-wasm-deps: building Eigen's BLAS and LAPACK for WASM ($WASM_FLAGS -DNDEBUG)"
  B="$CACHE/wasm/eigen-blas-build"
  rm -rf "$B"; mkdir -p "$B"
  # The two large translation units in parallel (about a minute each on one core).
  em++ $WASM_FLAGS -DNDEBUG -c "$EIGEN_SRC/blas/double.cpp" -o "$B/blas_double.o" & blas=$!
  em++ $WASM_FLAGS -DNDEBUG -I"$EIGEN_SRC" -I"$EIGEN_SRC/blas" -c "$EIGEN_SRC/lapack/double.cpp" \
    -o "$B/lapack_double.o" & lapack=$!
  wait $blas; wait $lapack
  em++ $WASM_FLAGS -DNDEBUG -c "$EIGEN_SRC/blas/xerbla.cpp" -o "$B/xerbla.o"
  em++ $WASM_FLAGS -DNDEBUG -I"$EIGEN_SRC" -c scripts/wasm-deps/lapack_dtrtri.cc -o "$B/dtrtri.o"
  rm -f "$PREFIX/lib/libeigen_blas.a" "$PREFIX/lib/libeigen_lapack.a"
  emar cr "$PREFIX/lib/libeigen_blas.a" "$B/blas_double.o" "$B/xerbla.o"
  emar cr "$PREFIX/lib/libeigen_lapack.a" "$B/lapack_double.o" "$B/dtrtri.o"
  stamp eigen-blas-lapack "$EIGEN_KEY"
fi

CSDP_DEFS="-DNDEBUG -Ddgemm_=ew_csdp_dgemm_ -Ddgemv_=ew_csdp_dgemv_ -Ddpotrf_=ew_csdp_dpotrf_ -Ddpotrs_=ew_csdp_dpotrs_"
CSDP_KEY="$(origin csdp) $CSDP_DEFS $(sums scripts/wasm-deps/csdp_blas_bridge.cc)"
if ! up_to_date csdp "$CSDP_KEY" || [ ! -f "$PREFIX/lib/libsdp.a" ]; then
  echo "build-wasm-deps: building CSDP for WASM ($WASM_FLAGS)"
  B="$CACHE/wasm/csdp-build"
  rm -rf "$B"; mkdir -p "$B"
  for src in "$CSDP_SRC"/lib/*.c; do
    emcc $WASM_FLAGS $CSDP_DEFS -I"$CSDP_SRC/include" -c "$src" -o "$B/$(basename "$src" .c).o"
  done
  em++ $WASM_FLAGS -DNDEBUG -c scripts/wasm-deps/csdp_blas_bridge.cc -o "$B/csdp_blas_bridge.o"
  rm -f "$PREFIX/lib/libsdp.a"
  emar cr "$PREFIX/lib/libsdp.a" "$B"/*.o
  rm -rf "$PREFIX/include/csdp"; mkdir -p "$PREFIX/include/csdp"
  cp "$CSDP_SRC"/include/*.h "$PREFIX/include/csdp/"
  stamp csdp "$CSDP_KEY"
fi
echo "build-wasm-deps: ok"
