#!/usr/bin/env bash
# End-to-end: `shaker run` and `shaker check` in mode hydro. Exit codes (0 / 1 / 2), messages of
# the form "error: FILE: KEY: ...", and no output file after a failure.
set -u
: "${SHAKER:?set SHAKER to the executable}"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
check() {  # check NAME EXPECTED_RC ACTUAL_RC
  if [ "$2" != "$3" ]; then
    echo "FAIL: $1: exit $3, expected $2"
    fail=1
  else
    echo "ok: $1"
  fi
}

cat > "$dir/h.toml" <<'EOF'
[scene]
mode = "hydro"
[grains]
count = 8333
[box]
width = 50.0
height = 300.0
[hydro]
grid_points = 150
z_bottom = 35.0
boundary_temperature = 30.0
mass_above = 0.6
EOF

"$SHAKER" check "$dir/h.toml" > "$dir/check.txt" 2>&1
check "check a hydro scene" 0 $?
grep -q '^\[hydro\]' "$dir/check.txt" || { echo "FAIL: resolved scene lacks [hydro]"; fail=1; }

for backend in kinsol snes; do
  "$SHAKER" run "$dir/h.toml" -o "$dir/$backend.h5" --set hydro.backend=$backend 2> "$dir/$backend.err"
  status=$?
  if [ $status -eq 2 ] && grep -q "hydro.backend: not part of this build" "$dir/$backend.err"; then
    echo "skip: $backend is not part of this build"  # configured without it: skip, not fail
    continue
  fi
  check "run hydro on $backend" 0 $status
  [ -f "$dir/$backend.h5" ] || { echo "FAIL: no output for $backend"; fail=1; }
  grep -q "hydro: converged" "$dir/$backend.err" || { echo "FAIL: no summary line for $backend"; cat "$dir/$backend.err"; fail=1; }
done

# Bad solver settings: a clear error with the residual history, exit 1, no file.
"$SHAKER" run "$dir/h.toml" -o "$dir/bad.h5" --set hydro.max_iterations=1 --set hydro.continuation=none \
  --set hydro.fallback=none 2> "$dir/bad.err"
check "bad solver settings" 1 $?
[ -e "$dir/bad.h5" ] && { echo "FAIL: a failed solve left a file"; fail=1; }
ls "$dir" | grep -q 'bad.h5.tmp' && { echo "FAIL: a failed solve left a temporary"; fail=1; }
grep -q "did not converge" "$dir/bad.err" || { echo "FAIL: no convergence message"; cat "$dir/bad.err"; fail=1; }
grep -q "residual" "$dir/bad.err" || { echo "FAIL: no residual history"; fail=1; }

# Impossible boundary data: invalid input, exit 2, one message naming the key.
"$SHAKER" run "$dir/h.toml" -o "$dir/x.h5" --set hydro.boundary_temperature=-5 2> "$dir/e1.err"
check "negative boundary temperature" 2 $?
grep -q "error: --set: hydro.boundary_temperature:" "$dir/e1.err" || { echo "FAIL: message"; cat "$dir/e1.err"; fail=1; }
"$SHAKER" run "$dir/h.toml" -o "$dir/x.h5" --set hydro.z_bottom=350 2> "$dir/e2.err"
check "z0 outside the box" 2 $?
grep -q "hydro.z_bottom: outside the box" "$dir/e2.err" || { echo "FAIL: message"; cat "$dir/e2.err"; fail=1; }
"$SHAKER" run "$dir/h.toml" -o "$dir/x.h5" --set hydro.boundary_file="$dir/none.h5" --set hydro.boundary_temperature=0 \
  --set hydro.mass_above=0 2> "$dir/e3.err"
check "missing boundary file" 2 $?
grep -q "hydro.boundary_file: boundary file missing" "$dir/e3.err" || { echo "FAIL: message"; cat "$dir/e3.err"; fail=1; }
"$SHAKER" run "$dir/h.toml" -o "$dir/x.h5" --set hydro.boundary_temperature=0.05 --set hydro.mass_above=3 \
  --set hydro.restitution_model=value --set hydro.restitution_value=0.95 2> "$dir/e4.err"
check "boundary data beyond close packing" 2 $?
grep -q "hydro.g0: the boundary data need nu" "$dir/e4.err" || { echo "FAIL: message"; cat "$dir/e4.err"; fail=1; }
[ -e "$dir/x.h5" ] && { echo "FAIL: invalid input left a file"; fail=1; }
exit $fail
