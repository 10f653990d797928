"""Validation: the hybrid against the pure-MD reference (ctest -L validation). The default scene
(the paper's reference case, Moon, Swift & Swinney, Phys. Rev. E 69, 031301 (2004),
doi:10.1103/PhysRevE.69.031301, on a 50 sigma bottom) in mode md and in mode hybrid (default band,
35-45 sigma), seeds 1..6 each: Welch's t on region-averaged nu, T and T_z/T_x, asserted |t| < 4.
"""
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "studies"))
import shaker_output  # noqa: E402

# Each run (the default scene's 40 sampled cycles) gives one number per quantity and region: the
# phase- and height-averaged nu, T and T_z/T_x below the band (5 <= z < 35), in it (35 <= z < 45)
# and above it (45 <= z < 100). The six runs of a mode give a mean and a seed-to-seed standard
# error (which includes every correlation between heights and cycles); Welch's t compares the two
# modes. |t| < 4 for all nine comparisons: each has a false-alarm probability of about 0.3% with
# ~10 degrees of freedom, about 3% for the nine together.
SEEDS = range(1, 7)
REGIONS = {"below": (5.0, 35.0), "band": (35.0, 45.0), "above": (45.0, 100.0)}


def run(shaker, scene, out, mode, seed):
    subprocess.run([shaker, "run", scene, "-o", out, "--force", "--quiet", "--set", f'scene.mode="{mode}"',
                    "--set", f"scene.seed={seed}"], check=True)
    f = shaker_output.load(out)
    z = f["/profiles/z"]
    nu = np.nanmean(f["/profiles/nu"], axis=0)
    T = np.nanmean(f["/profiles/T"], axis=0)
    an = np.nanmean(f["/profiles/Tz"] / f["/profiles/Tx"], axis=0)
    out = {}
    for name, (lo, hi) in REGIONS.items():
        m = (z >= lo) & (z < hi)
        out[name] = {"nu": nu[m].mean(), "T": np.nanmean(T[m]), "Tz/Tx": np.nanmean(an[m])}
    return out


def main():
    shaker, scene = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as d, ThreadPoolExecutor(max_workers=2) as ex:
        futs = {(mode, s): ex.submit(run, shaker, scene, os.path.join(d, f"{mode}_{s}.h5"), mode, s)
                for mode in ("md", "hybrid") for s in SEEDS}
        res = {k: f.result() for k, f in futs.items()}
    worst = 0.0
    for region in REGIONS:
        for q in ("nu", "T", "Tz/Tx"):
            a = np.array([res[("md", s)][region][q] for s in SEEDS])
            b = np.array([res[("hybrid", s)][region][q] for s in SEEDS])
            se = np.sqrt(a.var(ddof=1) / len(a) + b.var(ddof=1) / len(b))
            t = (b.mean() - a.mean()) / se
            worst = max(worst, abs(t))
            print(f"{region:6s} {q:6s} md {a.mean():.5g} hybrid {b.mean():.5g} rel {(b.mean() - a.mean()) / a.mean():+.4f} "
                  f"+- {se / a.mean():.4f}  t = {t:+.2f}")
    print(f"worst |t| = {worst:.2f} (allowed < 4)")
    return 0 if worst < 4.0 else 1


if __name__ == "__main__":
    sys.exit(main())
