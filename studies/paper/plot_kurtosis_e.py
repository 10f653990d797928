#!/usr/bin/python3
"""Fig. kurtosis_e: gamma4(z) at ft = -0.2 for e = 0.95, 0.9, 0.85 (mu = 0.5, beta0 = 0.35) at
V_max = 0.40, 0.55, 0.66 m/s. Error bars: one standard error. Usage: plot_kurtosis_e.py [OUTDIR [FIGDIR]]"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the study folder
from shaker_io import paper as C  # noqa: E402

if __name__ == "__main__":
    sys.exit(C.plot_kurtosis(sys.argv, C.E_SWEEP, "kurtosis_e", "γ$_4$ for three e (μ = 0.5)"))
