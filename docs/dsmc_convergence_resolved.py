#!/usr/bin/python3
"""PNG of the cell-height convergence in the resolved bed (2.5 grains/sigma^2) from
docs/dsmc_convergence_resolved.csv (written by the validation test
DsmcConvergence.CellHeightResolvedBed, tests/validation/dsmc/validate_dsmc_convergence.cpp).

    /usr/bin/python3 docs/dsmc_convergence_resolved.py [CSV] [PNG]"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# Left: the collision rate X (grain-grain collisions per grain per cycle) against the layer height
# at each weight W, with the replica standard errors and the joint fit
# X = X_inf + C dz^p + D W / dz. Right: the cell-height error proper, X - X_inf - D W / dz, on log
# axes against dz / lambda (lambda: mean free path of the densest 1-sigma slab), with C dz^p and a
# slope-2 guide; open symbols: error of the other sign.

src = sys.argv[1] if len(sys.argv) > 1 else "docs/dsmc_convergence_resolved.csv"
dst = sys.argv[2] if len(sys.argv) > 2 else "docs/dsmc_convergence_resolved.png"
rows = list(csv.reader(open(src)))
head = rows[0]
data = [r for r in rows[1:] if r and r[0] not in ("fit", "scale")]
fit = next(r for r in rows if r and r[0] == "fit")
scale = next(r for r in rows if r and r[0] == "scale")
col = {name: i for i, name in enumerate(head)}
p, p_se = float(fit[3]), float(fit[5])
limit, C, D = float(fit[7]), float(fit[9]), float(fit[11])
chi2_val, dof = fit[14].split("/")
chi2 = f"{float(chi2_val):.1f}/{dof}"
lam = float(scale[2])

W = np.array([float(r[col["weight"]]) for r in data])
dz = np.array([float(r[col["dz_sigma"]]) for r in data])
x = np.array([float(r[col["collisions_per_grain_cycle"]]) for r in data])
se = np.array([float(r[col["se"]]) for r in data])

fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.3))
colours = ["#1f77b4", "#d62728", "#2ca02c"]
hs = np.geomspace(dz.min(), dz.max(), 80)
for k, w in enumerate(sorted(set(W), reverse=True)):
    m = W == w
    c = colours[k % len(colours)]
    a.errorbar(dz[m], x[m], yerr=se[m], fmt="o", color=c, capsize=2, label=f"weight {w:g}")
    a.plot(hs, limit + C * hs**p + D * w / hs, color=c, lw=1)
    err = x[m] - limit - D * w / dz[m]
    for h, e, s in zip(dz[m] / lam, err, se[m]):
        b.errorbar(h, abs(e), yerr=s, fmt="o", color=c, mfc="white" if e > 0 else c, capsize=2)
a.axhline(limit, color="gray", ls=":", label=f"fitted limit {limit:.4f}")
a.set_xscale("log")
a.set_xlabel("layer height dz (σ)")
a.set_ylabel("collisions per grain per cycle")
a.set_title("X = X∞ + C dz^p + D W/dz (joint fit)", fontsize=10)
a.legend(fontsize=8)
b.plot(hs / lam, abs(C) * hs**p, color="black", lw=1, label=f"order {p:.2f} ± {p_se:.2f} (χ² {chi2})")
g = np.array([0.2, 2.0])
b.plot(g, abs(C) * (g * lam) ** 2 * 0.5, "--", color="gray", label="slope 2")
b.set_xscale("log")
b.set_yscale("log")
b.set_ylim(1e-4, 0.1)
b.set_xlabel("dz / λ (densest slab)")
b.set_ylabel("|X − X∞ − D W/dz|")
b.set_title("cell-height error, 2.5 grains/σ², Boltzmann", fontsize=10)
b.legend(fontsize=8, loc="upper left")
fig.tight_layout()
fig.savefig(dst, dpi=100)
print("wrote", dst)
