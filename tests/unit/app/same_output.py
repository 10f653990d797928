"""Asserts that two shaker result files are the same run: the same datasets with bit-identical
values (NaN equal to NaN) and the same /run attributes named with --attrs; with --mode, that both
were written in that mode; with --all-attrs, every attribute of every group and dataset except
the build's version and the wall-clock figures. Used by cli_test.sh for interrupted-then-resumed
runs and by tools/same_results.sh for changes that must not change results.
Usage: same_output.py A.h5 B.h5 [--mode MODE] [--attrs NAME,NAME,...] [--all-attrs]"""
import argparse
import sys

import h5py
import numpy as np

# Attributes that differ between two builds or two runs of the same events.
NOT_RESULTS = {"/run:version", "/run:wall_seconds", "/run:events_per_second"}


def items(path, attrs, mode, all_attrs):
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                out[name] = obj[()]
            if all_attrs:
                for k, v in obj.attrs.items():
                    key = "/" + name + ":" + k
                    if key not in NOT_RESULTS:
                        out["attr:" + key] = v

        f.visititems(visit)
        if all_attrs:
            for k, v in f.attrs.items():
                out["attr:/:" + k] = v
        for k in attrs:
            out["attr:" + k] = f["/run"].attrs[k]
        if mode:
            m = f["/run"].attrs["mode"]
            m = m.decode() if isinstance(m, bytes) else m
            if m != mode:
                sys.exit(f"{path}: mode {m!r}, expected {mode!r}")
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--mode", default="")
    ap.add_argument("--attrs", default="events,collisions")
    ap.add_argument("--all-attrs", action="store_true")
    a = ap.parse_args()
    names = [n for n in a.attrs.split(",") if n]
    x, y = items(a.a, names, a.mode, a.all_attrs), items(a.b, names, a.mode, a.all_attrs)
    if x.keys() != y.keys():
        sys.exit(f"{a.a} and {a.b} hold different datasets: {sorted(set(x) ^ set(y))}")
    for k in x:
        u, v = np.asarray(x[k]), np.asarray(y[k])
        nan_ok = u.dtype.kind in "fc" and v.dtype.kind in "fc"  # strings have no NaN
        if not np.array_equal(u, v, equal_nan=nan_ok):
            sys.exit(f"{a.a} and {a.b} differ in {k}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
