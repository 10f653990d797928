#!/usr/bin/python3
"""Fig. kurtosis_mu: gamma4(z) at ft = -0.2 for mu = 0.1, 0.3, 0.5 (e = 0.9, beta0 = 0.35,
V_max = 0.55 m/s). The paper does not state its three mu values; these are our choice.
Error bars: one standard error. Usage: plot_kurtosis_mu.py [OUTDIR [FIGDIR]]"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the study folder
from shaker_io import paper as C  # noqa: E402

if __name__ == "__main__":
    sys.exit(C.plot_kurtosis(sys.argv, C.MU_SWEEP, "kurtosis_mu", "γ$_4$ for three μ (e = 0.9, V$_{max}$ = 0.55 m/s)"))
