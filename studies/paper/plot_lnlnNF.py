#!/usr/bin/python3
"""Fig. lnlnNF: ln(-ln(f/f0)) against ln c_x for frictionless spheres (cases of kurtosis_NF),
f averaged over 20 sigma above shaker's steady height z_s (the paper: steady region above 100 sigma
for frictionless spheres, windows not stated) and all sampled phases. Paper: alpha = 2.0 at small
c; tails 1.65, 1.85, 1.9. Error bars: Poisson, propagated. Usage: plot_lnlnNF.py [OUTDIR [FIGDIR]]"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the study folder
from shaker_io import paper as C  # noqa: E402

if __name__ == "__main__":
    sys.exit(C.plot_lnln(sys.argv, C.NF_SWEEP, [None, None, None], "lnlnNF", "stretched exponentials, frictionless e sweep",
                         paper="paper: α = 2.0 (small c), tails 1.65, 1.85, 1.9"))
