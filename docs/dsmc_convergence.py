#!/usr/bin/python3
"""PNG of the DSMC convergence measurement from docs/dsmc_convergence.csv (written by the
validation test DsmcConvergence.TimeStepAndCellHeight, tests/validation/dsmc/).

    /usr/bin/python3 docs/dsmc_convergence.py [CSV] [PNG]
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# Plots |X(h) - X_inf| against the knob h in units of the densest layer's mean free time / path,
# X = grain-grain collisions per grain per cycle, X_inf the limit fitted by the test (free
# parameter of X(h) = X_inf + C h^p), with the replica standard errors, the fitted power laws and
# a slope-2 guide. Open symbols: X above the fitted limit.

src = sys.argv[1] if len(sys.argv) > 1 else "docs/dsmc_convergence.csv"
dst = sys.argv[2] if len(sys.argv) > 2 else "docs/dsmc_convergence.png"
rows = list(csv.reader(open(src)))
fits = {r[1]: r for r in rows if r and r[0] == "fit"}
scale = next(r for r in rows if r and r[0] == "scale")
tau, lam = float(scale[2]), float(scale[4])

fig, ax = plt.subplots(figsize=(6.4, 4.6))
for knob, colour, marker, label, unit in (
    ("time_step", "#1f77b4", "o", "time step / mean free time", tau),
    ("cell_height", "#d62728", "s", "layer height / mean free path", lam),
):
    d = [r for r in rows if r and r[0] == knob]
    x = np.array([float(r[3]) for r in d])
    err = np.array([float(r[7]) for r in d])
    se = np.array([float(r[6]) for r in d])
    f = fits[knob]
    p, p_se, limit = float(f[3]), float(f[5]), float(f[7])
    y = np.array([float(r[5]) for r in d])
    # C from the fitted limit and order (weighted least squares of y - limit on (x * unit)^p)
    h = x * unit
    w = 1.0 / se**2
    C = np.sum(w * (y - limit) * h**p) / np.sum(w * h ** (2 * p))
    for xi, ei, si in zip(x, err, se):
        ax.errorbar(xi, abs(ei), yerr=si, fmt=marker, color=colour,
                    mfc="white" if ei > 0 else colour, capsize=2)
    xs = np.geomspace(x.min(), x.max(), 50)
    ax.plot(xs, abs(C) * (xs * unit) ** p, color=colour,
            label=f"{label}: order {p:.2f} ± {p_se:.2f}")
xs = np.array([0.1, 1.0])
ax.plot(xs, 1e-1 * xs**2, "--", color="gray", label="slope 2")
ax.set_xscale("log")
ax.set_yscale("log")
ax.set_xlabel("knob / local scale (densest layer)")
ax.set_ylabel("|collisions per grain per cycle − fitted limit|")
ax.set_title("DSMC convergence, driven bed 3 grains/σ², Boltzmann", fontsize=10)
ax.legend(fontsize=8, loc="lower right")
fig.tight_layout()
fig.savefig(dst, dpi=120)
print("wrote", dst)
