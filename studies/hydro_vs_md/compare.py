#!/usr/bin/python3
"""Steady continuum profiles against the pure-MD reference case: per closure (Garzo-Dufty,
Jenkins-Richman) `shaker run` in mode hydro on the MD result's boundary data, compared with the
time-averaged MD nu and T in the steady region; writes OUTDIR/hydro_vs_md.png and .md.
Usage: compare.py MD.h5 OUTDIR [--shaker BUILD/shaker] [--scene hydro.toml] [--z0 35]
                  [--update-docs DOCS/hydro_results.md]"""
import argparse
import os
import shutil
import subprocess
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from shaker_io import shaker_output  # noqa: E402
from shaker_io.stats import time_avg  # noqa: E402

CLOSURES = ("garzo_dufty", "jenkins_richman")
LABEL = {"garzo_dufty": "Garzó–Dufty (Enskog, μ_D)", "jenkins_richman": "Jenkins–Richman / Lun"}
HEIGHT_BANDS = [35, 45, 60, 80, 100, 140, 200, 300]
KN_BANDS = [0.0, 0.3, 1.0, 3.0, 10.0, 30.0, np.inf]


# Time average = mean over the sampled phases, with shaker_io.stats.time_avg's error (the phases
# of one cycle are correlated: the mean of the phases' errors).
def load_md(path):
    f = shaker_output.load(path)
    p = {k: f["/profiles/" + k] for k in ("z", "nu", "T", "Tx", "Tz", "nu_err", "T_err")}
    scene = tomllib.loads(f.attrs["/scene"]["toml"])
    run = dict(f.attrs["/run"])
    every = range(p["nu"].shape[0])
    d = {"z": p["z"], "scene": scene, "run": run, "phases": len(every)}
    for k in ("nu", "T", "Tx", "Tz"):
        d[k] = np.mean(p[k], axis=0)
        d[k + "_all_finite"] = np.all(np.isfinite(p[k]), axis=0)
    for k in ("nu", "T"):
        d[k + "_err"] = time_avg(p, k, every)[1]
    return d


def load_hydro(path):
    f = shaker_output.load(path)  # mode hydro: read as written (solvers/hydro_run.hpp), unchecked
    h = {k: f["/profiles/" + k] for k in ("z", "xi", "q", "knudsen")}
    h["nu"] = f["/profiles/nu"][0]
    h["T"] = f["/profiles/T"][0]
    h["attrs"] = dict(f.attrs["/hydro"])
    h["conv"] = dict(f.attrs["/convergence"])
    return h


def run_hydro(shaker, scene, md_path, md_scene, z0, closure, backend, out):
    sets = [f"hydro.boundary_file={md_path}", f"hydro.closure={closure}", f"hydro.backend={backend}",
            f"hydro.z_bottom={z0}"]
    g, b, s = md_scene.get("grains", {}), md_scene.get("box", {}), md_scene.get("scene", {})
    for k in ("count", "diameter", "restitution", "restitution_law", "friction", "tangential_restitution"):
        if k in g:
            sets.append(f"grains.{k}={g[k]!r}" if not isinstance(g[k], str) else f"grains.{k}={g[k]}")
    for k in ("width", "height"):
        if k in b:
            sets.append(f"box.{k}={b[k]!r}")
    if "gravity" in s:
        sets.append(f"scene.gravity={s['gravity']!r}")
    cmd = [shaker, "run", scene, "-o", out, "--force", "--quiet"]
    for x in sets:
        cmd += ["--set", x]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(f"shaker run ({closure}, {backend}) failed with exit {r.returncode}:\n{r.stderr}")
        sys.exit(1)
    return load_hydro(out)


# Kn = lambda / l_nu with the paper's lambda = sqrt(pi) / (12 sqrt(2) nu) and l_nu = 1/|d ln nu/dz|
# from a least-squares line through ln nu over +-half bins of the MD profile.
def local_knudsen(z, nu, half=5):
    kn = np.full(len(z), np.nan)
    for i in range(len(z)):
        lo, hi = max(0, i - half), min(len(z), i + half + 1)
        zz, yy = z[lo:hi], np.log(nu[lo:hi])
        if len(zz) < 3:
            continue
        slope = np.polyfit(zz, yy, 1)[0]
        lam = np.sqrt(np.pi) / (12.0 * np.sqrt(2.0) * nu[i])
        kn[i] = lam * abs(slope)
    return kn


