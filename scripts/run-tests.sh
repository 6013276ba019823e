#!/usr/bin/env bash
# Runs every test suite: native (engine, headless figures, CLI), WASM engine tests under node, and
# the browser end-to-end test. Prints one summary line; exits non-zero if any suite failed.
set -uo pipefail
NATIVE=${1:-build/native}
WASM=${2:-build/wasm}
export NODE_PATH=/usr/share/nodejs
failed=0; passed=0
run() {
  local name=$1; shift
  echo "=== $name"
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "=== $name FAILED"; fi
}
run "native tests (ctest)" ctest --test-dir "$NATIVE" --output-on-failure -j"$(nproc)"
run "WASM engine tests under node (ctest)" ctest --test-dir "$WASM" --output-on-failure
run "browser end-to-end (node --test, chromium)" bash -c "cd tests/e2e && node --test"
echo "suites: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
