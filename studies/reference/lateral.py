#!/usr/bin/python3
"""Is the vibrated bed laterally uniform, or does a mean flow / standing structure develop? Prints,
per height band of the lateral map (/lateral, docs/output.md), the column density contrast and the
spread of the column-mean v_z and v_x against their noise, and plots two bands' maps.
Usage: lateral.py RESULT.h5 OUTDIR [--bands I J] [--compare OTHER.h5]  -> OUTDIR/lateral_maps.png
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from shaker_io import shaker_output  # noqa: E402


def load(path):
    f = shaker_output.load(path, check=False)
    if "/lateral/counts" not in f:
        sys.exit(f"{path}: no /lateral map (a vibrated_bed result of a shaker with the lateral map is needed)")
    shaker_output.check_shapes(f)
    d = f.group("/lateral")  # every map the file has
    for k in ("z", "nu", "Tz", "Tx", "Tx_err", "gamma4", "phase"):
        d[k] = f["/profiles/" + k]
    d["vdf"] = f["/vdf/counts"]
    d["grains"] = int(f.attrs["/run"]["grains"])
    d["scene"] = f.attrs["/scene"]["toml"]
    return d


def sample_cycles(scene):
    for line in scene.splitlines():
        if line.strip().startswith("sample_cycles"):
            return int(line.split("=")[1])
    return None


def band_temperature(d, key, lo, hi):
    """[np] nu-weighted mean of /profiles/<key> over the slabs whose centres lie in [lo, hi)."""
    z, nu, T = d["z"], d["nu"], d[key]
    inside = (z >= lo) & (z < hi)
    w = np.where(np.isfinite(T[:, inside]), nu[:, inside], 0.0)
    t = np.where(np.isfinite(T[:, inside]), T[:, inside], 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        return (w * t).sum(axis=1) / w.sum(axis=1)


# Column-mean v: per phase p, u = vsum / counts minus the band mean at that phase (the whole bed
# breathes with the plate); its noise per column sqrt(T / count), with T the band's nu-weighted mean
# temperature of that component at that phase (grains one cycle apart taken as independent).
# chi2 = mean over phases and columns of (u / noise)^2: about 1 without lateral velocity structure.
# The time-averaged map U (phases pooled, count-weighted) is compared by its spread (std over
# columns) with its rms noise.
def velocity_stats(counts, vsum, T):
    """counts, vsum: [np, nc, nc] of one band; T: [np] band temperature of that component."""
    n = counts
    with np.errstate(invalid="ignore", divide="ignore"):
        band_mean = vsum.sum(axis=(1, 2)) / n.sum(axis=(1, 2))  # [np]
        dev = vsum - band_mean[:, None, None] * n             # sum of (v - band mean) per column
        u = dev / n
        noise = np.sqrt(T[:, None, None] / n)
        z = u / noise
        chi2 = float(np.nanmean(z[n > 0] ** 2))
        npool = n.sum(axis=0)
        U = dev.sum(axis=0) / npool                                   # [nc, nc]
        U_noise = np.sqrt((T[:, None, None] * n).sum(axis=0)) / npool  # [nc, nc]
    ok = npool > 0
    return {"chi2": chi2, "U": U, "spread": float(np.std(U[ok])), "noise": float(np.sqrt(np.mean(U_noise[ok] ** 2))),
            "band_mean": band_mean}


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    path, outdir = argv[1], argv[2]
    d = load(path)
    edges, C = d["band_edges"], d["counts"]
    npha, nb, nc, _ = C.shape
    cw = float(d["column_width"][0])
    S = sample_cycles(d["scene"])
    os.makedirs(outdir, exist_ok=True)
    print(f"{path}: {nc} x {nc} columns of {cw:.4g} sigma, {nb} bands, {npha} phases, {S} sampled cycles, "
          f"{d['grains']} grains")
    print("band (sigma)   grains/snap  mean N/col  contrast  Poisson  ratio  phase var/mean   "
          "chi2_vz  spread U_z  noise U_z  corr(N,U_z)   chi2_vx  spread U_x  noise U_x")
    rows = []
    # nb bands, nc x nc columns, np sampled phases, S sampled cycles. Column count N[b, iy, ix]:
    # grains of band b in the column, summed over the S cycles and np phases. Density contrast: std /
    # mean of N over the columns of a band, against the Poisson expectation 1 / sqrt(mean N) of
    # independent snapshots of a uniform gas; the ratio contrast / Poisson is sqrt(var / mean) of N.
    # Snapshots of one run are not independent (a grain needs many cycles to cross a column), so
    # even a uniform bed can exceed 1 by up to sqrt(np S x var/mean of one snapshot); a time-averaged
    # map that keeps its contrast (and persists, --compare) is a standing structure or a mean flow.
    for b in range(nb):
        cb = C[:, b]                     # [np, nc, nc]
        N = cb.sum(axis=0)               # time- and phase-summed map
        m = N.mean()
        contrast = N.std() / m if m > 0 else np.nan
        poisson = 1 / np.sqrt(m) if m > 0 else np.nan
        # var/mean of the per-phase (cycle-summed) maps, averaged over phases: a phase-resolved view.
        snap = np.mean([cb[p].var() / cb[p].mean() if cb[p].mean() > 0 else np.nan for p in range(npha)])
        Tz = band_temperature(d, "Tz", edges[b], edges[b + 1])
        Tx = band_temperature(d, "Tx", edges[b], edges[b + 1])
        vz = velocity_stats(cb, d["vz_sum"][:, b], Tz)
        vx = velocity_stats(cb, d["vx_sum"][:, b], Tx)
        # corr(N, U_z): a convection roll lifts grains where they are dense or dilute, so |corr| well
        # above 1 / sqrt(nc^2) is a sign of a mean flow rather than noise.
        ok = np.isfinite(vz["U"])
        corr = float(np.corrcoef(N[ok].ravel(), vz["U"][ok].ravel())[0, 1]) if ok.sum() > 2 and N.std() > 0 else np.nan
        per_snap = C[:, b].sum() / (npha * S) if S else np.nan
        rows.append((b, N, vz["U"]))
        print(f"[{edges[b]:5.4g}, {edges[b + 1]:5.4g})  {per_snap:10.1f}  {m:10.1f}  {contrast:8.4f}  {poisson:7.4f}  "
              f"{contrast / poisson:5.1f}   {snap:13.1f}   {vz['chi2']:7.2f}  {vz['spread']:10.3f}  {vz['noise']:9.3f}  "
              f"{corr:+11.2f}   {vx['chi2']:7.2f}  {vx['spread']:10.3f}  {vx['noise']:9.3f}")
    print(f"(independent-noise scale of corr: 1/sqrt(nc^2) = {1 / nc:.2f}; uniform bed: ratio up to "
          f"sqrt({npha} x {S} x var/mean of one snapshot) for fully correlated snapshots, chi2 about 1)")
    # --compare: the correlation over the columns of each band between the count maps of the two
    # results (e.g. the same scene sampled over two later, disjoint windows:
    # --set run.transient_cycles=70): a map that persists from one window to the next is a
    # standing structure or a mean flow, not a fluctuation.
    if "--compare" in argv:
        other = argv[argv.index("--compare") + 1]
        C2 = load(other)["counts"]
        if C2.shape[1:] != C.shape[1:] or not np.array_equal(load(other)["band_edges"], edges):
            sys.exit(f"{other}: lateral map of another shape {C2.shape} (this one {C.shape})")
        print(f"persistence against {other}: correlation of the column-count maps per band "
              f"(noise scale {1 / nc:.2f}); contrast there")
        for b in range(nb):
            N1, N2 = C[:, b].sum(axis=0).ravel(), C2[:, b].sum(axis=0).ravel()
            r = np.corrcoef(N1, N2)[0, 1] if N1.std() > 0 and N2.std() > 0 else np.nan
            print(f"[{edges[b]:5.4g}, {edges[b + 1]:5.4g})  corr {r:+.2f}   contrast {N2.std() / N2.mean():.4f}")

    pick = [0, min(2, nb - 1)]  # the lowest band and the third (or the last if fewer); --bands I J
    if "--bands" in argv:
        i = argv.index("--bands")
        pick = [int(argv[i + 1]), int(argv[i + 2])]
    fig, ax = plt.subplots(2, 2, figsize=(9, 8), constrained_layout=True)
    extent = [0, nc * cw, 0, nc * cw]
    for r, b in enumerate(pick):
        _, N, U = rows[b]
        im = ax[r, 0].imshow(N / N.mean(), origin="lower", extent=extent, cmap="viridis")
        fig.colorbar(im, ax=ax[r, 0], label="N / mean N")
        ax[r, 0].set_title(f"grains per column, band [{edges[b]:g}, {edges[b + 1]:g}) σ")
        lim = np.nanmax(np.abs(U)) if np.isfinite(U).any() else 1.0
        im = ax[r, 1].imshow(U, origin="lower", extent=extent, cmap="RdBu_r", vmin=-lim, vmax=lim)
        fig.colorbar(im, ax=ax[r, 1], label="column-mean v_z − band mean (√(gσ))")
        ax[r, 1].set_title(f"mean v_z, band [{edges[b]:g}, {edges[b + 1]:g}) σ")
        for a in ax[r]:
            a.set_xlabel("x (σ)")
            a.set_ylabel("y (σ)")
    fig.suptitle(f"{os.path.basename(path)}: sums over {S} cycles x {npha} phases")
    out = os.path.join(outdir, "lateral_maps.png")
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv)
