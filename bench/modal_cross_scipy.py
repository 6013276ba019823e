#!/usr/bin/env python3
"""SciPy reference of bench/modal_cross.cc: the k lowest modes of K phi = lambda M phi by
shift-invert Lanczos, scipy.sparse.linalg.eigsh(K, k, M=M, sigma=sigma) (ARPACK on SuperLU of
K - sigma M), on the Matrix Market files the C++ program exported.

usage: modal_cross_scipy.py REPS_FIRST_WARMUP CASE...   with CASE = name:K.mtx:M.mtx:k:sigma:reps
One process for every case, so that imports and first-call costs are paid once (a warm-up solve
before the first case). Prints per case, tab-separated:
  EIGSH <name> <variant> <median seconds> <repetitions> <eigenvalues, ascending, comma-separated>
for the variants "default" (tol=0, i.e. machine precision, as called in the issue) and
"tol1e-10" (Spectra's tolerance in eigenwork), plus "READ <name> <seconds>" for the file reading.
"""
import sys
import time

import numpy as np
import scipy
import scipy.io
import scipy.sparse.linalg


def median(values):
    v = sorted(values)
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def main():
    warmup = sys.argv[1] == "1"
    print(f"INFO\tscipy {scipy.__version__}, numpy {np.__version__}", flush=True)
    for spec in sys.argv[2:]:
        name, kpath, mpath, k, sigma, reps = spec.split(":")
        k, sigma, reps = int(k), float(sigma), int(reps)
        t0 = time.perf_counter()
        K = scipy.io.mmread(kpath).tocsc()
        M = scipy.io.mmread(mpath).tocsc()
        print(f"READ\t{name}\t{time.perf_counter() - t0:.3f}", flush=True)
        for variant, tol in (("default", 0), ("tol1e-10", 1e-10)):
            solve = lambda: scipy.sparse.linalg.eigsh(K, k=k, M=M, sigma=sigma, tol=tol)
            if warmup:
                solve()
                warmup = False
            times, w = [], None
            for _ in range(reps):
                t = time.perf_counter()
                w, _ = solve()
                times.append(time.perf_counter() - t)
            w = np.sort(w)
            print(f"EIGSH\t{name}\t{variant}\t{median(times):.6f}\t{reps}\t"
                  + ",".join(f"{x:.17g}" for x in w), flush=True)


if __name__ == "__main__":
    main()
