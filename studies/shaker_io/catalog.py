"""What the studies run, as data the workflow (studies/Snakefile) and the analyses share: the
hybrid configurations, the friction scan, the paper's cases, widths and the caption drive."""
import math

SIGMA, G = 165e-6, 9.81
GRAINS_PER_AREA = 133328 / 200.0 ** 2   # the paper's 133 328 grains on 200σ x 200σ


def grains(width):
    """Grains on a width x width bottom at the paper's areal density (8333 at 50σ, 133 328 at 200σ)."""
    return round(GRAINS_PER_AREA * width * width)


# ---- studies/hybrid_vs_md: band positions, and speed-for-accuracy knobs at the default band
BANDS = [(25.0, 35.0), (35.0, 45.0), (50.0, 60.0)]
KNOBS = [("exchange_interval 0.05", ["hybrid.exchange_interval=0.05"]),
         ("exchange_interval 0.25", ["hybrid.exchange_interval=0.25"]),
         ("exchange_interval 0.5", ["hybrid.exchange_interval=0.5"]),
         ("dsmc.time_step 0.1", ["dsmc.time_step=0.1"])]
DEFAULT_BAND = (35.0, 45.0)
Z_MAX = 100.0
# (file stem, --set overrides) of every configuration; the runs are OUT/STEM_sSEED.h5
HYBRID_CONFIGS = ([("md", ['scene.mode="md"'])]
                  + [(f"hybrid_{lo:g}_{hi:g}", ['scene.mode="hybrid"', 'hybrid.band="manual"',
                                                 f"hybrid.band_bottom={lo}", f"hybrid.band_top={hi}"])
                     for lo, hi in BANDS]
                  + [("hybrid_" + label.replace(" ", "_"), ['scene.mode="hybrid"'] + sets) for label, sets in KNOBS])

# ---- studies/reference/friction_scan.py: μ values (three seeds each by default)
FRICTION = ["0", "0.02", "0.05", "0.1", "0.2", "0.3", "0.5", "1.0"]

# ---- the paper's drive as its numbers state it (docs/validation.md, "The paper's drive"): the
# reference case at A = 3.16σ (3 lengths of a grid of unit σ/0.95), f = 169 Hz, and the e sweep
# at the captions' (V_max, a_max) pairs, f = a_max / (2π V_max) and A = V_max / (2π f σ).
CAPTION_E_SWEEP = [("e0.95_mu0.5_V0.40", 0.40, 43.0), ("e0.90_mu0.5_V0.55", 0.55, 60.0),
                   ("e0.85_mu0.5_V0.66", 0.66, 72.0)]


def caption_drive():
    """{case: (A/σ, f in Hz)} of the caption-drive variant."""
    out = {"ref": (3.0 / 0.95, 169.0)}
    for case, v, a in CAPTION_E_SWEEP:
        f = a * G / (2 * math.pi * v)
        out[case] = (v / (2 * math.pi * f * SIGMA), f)
    return out


def drive_numbers(amp, freq):
    """(V_max in m/s, a_max in g) of A = amp σ at freq Hz."""
    v = 2 * math.pi * freq * amp * SIGMA
    return v, v * 2 * math.pi * freq / G
