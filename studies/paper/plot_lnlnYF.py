#!/usr/bin/python3
"""Fig. lnlnYF: ln(-ln(f/f0)) against ln c_x for the e sweep (frictional, mu = 0.5), f averaged
over the paper's height ranges (30-45, 40-55, 45-60 sigma for e = 0.95, 0.9, 0.85) and all
sampled phases; stretched-exponential slopes alpha fitted at small c and in the tail.
Paper: alpha = 1.9 at small c; tails 1.2, 1.4, 1.6. Error bars: Poisson, propagated.
Usage: plot_lnlnYF.py [OUTDIR [FIGDIR]]"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the study folder
from shaker_io import paper as C  # noqa: E402

WINDOWS = [(30, 45), (40, 55), (45, 60)]

if __name__ == "__main__":
    sys.exit(C.plot_lnln(sys.argv, C.E_SWEEP, WINDOWS, "lnlnYF", "stretched exponentials, frictional e sweep",
                         paper="paper: α = 1.9 (small c), tails 1.2, 1.4, 1.6"))
