#!/usr/bin/env bash
# Builds the libraries the WASM build needs from Debian source tarballs (fetched by
# install-deps.sh) into .cache/wasm/. Idempotent: a library is rebuilt only when its stamp (which
# records the flags it was built with) is missing or differs.
#
# Everything is compiled with -pthread: the browser workbench runs studies on worker threads
# (shared memory), and wasm-ld refuses to link objects without the atomics feature into it.
# Objects built this way link into the single-threaded node test programs as well.
set -euo pipefail
cd "$(dirname "$0")/.."
CACHE=${EIGENWORK_CACHE:-$PWD/.cache}
export NODE_PATH=/usr/share/nodejs   # emcc's optimizer needs Debian's acorn (TOOLCHAIN.md #1)
PREFIX="$CACHE/wasm/prefix"
WASM_FLAGS="-O2 -pthread"
mkdir -p "$PREFIX/lib" "$PREFIX/stamps"

# up_to_date NAME: true when NAME was built with the current flags.
up_to_date() { [ -f "$PREFIX/stamps/$1" ] && [ "$(cat "$PREFIX/stamps/$1")" = "$WASM_FLAGS" ]; }
stamp() { echo "$WASM_FLAGS" > "$PREFIX/stamps/$1"; }

if ! up_to_date nlopt || [ ! -f "$PREFIX/lib/libnlopt.a" ]; then
  echo "build-wasm-deps: building NLopt for WASM ($WASM_FLAGS)"
  rm -rf "$CACHE/wasm/nlopt-build"; mkdir -p "$CACHE/wasm/nlopt-build"
  (cd "$CACHE/wasm/nlopt-build" && \
   emcmake cmake "$CACHE/src/nlopt" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$PREFIX" \
     -DCMAKE_C_FLAGS="$WASM_FLAGS" -DCMAKE_CXX_FLAGS="$WASM_FLAGS" \
     -DBUILD_SHARED_LIBS=OFF -DNLOPT_PYTHON=OFF -DNLOPT_OCTAVE=OFF -DNLOPT_MATLAB=OFF \
     -DNLOPT_GUILE=OFF -DNLOPT_SWIG=OFF -DNLOPT_TESTS=OFF -DNLOPT_FORTRAN=OFF >/dev/null && \
   emmake make -j"$(nproc)" >/dev/null && emmake make install >/dev/null)
  stamp nlopt
fi
echo "build-wasm-deps: ok"
