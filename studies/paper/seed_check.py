#!/usr/bin/python3
"""Are the error bars right? Compares two replicas (different scene.seed) of the paper's cases,
case by case: the steady-region gamma4 and the share of grains above 35 sigma; prints a markdown
table and the rms of the differences in combined errors (1 if the error bars were complete).
Usage: seed_check.py OUT_SEED1 OUT_SEED2   (e.g. the workflow's studies/out/paper_w50 and
studies/out/paper_seed2_w50: its seed_check rule)"""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the study folder
import numpy as np  # noqa: E402

from shaker_io import paper as C  # noqa: E402
from table import steady_gamma4  # noqa: E402


def main(argv):
    if len(argv) < 3:
        C.fail("usage: seed_check.py OUT_SEED1 OUT_SEED2")
    o1, o2 = argv[1], argv[2]
    cases = sorted(f[:-3] for f in os.listdir(o2) if f.endswith(".h5") and not f.endswith("checkpoint.h5")
                   and os.path.exists(os.path.join(o1, f)))
    if not cases:
        C.fail(f"no case has a result in both {o1} and {o2}")
    print("| case | γ4, z_s to z_s + 20σ: first | second | difference / combined error | grains above 35σ: first / second |")
    print("| --- | --- | --- | --- | --- |")
    z = []
    for c in cases:
        a, b = C.load(o1, c), C.load(o2, c)
        # Time average over z_s to z_s + 20 sigma, as table.py; its error is the jackknife of the
        # window average (shaker_io.stats.window_mean), which keeps the correlation between slabs.
        ga, gb = steady_gamma4(a), steady_gamma4(b)
        r = (gb[0] - ga[0]) / np.hypot(ga[1], gb[1])
        z.append(r)
        print(f"| {c} | {ga[0]:.3f} ± {ga[1]:.3f} | {gb[0]:.3f} ± {gb[1]:.3f} | {r:+.1f} | "
              f"{C.share_above(a, 35.0):.1f}% / {C.share_above(b, 35.0):.1f}% |")
    print(f"\nrms of the differences: {np.sqrt(np.mean(np.square(z))):.2f} combined errors over {len(z)} cases "
          "(1 if the error bars were complete)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
