#!/usr/bin/env bash
# Builds the libraries the WASM build needs from Debian source tarballs (fetched by
# install-deps.sh) into .cache/wasm/. Idempotent: skipped when the install stamp exists.
set -euo pipefail
cd "$(dirname "$0")/.."
CACHE=${EIGENWORK_CACHE:-$PWD/.cache}
export NODE_PATH=/usr/share/nodejs   # emcc's optimizer needs Debian's acorn (TOOLCHAIN.md #1)
PREFIX="$CACHE/wasm/prefix"
if [ ! -f "$PREFIX/lib/libnlopt.a" ]; then
  echo "build-wasm-deps: building NLopt for WASM"
  rm -rf "$CACHE/wasm/nlopt-build"; mkdir -p "$CACHE/wasm/nlopt-build"
  (cd "$CACHE/wasm/nlopt-build" && \
   emcmake cmake "$CACHE/src/nlopt" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$PREFIX" \
     -DBUILD_SHARED_LIBS=OFF -DNLOPT_PYTHON=OFF -DNLOPT_OCTAVE=OFF -DNLOPT_MATLAB=OFF \
     -DNLOPT_GUILE=OFF -DNLOPT_SWIG=OFF -DNLOPT_TESTS=OFF -DNLOPT_FORTRAN=OFF >/dev/null && \
   emmake make -j"$(nproc)" >/dev/null && emmake make install >/dev/null)
fi
echo "build-wasm-deps: ok"
