#!/usr/bin/env bash
# End-to-end checks of the automatic hybrid band through the CLI: check reports the pilot, a run
# writes the band it placed and the pilot's cost to /run, and a run interrupted during the pilot
# and resumed from its checkpoint equals an uninterrupted one.
set -u
: "${SHAKER:?}" "${SRC:?}"
. "$SRC/tests/unit/app/testlib.sh"
scene="$SRC/tests/regression/tiny_auto_band.toml"

"$SHAKER" check "$scene" > check.txt 2>&1 && ok || bad "check of the auto-band scene"
grep -q "^# hybrid band: auto, placed after a pilot of 4 cycles" check.txt && ok || bad "check reports the pilot"

"$SHAKER" run "$scene" -o whole.h5 --quiet 2> err.txt && ok || bad "auto-band run"
$PY - whole.h5 <<'PYEOF' && ok || bad "/run holds the band the pilot placed"
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    a = f["/run"].attrs
    lo, hi = a["band_bottom"], a["band_top"]
    assert 4.0 <= lo and hi == lo + 10.0 and hi <= 119.0, (lo, hi)   # amplitude + 1 .. height - 1
    assert list(f["/band/edges"][()]) == [lo, hi]
    assert a["pilot_md_events"] > 0 and a["pilot_found"] == 1
    assert 0 < a["pilot_md_events"] < a["md_events"]
    assert a["dsmc_events"] > 0                                       # the gas went to the DSMC
PYEOF

# Interrupted twice, inside the pilot (stop 8: 1.6 cycles at 5 stops a cycle in the transient)
# and after it (5.6 cycles), then resumed: the same events and results as the uninterrupted run.
"$SHAKER" run "$scene" -o parts.h5 --quiet --stop-after 8 2> /dev/null
[ $? -eq 1 ] && [ -f parts.checkpoint.h5 ] && ok || bad "interrupted during the pilot"
$PY -c "
import h5py, sys
with h5py.File('parts.checkpoint.h5', 'r') as f:
    sys.exit(0 if f['/state/pilot'][()][0] == 0 else 1)" && ok || bad "first checkpoint is inside the pilot"
"$SHAKER" resume parts.checkpoint.h5 --quiet --stop-after 20 2> /dev/null
[ $? -eq 1 ] && ok || bad "interrupted again after the pilot"
"$SHAKER" resume parts.checkpoint.h5 --quiet 2> /dev/null && ok || bad "resume to the end"
$PY "$SRC/tests/unit/app/same_output.py" whole.h5 parts.h5 --mode hybrid \
  --attrs events,collisions,md_events,dsmc_events,band_bottom,band_top,pilot_md_events,band_to_dsmc && ok \
  || bad "resumed auto-band run equals the uninterrupted one"

# A hand-placed band still works with the keys it always had.
"$SHAKER" run "$scene" -o manual.h5 --quiet --set 'hybrid.band="manual"' --set hybrid.band_bottom=14 \
  --set hybrid.band_top=20 2> /dev/null && ok || bad "manual band run"
$PY -c "
import h5py, sys
with h5py.File('manual.h5', 'r') as f:
    a = f['/run'].attrs
    sys.exit(0 if (a['band_bottom'], a['band_top'], a['pilot_md_events']) == (14.0, 20.0, 0) else 1)" && ok \
  || bad "manual band written as given"
# Band keys given without band = "manual" are refused before any work.
"$SHAKER" run "$scene" -o refused.h5 --quiet --set hybrid.band_bottom=14 > /dev/null 2> err.txt
[ $? -eq 2 ] && grep -q 'hybrid.band_bottom: used only with hybrid.band = "manual"' err.txt && [ ! -e refused.h5 ] \
  && ok || bad "band_bottom with the auto band refused"

finish
