#!/usr/bin/python3
"""How much of the measured kurtosis gamma4 of c_x is lateral structure? Computes the kurtosis of
the mixture of the columns' Gaussians (horizontal temperature T_i, mean flow U_i) from the lateral
map (/lateral, with vy_sum and vh2_sum) and sets it beside the measured gamma4 of the same heights.
Usage: lateral_kurtosis.py RESULT.h5 [RESULT.h5 ...]  (prints a markdown table per file)
"""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the study folder
import lateral  # noqa: E402


def load(path):
    d = lateral.load(path)
    if "vh2_sum" not in d:
        sys.exit(f"{path}: no /lateral/vh2_sum (needs a shaker that writes the horizontal sums)")
    d["width"] = float(d["column_width"][0]) * d["counts"].shape[-1]
    return d


# The pooled c_x of a slab mixes columns of different T_i and U_i; a mixture of Gaussians has
# gamma4 > 0 even where every column is Maxwellian. Per band and phase, columns i with n_i grains
# (summed over the sampled cycles):
#   U_i = (sum v_x, sum v_y) / n_i,  T_i = (sum (v_x^2 + v_y^2) / n_i - |U_i|^2) / 2;
# the x and y components of column i are taken as Gaussians N(U_i, T_i), pooled with weights n_i
# around the band's mean; gamma4_mix = M4 / M2^2 - 3 of that mixture (exact for Gaussian columns).
# Noise: T_i from n_i correlated samples scatters by var(T_i) = g (2 + gamma4) T_i^2 / (2 n_i),
# which adds about 3 <var(T_i)> / T^2 to gamma4_mix; g is the correlation factor of the band
# (batch-means error of T_x over its naive error, from /profiles) and gamma4 the measured one. The
# table gives gamma4_mix with that bias subtracted ("corrected") and the bias itself. Measured
# gamma4: the count-weighted mean of /profiles/gamma4 over the band's slabs. All values are
# averages over the sampled phases. Bands whose columns hold fewer than 50 grains on average are
# skipped.
def band_rows(d):
    edges = d["band_edges"]
    z = d["z"]
    rows = []
    for b in range(len(edges) - 1):
        sel = (z >= edges[b]) & (z < edges[b + 1])
        if not sel.any():
            continue
        mix, bias, meas, ncol = [], [], [], []
        for p in range(d["counts"].shape[0]):
            n = d["counts"][p, b].ravel()
            if n.mean() < 50 or np.any(n <= 1):
                continue
            ux, uy = d["vx_sum"][p, b].ravel() / n, d["vy_sum"][p, b].ravel() / n
            T = 0.5 * (d["vh2_sum"][p, b].ravel() / n - ux ** 2 - uy ** 2)
            w = n / n.sum()
            m2 = m4 = 0.0
            for u in (ux, uy):
                dd = u - np.sum(w * u)
                m2 += np.sum(w * (T + dd ** 2)) / 2
                m4 += np.sum(w * (3 * T ** 2 + 6 * T * dd ** 2 + dd ** 4)) / 2
            g4 = d["gamma4"][p, sel]
            cnt = d["vdf"][p, sel].sum(axis=1)
            ok = np.isfinite(g4) & (cnt > 0)
            g4m = np.sum(cnt[ok] * g4[ok]) / cnt[ok].sum()
            # correlation factor of the band: batch error of T_x against its naive error
            tx, txe = d["Tx"][p, sel], d["Tx_err"][p, sel]
            naive = tx * np.sqrt((2 + np.clip(g4, -1.5, None)) / np.where(cnt > 0, cnt, np.nan))
            gfac = np.nanmedian((txe / naive) ** 2)
            gfac = max(gfac, 1.0) if np.isfinite(gfac) else 1.0
            tbar = np.sum(w * T)
            b_noise = 3 * np.sum(w * gfac * (2 + g4m) * T ** 2 / (2 * n)) / tbar ** 2
            mix.append(m4 / m2 ** 2 - 3)
            bias.append(b_noise)
            meas.append(g4m)
            ncol.append(n.mean())
        if mix:
            rows.append((edges[b], edges[b + 1], np.mean(ncol), np.mean(meas), np.mean(mix), np.mean(bias),
                         np.mean(mix) - np.mean(bias)))
    return rows


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    for path in argv[1:]:
        d = load(path)
        nc = d["counts"].shape[-1]
        print(f"\n{path}: width {d['width']:.0f}σ, {nc} x {nc} columns\n")
        print("| band (σ) | grains per column | γ4 measured | γ4 of the column mixture | noise bias | mixture, corrected |")
        print("| --- | --- | --- | --- | --- | --- |")
        for lo, hi, n, meas, mix, bias, corr in band_rows(d):
            print(f"| {lo:g}–{hi:g} | {n:.0f} | {meas:+.3f} | {mix:+.3f} | {bias:.3f} | {corr:+.3f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
