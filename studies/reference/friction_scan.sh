#!/usr/bin/env bash
# The reference case (width 50 sigma, the default scene) at several friction coefficients mu, to
# see which of the paper's numbers depend on mu and how (docs/reference_case.md, "Friction").
# Runs that already have a result are skipped. Three seeds per mu; about 5-10 s per run on one core.
# Usage: studies/reference/friction_scan.sh [OUTDIR]   (default: studies/reference/out/friction)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:-$here/out/friction}
mkdir -p "$out"
for mu in 0 0.02 0.05 0.1 0.2 0.3 0.5 1.0; do
  for seed in 1 2 3; do   # independent replicas: the error bars are their scatter
    f="$out/mu_${mu}_seed$seed.h5"
    [ -f "$f" ] && continue
    "$root/build/shaker" run "$here/reference_w50.toml" -o "$f" --quiet \
      --set grains.friction=$mu --set scene.seed=$seed
  done
done
/usr/bin/python3 "$here/friction_scan.py" "$out"
