#!/usr/bin/env bash
# Checks that a change leaves results bit-identical: runs the default scene (md), the default
# scene in hybrid mode, a DSMC bed and a periodic cube with the shaker built from REV and with
# build/shaker, and compares every dataset and attribute but the version and wall-clock figures.
# usage: tools/same_results.sh REV            (builds REV in a temporary worktree)
#        tools/same_results.sh --base BINARY  (a shaker already built from the base)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"; git -C "$root" worktree prune' EXIT
if [ "${1:-}" = "--base" ]; then
  base=$(realpath "$2")
else
  rev=${1:?usage: tools/same_results.sh REV | --base BINARY}
  git worktree add -q --detach "$work/src" "$rev"
  cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release > "$work/build.log" 2>&1
  cmake --build "$work/build" -j"$(nproc)" --target shaker >> "$work/build.log" 2>&1 || { tail -30 "$work/build.log"; exit 1; }
  base="$work/build/shaker"
fi
new="$root/build/shaker"
# The hybrid case runs the hand-placed band (35-45 sigma) that was the only one before
# hybrid.band existed; a base that knows the key is given it too.
manual='--set hybrid.band="manual"'
base_manual=""
"$base" check scenes/default.toml $manual > /dev/null 2>&1 && base_manual=$manual
# name|scene|options for both builds|options for the new build only
cases=(
  "md|scenes/default.toml||"
  "hybrid|scenes/default.toml|--set scene.mode=\"hybrid\" $base_manual|$([ -z "$base_manual" ] && echo "$manual" || true)"
  "dsmc|tests/regression/tiny_dsmc.toml||"
  "cube|tests/regression/tiny_cube.toml||"
)
fail=0
for c in "${cases[@]}"; do
  IFS='|' read -r name scene extra newonly <<< "$c"
  eval "\"$base\" run \"$scene\" -o \"$work/$name.base.h5\" --quiet $extra"
  eval "\"$new\" run \"$scene\" -o \"$work/$name.new.h5\" --quiet $extra $newonly"
  if /usr/bin/python3 tests/unit/app/same_output.py "$work/$name.base.h5" "$work/$name.new.h5" --all-attrs; then
    echo "same: $name ($scene $extra)"
  else
    fail=1
  fi
done
exit $fail
