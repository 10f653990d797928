#!/usr/bin/python3
"""Writes studies/paper/scenes/*.toml, one per case of Moon, Swift & Swinney (the paper).
Usage: make_scenes.py   (rewrites the scene files; they are committed as written, this script
only documents and reproduces the arithmetic)."""
import math
import os

SIGMA, G = 165e-6, 9.81
HERE = os.path.dirname(os.path.abspath(__file__))
UNIFORM = [round(0.1 * k, 2) for k in range(10)]           # time averages (CPP, mfpKn)
PHASES = sorted(set(UNIFORM + [0.25]))                       # + ft = 0.25 (EffectiveE)


# Forcing: V_max = 2 pi f A sigma, a_max = A sigma (2 pi f)^2 = 2 pi f V_max, sigma = 165 um, g = 9.81.
# The paper's caption pairs (0.4 m/s, 43g), (0.55, 60g), (0.66, 72g) all imply f ~ 170 Hz
# (f = a_max / (2 pi V_max)); we keep f = 169 Hz (the reference case's) and set A = V_max/(2 pi f sigma).
# That reproduces both V_max and a_max of the captions, but A = 2.28 sigma for V_max = 0.4 m/s lies
# below the paper's stated (approximate) range 3 sigma < A < 10 sigma: no A >= 3 sigma gives 43g at
# 0.4 m/s.
def forcing_f169(v):
    f = 169.0
    return v / (2 * math.pi * f * SIGMA), f


# The V_max sweep (kurtosis statement, 0.35-0.75 m/s) instead stays inside the stated ranges:
# A = max(3 sigma, V_max/(2 pi 169 Hz sigma)), f = V_max/(2 pi A sigma).
def forcing_in_range(v):
    a = max(3.0, v / (2 * math.pi * 169.0 * SIGMA))
    return a, v / (2 * math.pi * a * SIGMA)


CASES = [
    # name, e, mu, (A, f), purpose
    ("ref", 0.9, 0.5, (3.0, 169.0), "reference case (FF, T-INV, CPP, mfpKn, TK, M4)"),
    ("e0.95_mu0.5_V0.40", 0.95, 0.5, forcing_f169(0.40), "e sweep (kurtosis_e, VDF_e, lnlnYF)"),
    ("e0.90_mu0.5_V0.55", 0.90, 0.5, forcing_f169(0.55), "e sweep; mu sweep mu = 0.5; V_max sweep 0.55; EffectiveE (a, b)"),
    ("e0.85_mu0.5_V0.66", 0.85, 0.5, forcing_f169(0.66), "e sweep"),
    ("e0.90_mu0.1_V0.55", 0.90, 0.1, forcing_f169(0.55), "mu sweep (kurtosis_mu)"),
    ("e0.90_mu0.3_V0.55", 0.90, 0.3, forcing_f169(0.55), "mu sweep (kurtosis_mu)"),
    ("e0.95_mu0_V0.40", 0.95, 0.0, forcing_f169(0.40), "frictionless (kurtosis_NF, lnlnNF)"),
    ("e0.90_mu0_V0.55", 0.90, 0.0, forcing_f169(0.55), "frictionless (kurtosis_NF, lnlnNF)"),
    ("e0.85_mu0_V0.66", 0.85, 0.0, forcing_f169(0.66), "frictionless (kurtosis_NF, lnlnNF)"),
    ("e0.70_mu0_V0.55", 0.70, 0.0, forcing_f169(0.55), "frictionless e = 0.7 (EffectiveE (c, d); gamma4 ~ 0.5)"),
]
for v in (0.35, 0.45, 0.65, 0.75):
    CASES.append((f"e0.90_mu0.5_V{v:.2f}", 0.90, 0.5, forcing_in_range(v), "V_max sweep (kurtosis within 10%)"))


def write(name, e, mu, af, purpose):
    a, f = af
    v = 2 * math.pi * f * a * SIGMA
    amax = a * SIGMA * (2 * math.pi * f) ** 2 / G
    text = f"""# Paper case {name}: {purpose}.
# e = {e}, mu = {mu}, beta0 = 0.35{' (unused: mu = 0 means smooth spheres, beta = -1)' if mu == 0 else ''}.
# Forcing: A = {a:.4f} sigma, f = {f:.2f} Hz:
#   V_max = 2 pi f A sigma = 2 pi x {f:.2f} Hz x {a:.4f} x 165e-6 m = {v:.4f} m/s
#   a_max = V_max x 2 pi f = {amax * G:.1f} m/s^2 = {amax:.1f} g
# 3.33 grains per sigma^2 (the paper's 133 328 on 200 x 200); here 50 x 50: N = 8333
# (the workflow's paper_full: --set box.width=200 --set grains.count=133328). 50 transient + 40 sampled cycles.
# Phases: ft = 0, 0.1, ..., 0.9 (time averages) and 0.25 (EffectiveE); ft = -0.2 is 0.8.
# Written by studies/paper/make_scenes.py.
[scene]
mode = "md"
geometry = "vibrated_bed"
seed = 1

[grains]
count = 8333
diameter = 165e-6
restitution = {e}
restitution_law = "walton"
friction = {mu}
tangential_restitution = 0.35

[box]
width = 50.0
height = 300.0

[plate]
amplitude = {a:.4f}
frequency = {f:.2f}

[run]
transient_cycles = 50
sample_cycles = 40
checkpoint_every = 10
block_cycles = 1

[sampling]
bin_height = 1.0
phases = [{', '.join(f'{p:.2f}' for p in PHASES)}]
"""
    with open(os.path.join(HERE, "scenes", name + ".toml"), "w") as fh:
        fh.write(text)
    print(f"| {name} | {e} | {mu} | {a:.3f} | {f:.1f} | {v:.3f} | {amax:.1f} | {purpose} |")


if __name__ == "__main__":
    os.makedirs(os.path.join(HERE, "scenes"), exist_ok=True)
    print("| case | e | mu | A/sigma | f (Hz) | V_max (m/s) | a_max/g | used for |\n| --- | --- | --- | --- | --- | --- | --- | --- |")
    for c in CASES:
        write(*c)
