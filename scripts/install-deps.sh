#!/usr/bin/env bash
# Installs everything eigenwork needs on a fresh Debian 12 machine. Idempotent: packages that are
# already present are skipped, source tarballs already in the cache are not fetched again.
# Called by `make run`, `make test`, `make build`; safe to run by hand as root.
set -euo pipefail
cd "$(dirname "$0")/.."
CACHE=${EIGENWORK_CACHE:-$PWD/.cache}
mkdir -p "$CACHE/src"

PKGS=(
  build-essential cmake pkg-config ninja-build
  libeigen3-dev libspectra-dev coinor-libipopt-dev libnlopt-cxx-dev nlohmann-json3-dev
  libsdp-dev libsuitesparse-dev
  libimgui-dev libglfw3-dev libosmesa6-dev libgl-dev libstb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  emscripten binaryen
  chromium fonts-dejavu-core
  python3 python3-scipy dpkg-dev xz-utils
  octave octave-control  # reference for tests/engine/lti_octave_test.cc and bench/hinf_cross.cc
)

missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO=sudo
apt_updated=0
apt_update() { if [ $apt_updated -eq 0 ]; then $SUDO apt-get update -qq; apt_updated=1; fi; }

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  apt_update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Source packages for the WASM build, derived from the machine's own apt list: ImGui core, NLopt,
# CSDP (coinor-csdp) and Eigen's BLAS/LAPACK (eigen3; its headers come from libeigen3-dev).
# Only the orig tarball is needed: coinor-csdp's Debian diff has answered 404, which makes
# apt-get source fail after the orig tarball arrived, so each fetch is checked by the tarball.
SRC_PKGS=(imgui nlopt coinor-csdp eigen3)
have_orig() { ls "$CACHE/src/$1"_*.orig.tar.* >/dev/null 2>&1; }
missing_src=()
for p in "${SRC_PKGS[@]}"; do have_orig "$p" || missing_src+=("$p"); done
if [ ${#missing_src[@]} -gt 0 ]; then
  if [ ! -f /etc/apt/sources.list.d/debian-src.sources ] && [ -f /etc/apt/sources.list.d/debian.sources ]; then
    sed 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources \
      | $SUDO tee /etc/apt/sources.list.d/debian-src.sources >/dev/null
    apt_updated=0
  fi
  apt_update
  for p in "${missing_src[@]}"; do
    log=$(cd "$CACHE/src" && apt-get source --download-only "$p" 2>&1) || true
    have_orig "$p" || { echo "$log" >&2; echo "install-deps: could not fetch the source package $p" >&2; exit 1; }
  done
fi
# unpack PACKAGE FOLDER: the orig tarball of PACKAGE into .cache/src/FOLDER (once).
unpack() {
  [ -d "$CACHE/src/$2" ] && return 0
  rm -rf "$CACHE/src/$2.tmp"; mkdir -p "$CACHE/src/$2.tmp"
  tar -xf "$(ls "$CACHE"/src/"$1"_*.orig.tar.* | head -n1)" -C "$CACHE/src/$2.tmp" --strip-components=1
  mv "$CACHE/src/$2.tmp" "$CACHE/src/$2"
}
unpack imgui imgui
unpack nlopt nlopt
unpack coinor-csdp csdp
unpack eigen3 eigen3

# Browser-test driver: playwright-core pinned by package-lock.json; Debian's chromium is the browser.
if [ -f tests/e2e/package.json ] && [ ! -d tests/e2e/node_modules/playwright-core ]; then
  (cd tests/e2e && npm ci --no-audit --no-fund --silent)
fi
echo "install-deps: ok"
