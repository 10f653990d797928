"""Ensembles as a result: N seeds of one scene merged into one HDF5 file holding, for every
profile of /profiles, the mean over the seeds and its seed-to-seed standard error
(shaker_io.stats.ensemble), and a loader that hands the figures the same dict as one run's
/profiles with the seed-to-seed error as the field's error.
Usage: python3 -m shaker_io.ensemble OUT.h5 SEED1.h5 SEED2.h5 ...

File layout: /ensemble/<field> and /ensemble/<field>_seed_err for every float dataset of
/profiles shaped like /profiles/nu (phase x slab), /ensemble/z and /ensemble/phase, /vdf/c_edges
and /vdf/counts summed over the seeds; attributes of /ensemble: seeds (their count), sources (the
merged files), seed_list, and scene (the first file's resolved scene; the others must match it
but for scene.seed)."""
import os
import sys
import tomllib

import h5py
import numpy as np

from shaker_io import fail, load_result
from shaker_io.stats import ensemble


def _scene_without_seed(toml):
    s = tomllib.loads(toml)
    s.get("scene", {}).pop("seed", None)
    return s


def merge(out, paths):
    """Writes the ensemble of the result files `paths` to `out` (via a temporary file renamed into
    place, so an interrupted merge leaves no partial result). Exit 2 if fewer than two files, or if
    they are not seeds of one scene on one grid."""
    if len(paths) < 2:
        fail(f"an ensemble needs at least two seeds (got {len(paths)})")
    runs = [load_result(p) for p in paths]
    first = runs[0]
    scene0 = _scene_without_seed(first.attrs["/scene"]["toml"])
    shape = first["/profiles/nu"].shape
    for p, r in zip(paths[1:], runs[1:]):
        if _scene_without_seed(r.attrs["/scene"]["toml"]) != scene0:
            fail(f"{p}: not a seed of the scene of {paths[0]} (scenes differ beyond scene.seed)")
        if r["/profiles/nu"].shape != shape or not np.array_equal(r["/profiles/z"], first["/profiles/z"]):
            fail(f"{p}: profile grid differs from {paths[0]}")
    fields = sorted(k.split("/")[-1] for k, v in first.items()
                    if k.startswith("/profiles/") and getattr(v, "shape", None) == shape
                    and np.issubdtype(v.dtype, np.floating) and not k.endswith(("_err", "_dev_err")))
    tmp = out + ".tmp"
    with h5py.File(tmp, "w") as f:
        g = f.create_group("ensemble")
        g["z"], g["phase"] = first["/profiles/z"], first["/profiles/phase"]
        for k in fields:
            m, e = ensemble([r["/profiles/" + k] for r in runs])
            g[k], g[k + "_seed_err"] = m, e
        if "/vdf/counts" in first:
            f["vdf/c_edges"] = first["/vdf/c_edges"]
            f["vdf/counts"] = np.sum([r["/vdf/counts"] for r in runs], axis=0)
        g.attrs["seeds"] = len(runs)
        g.attrs["seed_list"] = np.array([int(r.attrs["/run"]["seed"]) for r in runs])
        g.attrs["sources"] = "\n".join(os.path.abspath(p) for p in paths)
        g.attrs["scene"] = first.attrs["/scene"]["toml"]
    os.replace(tmp, out)


def load(path):
    """An ensemble file as one run's /profiles dict (shaker_io.paper.load's keys): field = the
    seed mean, field_err = the seed-to-seed standard error; "seeds" the count; "scene" the parsed
    scene of the first seed; "vdf" and "c_edges" the pooled histogram."""
    if not os.path.exists(path):
        fail(f"missing ensemble {path}")
    with h5py.File(path, "r") as f:
        if "ensemble" not in f:
            fail(f"{path}: not an ensemble file (no /ensemble group)")
        g = f["ensemble"]
        d = {"z": g["z"][()], "phase": g["phase"][()], "seeds": int(g.attrs["seeds"]),
             "scene": tomllib.loads(g.attrs["scene"]), "case": os.path.basename(path)[:-3]}
        for k in g:
            if k.endswith("_seed_err"):
                d[k[:-len("_seed_err")] + "_err"] = g[k][()]
            elif k not in ("z", "phase"):
                d[k] = g[k][()]
        if "vdf" in f:
            d["c_edges"], d["vdf"] = f["vdf/c_edges"][()], f["vdf/counts"][()].astype(float)
    d["dz"] = d["z"][1] - d["z"][0]
    d["width"] = d["scene"]["box"]["width"]
    return d


if __name__ == "__main__":
    if len(sys.argv) < 4:
        print(__doc__.split("\n\n")[0], file=sys.stderr)
        sys.exit(2)
    merge(sys.argv[1], sys.argv[2:])
    print(f"wrote {sys.argv[1]} ({len(sys.argv) - 2} seeds)")
