"""A walk through the paper with the chatter package, cell by cell (# %% cells: run it whole, or
cell by cell in an editor that knows them). Each cell computes one object of the paper and draws it.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/walkthrough.py OUT_DIR

writes walkthrough-1-motion.png ... walkthrough-4-return-numbers.png into OUT_DIR and prints what
each cell found.
"""

# %% Set-up: the ball on a table moving as sin(2 pi t), kappa its acceleration ratio, r the restitution.
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import chatter  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "."
os.makedirs(out, exist_ok=True)
r = 0.8


def save(fig, name):
    path = os.path.join(out, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print(f"  -> {path}")


# %% 1. The motion in time (Figs. 1-2): impacts, a chattering episode that comes to rest at an
# accumulation point, then sticking until the table's acceleration lifts the ball off again.
m = chatter.simulate(1.2, r, 6.0, samples=3000)
print(f"1. kappa = 1.2: {m.impacts} impacts and {m.accumulations} accumulation points in 6 periods")
fig, ax = plt.subplots(figsize=(8, 3))
ax.plot(m.t, m.gap, color="navy", lw=1.2)
ax.set_xlabel("t (periods)")
ax.set_ylabel("gap xi between ball and table")
save(fig, "walkthrough-1-motion.png")

# %% 2. The impact map P: one step from (tau, w) to the next impact, here on a whole grid of states
# at once (numpy arrays in, arrays out), and an orbit of 20000 impacts in the (tau mod 1, w) plane.
P = chatter.ImpactMap(1.8, r)
tau, w = np.meshgrid(np.linspace(0, 1, 200), np.linspace(0.05, 3, 150))
step = P.forward(tau, w)
print(f"2. P on {tau.size} states: flight times from {step.flight_time.min():.3f} to {step.flight_time.max():.3f}")
o = chatter.orbit(1.8, r, 0.0, 1.0, n=20000)
fig, ax = plt.subplots(figsize=(6, 4))
ax.scatter(o.tau % 1, o.w, s=0.3, color="navy")
ax.set_xlabel("tau mod 1")
ax.set_ylabel("w")
ax.set_title(f"20000 impacts at kappa = 1.8, r = {r}")
save(fig, "walkthrough-2-orbit.png")

# %% 3. The lambda-map of section 5 and the threshold kappa_hat of sections 3-6: below kappa_hat the
# trajectory from the detachment point rests before the next detachment instant.
lam = np.linspace(0.01, 0.6, 200)
L = chatter.lambda_map(r, lam=lam)
k = chatter.kappa_hat(r)
print(f"3. lambda_inf = {L.lambda_inf:.6f}; kappa_hat({r}) = {k.kappa_hat} ({k.digits} digits)")
fig, ax = plt.subplots(figsize=(5, 4))
ax.plot(lam, lam, color="grey", lw=1)
ax.plot(lam, L.f, color="navy")
ax.plot([L.lambda_inf], [L.lambda_inf], "o", color="firebrick")
ax.set_xlabel("lambda")
ax.set_ylabel("f(lambda)")
save(fig, "walkthrough-3-lambda-map.png")

# %% 4. Return numbers (Fig. 12): impacts of the detachment trajectory before it enters the chattering
# region again, in double and checked against quad; few are confirmed, the paper's paradox.
kappa = np.linspace(1.25, 2.0, 120)
R = chatter.return_number(kappa, r, max_impacts=5000)
ok = (R.status == "returned") & R.converged
print(f"4. {np.count_nonzero(R.status == 'returned')} of {kappa.size} return; quad confirms {ok.sum()}")
fig, ax = plt.subplots(figsize=(8, 3.5))
back = R.status == "returned"
ax.scatter(kappa[back & ~ok], np.log10(1 + R.R[back & ~ok]), s=5, color="orange", label="not confirmed")
ax.scatter(kappa[ok], np.log10(1 + R.R[ok]), s=8, color="navy", label="confirmed by quad")
ax.axvline(k.below, color="grey", ls="--", lw=0.8)
ax.set_xlabel("kappa")
ax.set_ylabel("log10(1 + R)")
ax.legend(fontsize=8)
save(fig, "walkthrough-4-return-numbers.png")
