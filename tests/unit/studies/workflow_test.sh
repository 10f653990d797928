#!/usr/bin/env bash
# The studies' workflow (studies/Snakefile) end to end on a tiny real case: two paper scenes and two
# seeds of the reference case at width 8σ for a few cycles, a paper figure drawn and the seeds'
# ensemble checked against a direct computation; the workflow killed mid-way and rerun, which must
# finish without redoing the finished runs; every figure of docs/figures/ the output of a rule in
# the full workflow's dry run; the Slurm profile's dry run and a real run through it with
# stand-ins for sbatch, sacct and scancel, its job scripts checked.
set -uo pipefail
: "${SHAKER:?}" "${SRC:?}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fails=$((fails + 1)); fi; }
export PYTHONDONTWRITEBYTECODE=1
snake=(snakemake -s "$SRC/studies/Snakefile")
# Width 8σ (213 grains), 2 + 4 cycles in blocks of 2: each run takes well under a second.
tiny=(shaker="$SHAKER" out="$tmp/out" docs="$tmp/docs" paper_width=8 seeds=2
      "paper_cases=[ref,e0.90_mu0.5_V0.55]" "paper_figures=[FF]"
      transient_cycles=2 sample_cycles=4 block_cycles=2)
targets=("$tmp/out/paper_w8/figures/FF.png" "$tmp/out/paper_w8/e0.90_mu0.5_V0.55.h5"
         "$tmp/out/reference/ensemble_w8.h5" "$tmp/out/reference/ensemble_w8_figures/FF.png")
runs=("$tmp/out/paper_w8/ref.h5" "$tmp/out/paper_w8/e0.90_mu0.5_V0.55.h5"
      "$tmp/out/reference/seeds_w8/s1.h5" "$tmp/out/reference/seeds_w8/s2.h5")

# 1. Killed mid-way: SIGTERM to Snakemake once the first run has its result (one job at a time,
# so the others are not done yet); the rerun of the same command must finish the rest and leave
# the finished runs' files untouched.
mkdir -p "$tmp/wd"
(cd "$tmp/wd" && exec "${snake[@]}" -c1 "${targets[@]}" --config "${tiny[@]}" >"$tmp/first.log" 2>&1) &
pid=$!
for _ in $(seq 600); do   # bounded poll (at most 600 x 0.1 s) for the first finished run
  # Snakemake's own word that a job is done (its bookkeeping is written by then): a result file
  # alone can appear before Snakemake has recorded the job, and a kill then makes it redo it.
  done_runs=$(ls "${runs[@]}" 2>/dev/null | wc -l)
  [ "$done_runs" -ge 1 ] && grep -qE '^[0-9]+ of [0-9]+ steps' "$tmp/first.log" 2>/dev/null && break
  kill -0 $pid 2>/dev/null || break
  sleep 0.1
done
kill -TERM $pid 2>/dev/null
wait $pid
first_rc=$?
finished=$(ls "${runs[@]}" 2>/dev/null)
n_finished=$(echo "$finished" | grep -c . || true)
check "the killed workflow stopped before finishing ($n_finished of ${#runs[@]} runs done)" \
  "[ $first_rc -ne 0 ] && [ $n_finished -ge 1 ] && [ $n_finished -lt ${#runs[@]} ]"
stamps() { for f in $finished; do stat -c '%n %i %Y' "$f"; done; }
before=$(stamps)
(cd "$tmp/wd" && "${snake[@]}" -c2 "${targets[@]}" --config "${tiny[@]}" >"$tmp/second.log" 2>&1)
check "the rerun of the same command finishes" "[ $? -eq 0 ]"
check "every target exists" "ls ${targets[*]} >/dev/null"
check "the finished runs were not redone (same inode and mtime)" "[ \"\$(stamps)\" = \"\$before\" ]"
redone=0
for f in $finished; do grep -q "output: $f" "$tmp/second.log" && redone=$((redone + 1)); done
check "the rerun's log schedules none of the finished runs" "[ $redone -eq 0 ]"
(cd "$tmp/wd" && "${snake[@]}" -n -c1 "${targets[@]}" --config "${tiny[@]}" >"$tmp/third.log" 2>&1)
check "a third call has nothing to do" "grep -q 'Nothing to be done' \"$tmp/third.log\""

# 2. The figure: a PNG of a sensible size; the ensemble: the mean and seed-to-seed error of the two
# seeds, recomputed here from the files without the package (n = 2: s/sqrt(2) = |a - b| / 2).
cat >"$tmp/check.py" <<'PYEOF'
import sys, h5py, numpy as np
from PIL import Image
png, ens, s1, s2 = sys.argv[1:5]
with Image.open(png) as im:
    assert im.size[0] >= 400 and im.size[1] >= 300, im.size
    assert len(set(im.convert("L").getdata())) > 2, "blank figure"
