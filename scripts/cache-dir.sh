#!/usr/bin/env bash
# Prints the folder for downloaded source packages, the WASM dependency builds and the compiler
# cache. It lives outside the clone, so that every fresh clone of this machine (and CI's) reuses
# it: $EIGENWORK_CACHE if set, otherwise $XDG_CACHE_HOME/eigenwork or ~/.cache/eigenwork.
# Deleting it is always safe: a cold cache gives the same build, only slower.
set -euo pipefail
dir=${EIGENWORK_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/eigenwork}
mkdir -p "$dir"
cd "$dir" && pwd
