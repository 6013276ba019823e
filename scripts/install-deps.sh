#!/usr/bin/env bash
# Installs what eigenwork needs on a fresh Debian 12 machine. Idempotent: packages that are
# already present are skipped, source tarballs already in the cache are not fetched again.
#
#   install-deps.sh web    what the browser workbench needs (make run): emscripten, the
#                          header-only libraries, the source packages built for WASM
#   install-deps.sh all    everything (make test, make build): native libraries, GUI, test and
#                          reference tools (GoogleTest, Chromium, Octave, SciPy)
#
# Safe to run by hand as root. The cache of source tarballs lives outside the clone
# (scripts/cache-dir.sh), so that a fresh clone reuses it.
set -euo pipefail
cd "$(dirname "$0")/.."
PROFILE=${1:-all}
CACHE=$(bash scripts/cache-dir.sh)
mkdir -p "$CACHE/src"

WEB_PKGS=(
  cmake ninja-build ccache pkg-config
  libeigen3-dev libspectra-dev nlohmann-json3-dev libstb-dev
  libboost-dev  # header-only Boost.Odeint (Rosenbrock4 of engine/assign/rosenbrock_stepper.cc)
  emscripten binaryen
  python3 dpkg-dev xz-utils
)
ALL_PKGS=(
  "${WEB_PKGS[@]}" build-essential
  coinor-libipopt-dev libnlopt-cxx-dev libsdp-dev libsuitesparse-dev
  libimgui-dev libglfw3-dev libosmesa6-dev libgl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  chromium fonts-dejavu-core python3-scipy
  octave octave-control  # reference for tests/engine/lti_octave_test.cc and bench/hinf_cross.cc
)
case "$PROFILE" in
  web) PKGS=("${WEB_PKGS[@]}") ;;
  all) PKGS=("${ALL_PKGS[@]}") ;;
  *) echo "install-deps: unknown profile '$PROFILE' (expected web or all)" >&2; exit 2 ;;
esac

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
# unpack PACKAGE FOLDER: the orig tarball of PACKAGE into CACHE/src/FOLDER, again when the
# tarball (its version) changed; FOLDER/.orig names the tarball it came from.
unpack() {
  local tarball; tarball=$(ls "$CACHE"/src/"$1"_*.orig.tar.* | sort -V | tail -n1)
  [ -f "$CACHE/src/$2/.orig" ] && [ "$(cat "$CACHE/src/$2/.orig")" = "$(basename "$tarball")" ] && return 0
  rm -rf "$CACHE/src/$2" "$CACHE/src/$2.tmp"; mkdir -p "$CACHE/src/$2.tmp"
  tar -xf "$tarball" -C "$CACHE/src/$2.tmp" --strip-components=1
  basename "$tarball" > "$CACHE/src/$2.tmp/.orig"
  mv "$CACHE/src/$2.tmp" "$CACHE/src/$2"
}
unpack imgui imgui
unpack nlopt nlopt
unpack coinor-csdp csdp
unpack eigen3 eigen3

# Browser-test driver: playwright-core pinned by package-lock.json; Debian's chromium is the browser.
if [ "$PROFILE" = all ] && [ -f tests/e2e/package.json ] && [ ! -d tests/e2e/node_modules/playwright-core ]; then
  (cd tests/e2e && npm ci --no-audit --no-fund --silent)
fi
echo "install-deps: ok ($PROFILE)"