with h5py.File(s1) as a, h5py.File(s2) as b, h5py.File(ens) as e:
    assert int(e["ensemble"].attrs["seeds"]) == 2
    for k in ("nu", "T", "gamma4"):
        x, y = a["/profiles/" + k][()], b["/profiles/" + k][()]
        assert not np.array_equal(x, y), "the two seeds are identical"
        m, s = e["ensemble/" + k][()], e["ensemble/" + k + "_seed_err"][()]
        ok = np.isfinite(x) & np.isfinite(y)
        assert np.allclose(m[ok], (x[ok] + y[ok]) / 2, rtol=1e-12, atol=0), k
        assert np.allclose(s[ok], np.abs(x[ok] - y[ok]) / 2, rtol=1e-12, atol=0), k
print("figure and ensemble ok")
PYEOF
check "FF.png drawn and the ensemble matches a direct computation" \
  "/usr/bin/python3 \"$tmp/check.py\" ${targets[0]} ${targets[2]} ${runs[2]} ${runs[3]}"
check "FF.png drawn from the ensemble" "/usr/bin/python3 \"$tmp/check.py\" ${targets[3]} ${targets[2]} ${runs[2]} ${runs[3]}"

# 3. The full workflow's dry run (default settings) makes every committed figure of docs/figures/.
(cd "$tmp/wd" && "${snake[@]}" -n all --config shaker="$SHAKER" out="$tmp/full" >"$tmp/dry.log" 2>&1)
check "dry run of all" "[ $? -eq 0 ]"
missing=0
for f in $(cd "$SRC" && find docs/figures -name '*.png'); do
  grep -q "output: .*$SRC/$f" "$tmp/dry.log" || { echo "     not made by any rule: $f"; missing=$((missing + 1)); }
done
check "every PNG of docs/figures/ is the output of a rule" "[ $missing -eq 0 ]"

# 4. The Slurm profile: a dry run, then a real run of two seeds and their ensemble through stand-ins
# that keep each job script and run it at once.
mkdir -p "$tmp/bin" "$tmp/jobs" "$tmp/slurm"
cat >"$tmp/bin/sbatch" <<EOF
#!/usr/bin/env bash
n=\$(ls "$tmp/jobs" | grep -c '\.sh\$'); id=\$((1000 + n))
echo "\$*" >"$tmp/jobs/\$id.args"
cp "\${@: -1}" "$tmp/jobs/\$id.sh"
bash "\${@: -1}" >"$tmp/jobs/\$id.out" 2>&1; echo \$? >"$tmp/jobs/\$id.rc"
echo \$id
EOF
cat >"$tmp/bin/sacct" <<EOF
#!/usr/bin/env bash
id=\$2; [ "\$(cat "$tmp/jobs/\$id.rc")" = 0 ] && echo COMPLETED || echo FAILED
EOF
printf '#!/bin/sh\nexit 0\n' >"$tmp/bin/scancel"
chmod +x "$tmp/bin/"*
slurm_cfg=(shaker="$SHAKER" out="$tmp/slurm/out" docs="$tmp/slurm/docs" paper_width=8 seeds=2
           transient_cycles=2 sample_cycles=4 block_cycles=2)
(cd "$tmp/slurm" && PATH="$tmp/bin:$PATH" snakemake --profile "$SRC/studies/profiles/slurm" -s "$SRC/studies/Snakefile" \
   -n "$tmp/slurm/out/reference/ensemble_w8.h5" --config "${slurm_cfg[@]}" >"$tmp/slurm_dry.log" 2>&1)
check "dry run with the Slurm profile" "[ $? -eq 0 ] && grep -q 'shaker_run' \"$tmp/slurm_dry.log\""
(cd "$tmp/slurm" && PATH="$tmp/bin:$PATH" snakemake --profile "$SRC/studies/profiles/slurm" -s "$SRC/studies/Snakefile" \
   "$tmp/slurm/out/reference/ensemble_w8.h5" --config "${slurm_cfg[@]}" >"$tmp/slurm.log" 2>&1)
check "the workflow through the Slurm profile finishes" "[ $? -eq 0 ] && [ -s \"$tmp/slurm/out/reference/ensemble_w8.h5\" ]"
check "three jobs submitted (two runs, one ensemble)" "[ \$(ls \"$tmp/jobs\"/*.sh | wc -l) -eq 3 ]"
# the runs' sbatch lines ask for one core and the memory of a 213-grain run (Snakefile _mem_mb)
check "run jobs request 1 core and 300 MB" "[ \$(grep -l 'shaker-shaker_run' \"$tmp/jobs\"/*.args | xargs grep -l -- '--cpus-per-task=1 --mem=300M' | wc -l) -eq 2 ]"
check "the job scripts run one rule each through snakemake" \
  "[ \$(grep -l -- '--allowed-rules' \"$tmp/jobs\"/*.sh | wc -l) -eq 3 ] && grep -q 'shaker_run' \"$tmp/jobs\"/1000.sh"

if [ $fails -ne 0 ]; then
  for l in first second dry slurm_dry slurm; do echo "--- $l.log"; tail -25 "$tmp/$l.log" 2>/dev/null; done
  tail -5 "$tmp"/jobs/*.out 2>/dev/null
fi
echo "$fails failure(s)"
[ $fails -eq 0 ]
