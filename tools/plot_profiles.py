#!/usr/bin/python3
"""Plots nu, T, T_x, T_z against height from a shaker result file (one panel per field, one line
per sampled phase, shaded one-standard-error bands). Usage: plot_profiles.py RESULT.h5 OUT.png"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "studies"))
import shaker_output  # noqa: E402


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    f = shaker_output.load(argv[1])
    z = f["/profiles/z"]
    phases = f["/profiles/phase"]
    fields = {k: (f["/profiles/" + k], f["/profiles/" + k + "_err"]) for k in ("nu", "T", "Tx", "Tz")}
    run = dict(f.attrs["/run"])
    # Show a temperature only where it is measured to better than 30% (one standard error): the
    # sparse top of the gas otherwise fills the panels with noise.
    for k in ("T", "Tx", "Tz"):
        val, err = fields[k]
        bad = ~np.isfinite(err) | (err > 0.3 * np.abs(val))
        fields[k] = (np.where(bad, np.nan, val), np.where(bad, np.nan, err))
    measured = np.any(np.isfinite(fields["T"][0]), axis=0)
    top = z[np.max(np.where(measured))] if np.any(measured) else z[-1]
    fig, axes = plt.subplots(1, 4, figsize=(15, 4.2), sharey=True)
    labels = {"nu": r"volume fraction $\nu$", "T": r"$T$ ($g\sigma$)", "Tx": r"$T_x$ ($g\sigma$)", "Tz": r"$T_z$ ($g\sigma$)"}
    for ax, (k, (val, err)) in zip(axes, fields.items()):
        for i, ph in enumerate(phases):
            line, = ax.plot(val[i], z, lw=1.2, label=f"ft = {ph:.2f}")
            ax.fill_betweenx(z, val[i] - err[i], val[i] + err[i], color=line.get_color(), alpha=0.25, lw=0)
        ax.set_xlabel(labels[k])
        if k == "nu":
            ax.set_xscale("log")
            ax.set_xlim(1e-5, 1.5 * np.nanmax(val))
        ax.grid(alpha=0.3)
    axes[0].set_ylabel(r"height $z/\sigma$")
    axes[0].set_ylim(z[0], min(z[-1], top + 5))
    axes[-1].legend(fontsize=8)
    fig.suptitle(f"{argv[1]}: {int(run.get('grains', 0))} grains, {int(run.get('collisions', 0))} collisions, "
                 f"{run.get('wall_seconds', 0):.1f} s")
    fig.tight_layout()
    fig.savefig(argv[2], dpi=110)
    print(f"plot: {argv[2]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
