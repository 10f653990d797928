#!/usr/bin/python3
"""Fig. kurtosis_NF: gamma4(z) at ft = -0.2 of frictionless spheres (mu = 0) for e = 0.95, 0.9,
0.85 at V_max = 0.40, 0.55, 0.66 m/s. Error bars: one standard error.
Usage: plot_kurtosis_NF.py [OUTDIR [FIGDIR]]"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the study folder
from shaker_io import paper as C  # noqa: E402

if __name__ == "__main__":
    sys.exit(C.plot_kurtosis(sys.argv, C.NF_SWEEP, "kurtosis_NF", "γ$_4$ of frictionless spheres for three e"))
