"""The paper's Fig. 12 from Python: the return number R of the detachment trajectory against kappa
at r = 0.8, computed in double and checked against quad (chatter.return_number), drawn as
log10(1 + R) with the values quad confirms apart from those it does not.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/fig12_return_numbers.py fig12.png [points]

points: the kappa grid on [1.25, 2] (default 400; ./run draws the CLI's with 2000).
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import chatter  # noqa: E402


def main(path, points=400):
    kappa = np.linspace(1.25, 2.0, points)
    max_impacts = 10000
    t = chatter.return_number(kappa, 0.8, precision="double,quad", max_impacts=max_impacts)
    returned = t.status == "returned"
    trusted = returned & t.converged
    doubtful = returned & ~t.converged
    none = t.status == "no-return"
    top = np.log10(1 + max_impacts)
    fig, ax = plt.subplots(figsize=(9, 4.5))
    ax.scatter(kappa[doubtful], np.log10(1 + t.R[doubtful]), s=4, color="orange", label="not confirmed by quad")
    ax.scatter(kappa[trusted], np.log10(1 + t.R[trusted]), s=6, color="navy", label="confirmed by quad")
    ax.scatter(kappa[none], np.full(none.sum(), top + 0.25), s=4, color="firebrick", label="no return")
    ax.axvline(chatter.kappa_hat(0.8).below, color="grey", lw=0.8, ls="--", label="kappa_hat(0.8)")
    ax.set_ylim(-0.2, top + 0.6)
    ax.set_xlabel("kappa")
    ax.set_ylabel("log10(1 + R)")
    ax.set_title(f"return number R, r = 0.8, R_max = {max_impacts}: {trusted.sum()} of {points} confirmed")
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(f"{path}: {returned.sum()} returned, {trusted.sum()} confirmed by quad, {none.sum()} no return")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 400)