def band_table(key, edges, md, devs, fmt_edge):
    rows = []
    head = f"| {key} | bins | median Kn | " + " | ".join(
        f"δν {c} | δT {c}" for c in CLOSURES) + " |"
    rows.append(head.replace("garzo_dufty", "GD").replace("jenkins_richman", "JR"))
    rows.append("|" + "---|" * (3 + 2 * len(CLOSURES)))
    x = md["z_sel"] if key == "z/σ" else md["kn_sel"]
    for a, b in zip(edges[:-1], edges[1:]):
        m = (x >= a) & (x < b)
        if not np.any(m):
            continue
        cells = [f"{fmt_edge(a)}–{fmt_edge(b)}", str(int(m.sum())), f"{np.nanmedian(md['kn_sel'][m]):.2g}"]
        for c in CLOSURES:
            dn, dT = devs[c]
            cells += [f"{np.mean(dn[m]):+.1%}", f"{np.mean(dT[m]):+.1%}"]
        rows.append("| " + " | ".join(cells) + " |")
    return "\n".join(rows)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("md", help="the pure-MD result (HDF5) giving the boundary data and the reference profiles")
    ap.add_argument("outdir", help="writes hydro_vs_md.png (nu(z) and T(z) from MD, with T_x and T_z, and both "
                    "closures; the relative deviation against height and against the local Knudsen number) and "
                    "hydro_vs_md.md (the deviation tables by height band and by Knudsen band, and the run data: "
                    "effective restitution, boundary data, convergence, backend agreement)")
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--shaker", default=os.path.join(here, "..", "..", "build", "shaker"),
                    help="the shaker executable (default: build/shaker)")
    ap.add_argument("--scene", default=os.path.join(here, "hydro.toml"),
                    help="the hydro scene (default: studies/hydro_vs_md/hydro.toml)")
    ap.add_argument("--z0", type=float, default=35.0,
                    help="bottom of the continuum column in sigma; boundary data T(z0) and the mass above z0, "
                    "time averaged over the sampled phases (default 35)")
    ap.add_argument("--update-docs", default=None,
                    help="docs/hydro_results.md to update: the same table and figure replace its section between "
                    "the markers <!-- hydro_vs_md:begin --> and <!-- hydro_vs_md:end -->")
    a = ap.parse_args()
    here = os.path.dirname(os.path.abspath(__file__))
    md_path = os.path.abspath(a.md)
    os.makedirs(a.outdir, exist_ok=True)
    md = load_md(md_path)

    hydro, agree = {}, {}
    for c in CLOSURES:
        hydro[c] = run_hydro(a.shaker, a.scene, md_path, md["scene"], a.z0, c, "kinsol",
                             os.path.join(a.outdir, f"hydro_{c}.h5"))
        other = run_hydro(a.shaker, a.scene, md_path, md["scene"], a.z0, c, "snes",
                          os.path.join(a.outdir, f"hydro_{c}_snes.h5"))
        agree[c] = float(np.max(np.abs(np.log(other["T"] / hydro[c]["T"]))))

    # MD bins in the continuum's range where every phase has grains.
    z = md["z"]
    ztop = min(h["z"][-1] for h in hydro.values())
    sel = (z >= a.z0) & (z <= ztop) & md["T_all_finite"] & (md["nu"] > 0)
    # Stop at the first gap: above it the MD profile is too sparse to average.
    idx = np.where(sel)[0]
    if len(idx) < 5:
        sys.stderr.write("error: fewer than 5 usable MD bins above z0\n")
        sys.exit(1)
    gap = np.where(np.diff(idx) > 1)[0]
    if len(gap):
        idx = idx[: gap[0] + 1]
    md["z_sel"] = z[idx]
    md["kn_sel"] = local_knudsen(z[idx], md["nu"][idx])
    # Deviation = continuum / MD - 1, the continuum interpolated (linearly in ln nu and T) to the
    # MD bin centres.
    devs = {}
    for c, h in hydro.items():
        nu_h = np.exp(np.interp(md["z_sel"], h["z"], np.log(h["nu"])))
        T_h = np.interp(md["z_sel"], h["z"], h["T"])
        devs[c] = (nu_h / md["nu"][idx] - 1.0, T_h / md["T"][idx] - 1.0)

    # Figure.
    fig, ax = plt.subplots(2, 2, figsize=(11, 8.5))
    a0, a1, a2, a3 = ax.ravel()
    a0.errorbar(z[idx], md["nu"][idx], yerr=md["nu_err"][idx], fmt=".", ms=3, color="k", label="MD (time average)")
    a1.errorbar(z[idx], md["T"][idx], yerr=md["T_err"][idx], fmt=".", ms=3, color="k", label="MD T")
    a1.plot(z[idx], md["Tx"][idx], ":", color="0.4", label="MD T_x")
    a1.plot(z[idx], md["Tz"][idx], "--", color="0.4", label="MD T_z")
    for c, col in zip(CLOSURES, ("C0", "C3")):
        h = hydro[c]
        a0.plot(h["z"], h["nu"], "-", color=col, label=LABEL[c])
        a1.plot(h["z"], h["T"], "-", color=col, label=LABEL[c])
        a2.plot(md["z_sel"], 100 * devs[c][0], "-", color=col, label=f"ν, {c}")
        a2.plot(md["z_sel"], 100 * devs[c][1], "--", color=col, label=f"T, {c}")
        a3.semilogx(md["kn_sel"], 100 * devs[c][0], ".", ms=3, color=col, label=f"ν, {c}")
        a3.semilogx(md["kn_sel"], 100 * devs[c][1], "x", ms=3, color=col, label=f"T, {c}")
    zmax = md["z_sel"][-1] + 0.3 * (md["z_sel"][-1] - a.z0)
    for x in (a0, a1):
        x.set_xlim(a.z0 - 2, zmax)
    a0.set_ylim(0.3 * np.min(md["nu"][idx]), 2.0 * np.max(md["nu"][idx]))
    a1.set_ylim(0, 1.3 * np.max(np.concatenate([md["Tz"][idx]] + [h["T"][h["z"] <= zmax] for h in hydro.values()])))
    a0.set_yscale("log")
    a0.set_xlabel("z/σ")
    a0.set_ylabel("ν")
    a1.set_xlabel("z/σ")
    a1.set_ylabel("T (gσ)")
    for x in (a2, a3):
        x.axhline(0, color="k", lw=0.5)
        x.set_ylabel("continuum / MD − 1 (%)")
    a2.set_xlabel("z/σ")
    a3.set_xlabel("local Knudsen number λ/l_ν (MD)")
    for x in ax.ravel():
        x.legend(fontsize=7)
    e_eff = hydro[CLOSURES[0]]["attrs"]["effective_restitution"]
    fig.suptitle(f"steady region above z0 = {a.z0:g}σ: MD against continuum (e_eff = {e_eff:.3f})")
    fig.tight_layout()
    png = os.path.join(a.outdir, "hydro_vs_md.png")
    fig.savefig(png, dpi=100)
    # a palette PNG: line plots need few colours (a third of the bytes, no visible change)
    from PIL import Image
    with Image.open(png) as im:
        im.convert("RGB").quantize(colors=96, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE).save(png, optimize=True)

    # Tables.
    h0 = hydro[CLOSURES[0]]
    lines = [
        f"MD result: `{os.path.relpath(md_path, os.path.join(here, '..', '..'))}` (version "
        f"{md['run'].get('version', '?')}, {md['phases']} phases averaged); continuum from z0 = {a.z0:g}σ "
        f"(tops: " + ", ".join(f"{c} {hydro[c]['z'][-1]:.0f}σ" for c in CLOSURES) + "); "
        f"compared over {md['z_sel'][0]:.1f}–{md['z_sel'][-1]:.1f}σ, where every MD phase has grains.",
        "",
        f"Boundary data from MD: T(z0) = {h0['attrs']['boundary_temperature']:.4g} gσ, mass above z0 = "
        f"{h0['attrs']['mass_above']:.4g} grains/σ²; effective restitution {e_eff:.4f} "
        f"({h0['attrs']['restitution_note']}).",
        "",
        "| closure | heat flux into the column q(z0) | Newton iterations | final residual | max abs Δ ln T, kinsol vs snes |",
        "|---|---|---|---|---|",
    ]
    for c in CLOSURES:
        h = hydro[c]
        lines.append(f"| {c} | {h['attrs']['bottom_heat_flux']:.4g} | {h['conv']['newton_iterations']} | "
                     f"{h['conv']['final_residual']:.1e} | {agree[c]:.1e} |")
    lines += ["", "Mean relative deviation (continuum / MD − 1) by height band:", "",
              band_table("z/σ", HEIGHT_BANDS, md, devs, lambda v: f"{v:g}"), "",
              "and by local Knudsen number band:", "",
              band_table("Kn", KN_BANDS, md, devs, lambda v: "∞" if np.isinf(v) else f"{v:g}"), ""]
    table = "\n".join(lines)
    with open(os.path.join(a.outdir, "hydro_vs_md.md"), "w") as f:
        f.write(table + "\n")
    print(table)

    if a.update_docs:
        docs = os.path.abspath(a.update_docs)
        figdir = os.path.join(os.path.dirname(docs), "figures")
        os.makedirs(figdir, exist_ok=True)
        shutil.copy(png, os.path.join(figdir, "hydro_vs_md.png"))
        text = open(docs).read()
        begin, end = "<!-- hydro_vs_md:begin -->", "<!-- hydro_vs_md:end -->"
        i, j = text.find(begin), text.find(end)
        if i < 0 or j < i:
            sys.stderr.write(f"error: {docs}: markers {begin} / {end} not found\n")
            sys.exit(1)
        block = f"{begin}\n![MD against continuum](figures/hydro_vs_md.png)\n\n{table}\n"
        with open(docs, "w") as f:
            f.write(text[:i] + block + text[j:])


if __name__ == "__main__":
    main()
