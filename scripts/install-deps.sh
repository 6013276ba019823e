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

# Source packages for the WASM build (ImGui core + NLopt), derived from the machine's own apt list.
need_src() { ls "$CACHE/src/$1"_* >/dev/null 2>&1 || return 0; return 1; }
if need_src imgui || need_src nlopt; then
  if [ ! -f /etc/apt/sources.list.d/debian-src.sources ] && [ -f /etc/apt/sources.list.d/debian.sources ]; then
    sed 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources \
      | $SUDO tee /etc/apt/sources.list.d/debian-src.sources >/dev/null
    apt_updated=0
  fi
  apt_update
  (cd "$CACHE/src" && need_src imgui && apt-get source --download-only imgui || true)
  (cd "$CACHE/src" && need_src nlopt && apt-get source --download-only nlopt || true)
fi
if [ ! -d "$CACHE/src/imgui" ]; then
  mkdir -p "$CACHE/src/imgui"
  tar -xf "$CACHE"/src/imgui_*.orig.tar.* -C "$CACHE/src/imgui" --strip-components=1
fi
if [ ! -d "$CACHE/src/nlopt" ]; then
  mkdir -p "$CACHE/src/nlopt"
  tar -xf "$CACHE"/src/nlopt_*.orig.tar.* -C "$CACHE/src/nlopt" --strip-components=1
fi

# Browser-test driver: playwright-core pinned by package-lock.json; Debian's chromium is the browser.
if [ -f tests/e2e/package.json ] && [ ! -d tests/e2e/node_modules/playwright-core ]; then
  (cd tests/e2e && npm ci --no-audit --no-fund --silent)
fi
echo "install-deps: ok"
