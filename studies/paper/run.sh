#!/usr/bin/env bash
# Runs every case of studies/paper/scenes/ (two at a time) and then every plot_*.py; a case whose
# OUT/CASE.h5 exists is skipped, one with OUT/CASE.checkpoint.h5 resumed (`shaker resume`).
# Usage: studies/paper/run.sh [--full] [--jobs N] [--out DIR] [--figs DIR] [--no-plots] [--set KEY=VALUE]...
#   (the options: run.sh --help)
set -euo pipefail
usage() {
  cat <<'EOF'
Runs every case of studies/paper/scenes/ (two at a time) and then every plot_*.py.
A case whose result OUT/CASE.h5 exists is skipped; one with OUT/CASE.checkpoint.h5 is resumed
(`shaker resume`), so an interrupted set continues where it stopped.
Usage: studies/paper/run.sh [--full] [--jobs N] [--out DIR] [--figs DIR] [--no-plots] [--set KEY=VALUE]...
  --full      the paper's width: --set box.width=200 --set grains.count=133328
              (default out dir then studies/paper/out_w200, figures docs/figures/paper: the
              committed set that docs/validation.md shows)
  --jobs N    parallel shaker processes (default 2)
  --out DIR   result folder (default studies/paper/out)
  --figs DIR  figure folder (default studies/paper/figures; with --full docs/figures/paper)
  --set K=V   extra overrides passed to every `shaker run` (e.g. shorter smoke runs)
EOF
}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
shaker="${SHAKER:-$root/build/shaker}"  # SHAKER overrides (tests)
full=0 jobs=2 plots=1 out="" figs=""
sets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --full) full=1 ;;
    --jobs) jobs=$2; shift ;;
    --out) out=$2; shift ;;
    --figs) figs=$2; shift ;;
    --no-plots) plots=0 ;;
    --set) sets+=(--set "$2"); shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "run.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
if [ $full = 1 ]; then
  sets=(--set box.width=200 --set grains.count=133328 "${sets[@]}")
  out=${out:-$here/out_w200}; figs=${figs:-$root/docs/figures/paper}
else
  out=${out:-$here/out}; figs=${figs:-$here/figures}
fi
mkdir -p "$out" "$figs"
export PYTHONDONTWRITEBYTECODE=1

run_case() {  # $1 = scene file
  local name; name=$(basename "$1" .toml)
  local res="$out/$name.h5" ck="$out/$name.checkpoint.h5" log="$out/$name.log"
  if [ -f "$res" ]; then echo "skip   $name (result exists)"; return 0; fi
  local t0=$SECONDS
  if [ -f "$ck" ]; then
    echo "resume $name"
    "$shaker" resume "$ck" -o "$res" --quiet >>"$log" 2>&1 || { echo "FAILED $name (see $log)"; return 1; }
  else
    echo "run    $name"
    "$shaker" run "$1" -o "$res" "${sets[@]}" --quiet >>"$log" 2>&1 || { echo "FAILED $name (see $log)"; return 1; }
  fi
  echo "done   $name ($((SECONDS - t0)) s)"
}

fails=0
for s in "$here"/scenes/*.toml; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || fails=$((fails + 1)); done
  run_case "$s" &
done
while [ "$(jobs -rp | wc -l)" -gt 0 ]; do wait -n || fails=$((fails + 1)); done
wait || true
fails=0   # count by result files: a job reaped without `wait -n` must not hide a failure
for s in "$here"/scenes/*.toml; do
  [ -f "$out/$(basename "$s" .toml).h5" ] || { echo "run.sh: no result for $(basename "$s" .toml)" >&2; fails=$((fails + 1)); }
done
[ $fails = 0 ] || echo "run.sh: $fails case(s) failed" >&2

if [ $plots = 1 ]; then
  for p in "$here"/plot_*.py; do
    rc=0; /usr/bin/python3 "$p" "$out" "$figs" || rc=$?
    [ $rc = 0 ] || echo "run.sh: $(basename "$p") exited $rc (see its message)" >&2
  done
fi
[ $fails = 0 ]
