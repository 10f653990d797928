#!/usr/bin/env bash
# Smoke test of studies/paper: every case for a few cycles, every figure script, the table and the
# size-effect comparison, end to end on real (short) runs; and studies/hybrid_vs_md likewise. Checks that each figure is written,
# that the table has a row per statement, that a run compared with itself shows no difference,
# and that a missing result is an exit-2 error naming the file.
set -uo pipefail
: "${SHAKER:?}" "${SRC:?}"
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fails=$((fails + 1)); fi; }

SHAKER="$SHAKER" bash "$SRC/studies/paper/run.sh" --jobs 2 --out "$tmp/out" --figs "$tmp/figs" \
  --set run.transient_cycles=2 --set run.sample_cycles=4 --set run.block_cycles=2 >"$tmp/run.log" 2>&1
check "run.sh exits 0" "[ $? -eq 0 ]"
n_scenes=$(ls "$SRC"/studies/paper/scenes/*.toml | wc -l)
check "one result per scene ($n_scenes)" "[ \$(ls \"$tmp\"/out/*.h5 | grep -vc checkpoint) -eq $n_scenes ]"
for s in "$SRC"/studies/paper/plot_*.py; do
  label=$(basename "$s" .py); label=${label#plot_}
  check "figure $label.png written" "[ -s \"$tmp/figs/$label.png\" ]"
done
$py "$SRC/studies/paper/table.py" "$tmp/out" >"$tmp/table.md" 2>"$tmp/table.err"
check "table.py exits 0" "[ $? -eq 0 ]"
check "table has 19 statements (+ 2 header lines)" "[ \$(grep -c '^| ' \"$tmp/table.md\") -eq 21 ]"
$py "$SRC/studies/paper/size_effect.py" "$tmp/out" "$tmp/out" "$tmp/figs" >"$tmp/size.md" 2>"$tmp/size.err"
check "size_effect.py exits 0" "[ $? -eq 0 ]"
# every cell of every case row: no difference, chi^2 = 0, max 0 (or 'no slabs' where a steady range is empty)
self_compare_clean() {
  grep '^| e\|^| ref' "$tmp/size.md" | cut -d'|' -f4- | tr '|' '\n' | sed 's/^ *//; s/ *$//' | grep -v '^$' |
    { grep -vxE '(\+0\.0%|\+0\.000), 0\.0, 0\.0|no slabs' || true; } | { ! grep -q .; }  # grep -v exits 1 when all is clean (pipefail)
}
check "a run against itself: zero difference, chi2 = 0" self_compare_clean
check "the size comparison has two tables of every case" "[ \$(grep -c '^| ref' \"$tmp/size.md\") -eq 2 ]"
$py "$SRC/studies/paper/seed_check.py" "$tmp/out" "$tmp/out" >"$tmp/seed.md" 2>&1
check "seed_check.py against itself: rms 0 over every case" \
  "grep -q 'rms of the differences: 0.00 combined errors over $n_scenes cases' \"$tmp/seed.md\""
# the window-error calibration script runs (the smoke cases stand in for seeds)
$py "$SRC/studies/paper/window_check.py" "$tmp/out" >"$tmp/window.md" 2>&1
check "window_check.py: a row per window" "[ \$(grep -c '^| gamma\|^| nu\|^| T' \"$tmp/window.md\") -eq 12 ]"
check "size_effect.png written" "[ -s \"$tmp/figs/size_effect.png\" ]"
# the DSMC convergence plots of docs/dsmc_results.md, from the committed data
for d in dsmc_convergence dsmc_convergence_resolved; do
  $py "$SRC/docs/$d.py" "$SRC/docs/$d.csv" "$tmp/figs/$d.png" >/dev/null 2>"$tmp/$d.err"
  check "docs/$d.py writes its figure" "[ -s \"$tmp/figs/$d.png\" ]"
done
# studies/hybrid_vs_md on a few cycles of two seeds: every configuration runs and is analysed
$py "$SRC/studies/hybrid_vs_md/compare.py" "$tmp/hyb" --shaker "$SHAKER" --scene "$SRC/scenes/default.toml" \
  --seeds 2 --sample-cycles 2 --set run.transient_cycles=2 --set run.block_cycles=1 >"$tmp/hyb.log" 2>&1
check "hybrid_vs_md/compare.py exits 0" "[ $? -eq 0 ]"
check "hybrid_vs_md figure written" "[ -s \"$tmp/hyb/hybrid_vs_md.png\" ]"
check "hybrid_vs_md t table: 7 configurations x 3 regions" "[ \$(grep -c 't = ' \"$tmp/hyb/hybrid_vs_md.md\") -eq 21 ]"
$py "$SRC/studies/paper/plot_FF.py" "$tmp/nowhere" "$tmp/figs" 2>"$tmp/missing.err"
check "missing result: exit 2" "[ $? -eq 2 ]"
check "missing result: message names the file" "grep -q 'nowhere/ref.h5' \"$tmp/missing.err\""
if [ $fails -ne 0 ]; then
  echo "--- run.log"; tail -20 "$tmp/run.log"; echo "--- hyb.log"; tail -20 "$tmp/hyb.log" 2>/dev/null; echo "--- table.err"; cat "$tmp/table.err"; echo "--- size"; cat "$tmp/size.md" "$tmp/size.err"
fi
echo "$fails failure(s)"
[ $fails -eq 0 ]
