#!/usr/bin/python3
"""Are the errors of window averages right? Compares the seed-to-seed scatter of window means
(shaker_io.stats.window_mean) of one scene's seeds with the rms of the single-run errors (1 is right) and
prints a markdown table (the calibration of docs/validation.md §3.2).
Usage: window_check.py DIR   (every DIR/*.h5 a seed of the same scene, at least 3), e.g. after
  for s in $(seq 16); do build/shaker run scenes/default.toml -o DIR/s$s.h5 --set scene.seed=$s; done"""
import glob
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the study folder
import numpy as np  # noqa: E402

from shaker_io import paper as C  # noqa: E402

# Window means average phases and slabs and take the jackknife of the average with its AR(1)
# factor; each ratio has a relative error of about 1/sqrt(2 (n - 1)) for n seeds. The slabs' own
# errors combined as independent are shown beside it.
WINDOWS = [("gamma3", 35, 55), ("gamma3", 35, 100), ("gamma4", 35, 55), ("gamma4", 55, 75), ("nu", 10, 20),
           ("nu", 40, 50), ("T", 10, 20), ("T", 40, 50), ("Tz", 60, 80),
           ("gamma4", 40, 41), ("gamma4", 60, 61), ("nu", 40, 41)]  # single slabs, phases averaged


def main(argv):
    if len(argv) != 2:
        C.fail("usage: window_check.py DIR")
    files = sorted(glob.glob(os.path.join(argv[1], "*.h5")))
    files = [f for f in files if not f.endswith("checkpoint.h5")]
    if len(files) < 3:
        C.fail(f"{argv[1]}: need at least 3 results (seeds), found {len(files)}")
    runs = [C.load(argv[1], os.path.basename(f)[:-3]) for f in files]
    print(f"{len(runs)} seeds; ratios of the seed scatter to the rms single-run error (1 = right, "
          f"±{100 / np.sqrt(2 * (len(runs) - 1)):.0f}%)\n")
    print("| field, window | mean over seeds | seed scatter | window_mean error | ratio | slabs as independent | ratio |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for key, a, b in WINDOWS:
        r = []
        for d in runs:
            m, e = C.window_mean(d, key, a, b)
            v, ve = C.time_avg(d, key)
            sel = C.zrange(d, a, b) & np.isfinite(v) & np.isfinite(ve)
            r.append((m, e, np.sqrt(np.sum(ve[sel] ** 2)) / max(sel.sum(), 1)))
        r = np.array(r)
        if not np.all(np.isfinite(r)):
            print(f"| {key}, {a}–{b}σ | no estimate in every run | | | | | |")
            continue
        s = r[:, 0].std(ddof=1)
        jk, ind = np.sqrt(np.mean(r[:, 1] ** 2)), np.sqrt(np.mean(r[:, 2] ** 2))
        print(f"| {key}, {a}–{b}σ | {r[:, 0].mean():.4g} | {s:.3g} | {jk:.3g} | {s / jk:.2f} | {ind:.3g} | {s / ind:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
