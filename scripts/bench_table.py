#!/usr/bin/env python3
"""Side-by-side table of a cross-build benchmark: native and WASM medians (BENCH lines of
bench/cross_timing.h), the WASM/native ratio, and reference tools' medians (REF lines) with their
ratio to the native median. Other lines of both runs are printed as commentary (the WASM run's
marked [WASM]), so that a result a program reports next to its timing is seen for both builds."""
import sys


def parse(path):
    bench, refs, other = {}, {}, []
    for line in open(path):
        f = line.rstrip("\n").split("\t")
        if f[0] == "BENCH" and len(f) == 4:
            bench[f[1]] = (float(f[2]), int(f[3]))
        elif f[0] == "REF" and len(f) == 5:
            refs.setdefault(f[1], []).append((f[2], float(f[3]), int(f[4])))
        elif line.strip():
            other.append(line.rstrip("\n"))
    return bench, refs, other


def fmt(t):
    return f"{t * 1e3:11.3f} ms" if t < 10 else f"{t:11.3f} s "


native, refs, other = parse(sys.argv[1])
wasm, _, wasm_other = parse(sys.argv[2]) if len(sys.argv) > 2 else ({}, {}, [])
for line in other:
    print("  " + line)
for line in wasm_other:
    print("  [WASM] " + line)
width = max([44] + [len(n) for n in native])
print(f"{'case':{width}s} {'native median':>15s} {'WASM median':>15s} {'WASM/native':>11s}")
for name, (t, _) in native.items():
    w = wasm.get(name)
    ws = fmt(w[0]) if w else f"{'-':>14s}"
    ratio = f"{w[0] / t:10.2f}x" if w and t > 0 else f"{'-':>11s}"
    print(f"{name:{width}s} {fmt(t):>15s} {ws:>15s} {ratio}")
    for tool, rt, _ in refs.get(name, []):
        print(f"{'  ' + tool + ' (reference)':{width}s} {fmt(rt):>15s} {'':15s} "
              f"{'':3s}ours {rt / t:6.2f}x faster" if t > 0 else "")
