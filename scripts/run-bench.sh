#!/usr/bin/env bash
# make bench: every Google Benchmark target of the native build (5 repetitions, medians, ratio to
# the first of each family), then every cross-build benchmark (bench/*_cross.cc) natively and as
# WASM under node, side by side with the WASM/native ratio and the ratio of any reference tool
# (Octave, SciPy) the program timed in the same run.
set -euo pipefail
NATIVE=${1:-build/native}
WASM=${2:-build/wasm}
export NODE_PATH=/usr/share/nodejs
mkdir -p build/bench
for b in "$NATIVE"/bin/*_bench; do
  [ -x "$b" ] || continue
  name=$(basename "$b")
  echo "=== $name"
  "$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
       --benchmark_out="build/bench/$name.json" --benchmark_out_format=json >/dev/null
  python3 - "build/bench/$name.json" <<'PY'
import json, sys
data = json.load(open(sys.argv[1]))
rows = [b for b in data["benchmarks"] if b.get("aggregate_name") == "median"]
by_arg = {}
for b in rows:
    base, _, arg = b["run_name"].partition("/")
    by_arg.setdefault(arg, []).append((base, b["real_time"], b["time_unit"]))
print(f"{'benchmark':45s} {'median':>12s}   ratio to first of the same size")
for arg, items in by_arg.items():
    ref = items[0][1]
    for base, t, unit in items:
        print(f"{base + '/' + arg:45s} {t:10.4f} {unit}   {t / ref:6.2f}x")
PY
done

for b in "$NATIVE"/bin/*_cross; do
  [ -x "$b" ] || continue
  name=$(basename "$b")
  echo "=== $name (native and WASM)"
  "$b" > "build/bench/$name.native.txt"
  if [ -f "$WASM/bin/$name.js" ]; then
    node --no-experimental-fetch "$WASM/bin/$name.js" > "build/bench/$name.wasm.txt"
  else
    echo "(no WASM build of $name in $WASM/bin)"; : > "build/bench/$name.wasm.txt"
  fi
  python3 scripts/bench_table.py "build/bench/$name.native.txt" "build/bench/$name.wasm.txt"
done

# The Pareto front in the browser workbench (Chromium) against native: issue 6's "within 3x".
if [ -f build/web/index.html ] && [ -x /usr/bin/chromium ] && [ -d tests/e2e/node_modules/playwright-core ]; then
  echo "=== pareto_browser (browser workbench and native CLI)"
  node bench/pareto_browser.js
else
  echo "(pareto_browser skipped: needs build/web, /usr/bin/chromium and tests/e2e/node_modules)"
fi
