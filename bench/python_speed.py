#!/usr/bin/env python3
"""The Python package's speed against the same loops in C++, best of 5 each (not a test).

(a) chatter.orbit(1.8, 0.8, 0.0, 1.0, n=10**6) against the Google Benchmark case orbit_resolve
    (bench/bench_python_baseline.cpp: the same orbit stored into the same columns) and the CLI's
    `chatter orbit --kappa 1.8 --r 0.8 --tau 0 --w 1 -n 1000000 --summary` (wall time of the
    process, which keeps no columns);
(b) ImpactMap(1.8, 0.8).forward(tau, w) on 10^6 states against forward_random_states, one step of P
    on each of the same states (brute_force_initial_condition, seed 1, w0_max 5; read here through
    chatter.bifurcation(...).tau0, w0), in one call and in 10 calls of 10^5 states; and what numpy
    takes to fill a fresh event column (<U12) of 10^6 rows.

Usage: /usr/bin/python3 bench/python_speed.py [BUILD_DIR]   (default: build; a Release build with
the Python module and the benchmarks). The target is a ratio within 1.3.
"""
import json
import os
import subprocess
import sys
import time

import numpy as np

build = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build")
sys.path.insert(0, os.path.join(build, "python"))
import chatter  # noqa: E402

REPEATS = 5
N = 10**6


def best_of(f):
    times = []
    for _ in range(REPEATS):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    return min(times)


def benchmark_cases():
    """The best real time (s) of each case of bench_python_baseline over REPEATS repetitions."""
    out = subprocess.run([os.path.join(build, "bin", "bench_python_baseline"),
                          f"--benchmark_repetitions={REPEATS}", "--benchmark_format=json"],
                         capture_output=True, text=True, check=True).stdout
    best = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        assert b["time_unit"] == "ms"
        best[b["run_name"]] = min(best.get(b["run_name"], float("inf")), b["real_time"] / 1000)
    return best


def main():
    cli = [os.path.join(build, "bin", "chatter"), "orbit", "--kappa", "1.8", "--r", "0.8", "--tau", "0", "--w", "1",
           "-n", str(N), "--summary"]
    d = chatter.bifurcation([1.8], 0.8, transient=0, record=1, initial_conditions=N)
    tau, w = d.tau0.copy(), d.w0.copy()
    P = chatter.ImpactMap(1.8, 0.8)

    python_orbit = best_of(lambda: chatter.orbit(1.8, 0.8, 0.0, 1.0, n=N))
    cli_orbit = best_of(lambda: subprocess.run(cli, capture_output=True, check=True))
    python_forward = best_of(lambda: P.forward(tau, w))
    # The same states in 10 calls of 10^5: the columns come from memory the allocator reuses.
    chunks = [(tau[i:i + N // 10], w[i:i + N // 10]) for i in range(0, N, N // 10)]
    python_chunked = best_of(lambda: [P.forward(t, v) for t, v in chunks])
    # What the event column alone costs: N strings of dtype <U12 (48 bytes each) in fresh memory.
    events = best_of(lambda: np.full(N, "flight", dtype="U12"))
    cpp = benchmark_cases()

    print(f"(a) orbit, 10^6 steps: Python {python_orbit * 1e3:.0f} ms, C++ loop {cpp['orbit_resolve'] * 1e3:.0f} ms "
          f"(ratio {python_orbit / cpp['orbit_resolve']:.2f}), CLI --summary {cli_orbit * 1e3:.0f} ms "
          f"(ratio {python_orbit / cli_orbit:.2f})")
    print(f"(b) forward on 10^6 states: Python {python_forward * 1e3:.0f} ms, C++ loop "
          f"{cpp['forward_random_states'] * 1e3:.0f} ms (ratio {python_forward / cpp['forward_random_states']:.2f}); "
          f"in 10 calls of 10^5 {python_chunked * 1e3:.0f} ms (ratio "
          f"{python_chunked / cpp['forward_random_states']:.2f}); a fresh <U12 column of 10^6: {events * 1e3:.0f} ms")


if __name__ == "__main__":
    main()
