#!/usr/bin/env bash
# Smoke test of studies/paper through the workflow (studies/Snakefile, target paper): every case for
# a few cycles, every figure script, the table and the size-effect comparison, end to end on real
# (short) runs; and the hybrid_map target (studies/hybrid_vs_md) likewise. The scripts import the
# studies' package (studies/shaker_io) with studies/ on PYTHONPATH. Checks
# that each figure is written, that the table has a row per statement and its numbers match a
# direct computation, that two seeds differ by what their error bars say, that a run compared
# with itself shows no difference, and that a missing result is an exit-2 error naming the file.
set -uo pipefail
: "${SHAKER:?}" "${SRC:?}"
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export PYTHONPATH="$SRC/studies" PYTHONDONTWRITEBYTECODE=1
snake=(snakemake -s "$SRC/studies/Snakefile" -c2 --directory "$tmp")
fails=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fails=$((fails + 1)); fi; }

"${snake[@]}" paper --config shaker="$SHAKER" out="$tmp/wf" docs="$tmp/docs" \
  transient_cycles=2 sample_cycles=4 block_cycles=2 >"$tmp/run.log" 2>&1
check "snakemake paper exits 0" "[ $? -eq 0 ]"
ln -s "$tmp/wf/paper_w50" "$tmp/out"
ln -s "$tmp/wf/paper_w50/figures" "$tmp/figs"
n_scenes=$(ls "$SRC"/studies/paper/scenes/*.toml | wc -l)
check "one result per scene ($n_scenes)" "[ \$(ls \"$tmp\"/out/*.h5 | grep -vc checkpoint) -eq $n_scenes ]"
check "the workflow's table has 19 statements" "[ \$(grep -c '^| ' \"$tmp/out/table.md\") -eq 21 ]"
for s in "$SRC"/studies/paper/plot_*.py; do
  label=$(basename "$s" .py); label=${label#plot_}
  check "figure $label.png written" "[ -s \"$tmp/figs/$label.png\" ]"
done
$py "$SRC/studies/paper/table.py" "$tmp/out" >"$tmp/table.md" 2>"$tmp/table.err"
check "table.py exits 0" "[ $? -eq 0 ]"
check "table has 19 statements (+ 2 header lines)" "[ \$(grep -c '^| ' \"$tmp/table.md\") -eq 21 ]"
# The table's numbers, recomputed here from the result files without the studies' code: the
# shares above 35 sigma, the range of lambda over 40-100 sigma, N_coll above 35 sigma and E_rot/E_tr.
cat >"$tmp/table_check.py" <<'PYEOF'
import sys, h5py, numpy as np
out, table = sys.argv[1], open(sys.argv[2]).read()
def row(start):
    return next(l for l in table.splitlines() if l.startswith('| ' + start)).split(' | ')[1]
with h5py.File(out + '/ref.h5') as f:
    z, ph, nu = f['/profiles/z'][()], f['/profiles/phase'][()], f['/profiles/nu'][()]
    uni = np.abs(ph * 10 - np.round(ph * 10)) < 1e-6
    nu = np.nanmean(nu[uni], axis=0)
    share = 100 * np.nansum(nu[z > 35]) / np.nansum(nu)
    sel = (z >= 40) & (z < 100)
    lam = np.sqrt(np.pi) / (12 * np.sqrt(2) * nu[sel])
    nc = np.nanmax(f['/profiles/ncoll'][()][z > 35])
    k, r = f['/energy/kinetic'][()], f['/energy/rotational'][()]
    rot = np.mean(r[len(k) // 2:] / k[len(k) // 2:])
assert row('about 20%').startswith(f'{share:.1f}% above 35σ'), (row('about 20%'), share)
assert row('λ from').startswith(f'{np.nanmin(lam):.0f}σ to {np.nanmax(lam):.0f}σ'), (row('λ from'), lam)
assert f'max above 35σ {nc:.2f}' in row('N_coll'), (row('N_coll'), nc)
assert row('rotational').startswith(f'E_rot/E_tr = {rot:.3f} ± '), (row('rotational'), rot)
PYEOF
check "table rows match a direct computation from ref.h5" "$py \"$tmp/table_check.py\" \"$tmp/out\" \"$tmp/table.md\""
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
# Two seeds of a small bed (20 batches of 2 cycles each), window averages of five fields over five
# height windows (shaker_io.stats.window_mean), differences in units of the combined errors: chi^2/dof
# near 1 if the error bars are right. Bound: the fields of one window move together, so count
# the 25 terms as 5 independent ones; chi^2_5 / 5 lies in [0.04, 4.1] with probability 0.998.
for seed in 1 2; do
  "$SHAKER" run "$SRC/tests/regression/tiny.toml" -o "$tmp/seed$seed.h5" --quiet --set scene.seed=$seed \
    --set run.transient_cycles=10 --set run.sample_cycles=40 --set run.block_cycles=2 >/dev/null 2>&1
done
cat >"$tmp/seed_chi2.py" <<'PYEOF'
import sys
import numpy as np
from shaker_io import paper as C
a, b = C.load(sys.argv[2], 'seed1'), C.load(sys.argv[2], 'seed2')
r = []
for key in ('nu', 'T', 'Tx', 'Tz', 'gamma4'):
    for w in ((2, 6), (6, 12), (12, 20), (20, 30), (30, 50)):
        (ma, ea), (mb, eb) = C.window_mean(a, key, *w), C.window_mean(b, key, *w)
        r.append((ma - mb) / np.hypot(ea, eb))
chi2 = np.mean(np.square(r))
print(f'two seeds: chi2/dof = {chi2:.2f} over {len(r)} window averages')
assert np.all(np.isfinite(r)) and 0.04 < chi2 < 4.1, (chi2, r)
PYEOF
check "two seeds: chi2/dof of window averages within [0.04, 4.1]" "$py \"$tmp/seed_chi2.py\" \"$SRC/studies/paper\" \"$tmp\""
# the window-error calibration script runs (the smoke cases stand in for seeds)
$py "$SRC/studies/paper/window_check.py" "$tmp/out" >"$tmp/window.md" 2>&1
check "window_check.py: a row per window" "[ \$(grep -c '^| gamma\|^| nu\|^| T' \"$tmp/window.md\") -eq 12 ]"
check "size_effect.png written" "[ -s \"$tmp/figs/size_effect.png\" ]"
# the DSMC convergence plots of docs/dsmc_results.md, from the committed data
for d in dsmc_convergence dsmc_convergence_resolved; do
  $py "$SRC/docs/$d.py" "$SRC/docs/$d.csv" "$tmp/figs/$d.png" >/dev/null 2>"$tmp/$d.err"
  check "docs/$d.py writes its figure" "[ -s \"$tmp/figs/$d.png\" ]"
done
# the hybrid_map target on a few cycles of two seeds: every configuration runs and is analysed
"${snake[@]}" hybrid_map --config shaker="$SHAKER" out="$tmp/wf" docs="$tmp/docs" hybrid_seeds=2 \
  hybrid_sample_cycles=2 transient_cycles=2 block_cycles=1 >"$tmp/hyb.log" 2>&1
check "snakemake hybrid_map exits 0" "[ $? -eq 0 ]"
check "hybrid_vs_md figure written" "[ -s \"$tmp/docs/figures/hybrid_vs_md.png\" ]"
check "hybrid_vs_md t table: 7 configurations x 3 regions" "[ \$(grep -c 't = ' \"$tmp/docs/hybrid_vs_md_table.md\") -eq 21 ]"
$py "$SRC/studies/paper/plot_FF.py" "$tmp/nowhere" "$tmp/figs" 2>"$tmp/missing.err"
check "missing result: exit 2" "[ $? -eq 2 ]"
check "missing result: message names the file" "grep -q 'nowhere/ref.h5' \"$tmp/missing.err\""
if [ $fails -ne 0 ]; then
  echo "--- run.log"; tail -20 "$tmp/run.log"; echo "--- hyb.log"; tail -20 "$tmp/hyb.log" 2>/dev/null; echo "--- table.err"; cat "$tmp/table.err"; echo "--- size"; cat "$tmp/size.md" "$tmp/size.err"
fi
echo "$fails failure(s)"
[ $fails -eq 0 ]
