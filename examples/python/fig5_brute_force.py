#!/usr/bin/env python3
"""The paper's Fig. 5: the brute-force bifurcation diagram at r = 0.8 after 10000 transient impacts.

As scripts/figures.manifest draws it with the CLI,

    chatter bifurcation --kappa 0.3:2.2:1000 --r 0.8 --transient 10000 --record 10 --ics 10 --zeno stall

(the paper's pure map: an orbit stops at its first accumulation point), here through the Python
package and matplotlib: flight time of the 10 recorded impacts of each of the 10 starts against
kappa. The same diagram as the CLI's, point for point.

Usage: fig5_brute_force.py OUT.png [--kappa-points N] [--threads T]
"""
import argparse
import time

import matplotlib

matplotlib.use("Agg")  # no display: the figure goes to a file
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import chatter  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", help="the PNG to write")
    parser.add_argument("--kappa-points", type=int, default=1000, help="kappa values from 0.3 to 2.2 (Fig. 5: 1000)")
    parser.add_argument("--threads", type=int, default=0, help="0: all cores")
    args = parser.parse_args()

    start = time.perf_counter()
    d = chatter.bifurcation(f"0.3:2.2:{args.kappa_points}", "0.8", transient=10000, record=10, initial_conditions=10,
                            zeno="stall", threads=args.threads)
    seconds = time.perf_counter() - start

    # One point per recorded impact: kappa repeated over the starts and the records.
    kappa = np.broadcast_to(d.kappa[:, None, None], d.flight_time.shape).ravel()
    flight = d.flight_time.ravel()
    top = min(float(flight.max()), 12.0) + 0.1

    fig, ax = plt.subplots(figsize=(8, 5), dpi=150)
    ax.scatter(kappa, flight, s=1.5, c="k", marker=".", linewidths=0, rasterized=True)
    ax.set_xlim(float(d.kappa[0]), float(d.kappa[-1]))
    # Below zero, so that the accumulation points (flight time 0) are not hidden under the axis.
    ax.set_ylim(-0.03 * top, top)
    ax.set_xlabel("κ")
    ax.set_ylabel("flight time (periods)")
    ax.set_title("Brute force, r = 0.8, 10000 transient impacts, 10 starts, zeno = stall (Fig. 5)")
    fig.tight_layout()
    fig.savefig(args.out)
    stuck = np.count_nonzero(d.event == "stuck")
    print(f"{args.out}: {flight.size} points ({stuck} at accumulation points) in {seconds:.1f} s")


if __name__ == "__main__":
    main()
