#!/usr/bin/python3
"""PNG of the density profiles of the two convergence beds of docs/dsmc_results.md (3 and
2.5 grains/sigma^2) at several layer heights, from runs of build/tests/validation/dsmc/dsmc_bed_probe.

    /usr/bin/python3 docs/dsmc_profiles.py [BUILD_DIR] [PNG]
"""
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

build = sys.argv[1] if len(sys.argv) > 1 else "build"
dst = sys.argv[2] if len(sys.argv) > 2 else "docs/dsmc_profiles.png"
probe = os.path.join(build, "tests/validation/dsmc/dsmc_bed_probe")
if not os.access(probe, os.X_OK):
    sys.exit(f"error: {probe}: not found (build the project first)")

# The 3 grains/sigma^2 bed is a floating layer with a cusped peak that sharpens as the layers are
# refined; the 2.5 grains/sigma^2 bed a smooth hump the layers resolve. One probe run per bed and
# layer height (weight 1/4, dt = phi/32 periods, 30 + 200 cycles, seed 1); the volume fraction is
# averaged over 8 phases per cycle.
heights = (2.0, 1.0, 0.25, 0.125)
fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
with tempfile.TemporaryDirectory() as tmp:
    for ax, per_area in zip(axes, (3.0, 2.5)):
        for dz in heights:
            out = os.path.join(tmp, f"p_{per_area}_{dz}.txt")
            subprocess.run([probe, "0.0193136", str(dz), "200", "30", "1", "0.25", str(per_area), "0", out],
                           check=True, stdout=subprocess.DEVNULL)
            z, nu = np.loadtxt(out, unpack=True)
            # 0.25 sigma bins for the eye (the file has 0.05)
            k = 5
            zc = z[: len(z) // k * k].reshape(-1, k).mean(axis=1)
            nc = nu[: len(nu) // k * k].reshape(-1, k).mean(axis=1)
            ax.plot(zc, nc, lw=1.2, label=f"dz = {dz:g}σ (peak ν {nc.max():.3f})")
        ax.set_xlim(-3, 45)
        ax.set_xlabel("height z (σ)")
        ax.set_ylabel("volume fraction ν (8 phases averaged)")
        ax.set_title(f"{per_area:g} grains/σ², Boltzmann, weight 1/4", fontsize=10)
        ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(dst, dpi=100)
print("wrote", dst)
