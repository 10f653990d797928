#!/usr/bin/env bash
# End-to-end check that a run which cannot progress says why and keeps its last stop: a grain on
# a still plate with the resting mode off (md.rest_speed = 0) repeats one plate impact at one
# instant; the run must exit 1 with a message naming the grain, the model and the time, leave
# the checkpoint of its last stop, no output and no temporary or lock file, and do so after a
# bounded count of events (the time limit below is a hang guard, not a performance bound).
set -u
: "${SHAKER:?}" "${SRC:?}"
R="$SRC/tests/regression"
. "$SRC/tests/unit/app/testlib.sh"

set_args=(--set grains.count=1 --set plate.amplitude=0 --set md.rest_speed=0
          --set grains.restitution_law=constant --set grains.restitution=0.5 --set grains.friction=0)
timeout 60 "$SHAKER" run "$R/tiny.toml" -o s.h5 --quiet "${set_args[@]}" >out.txt 2>err.txt
st=$?
[ "$st" -eq 1 ] && ok || { bad "stalled run: exit $st, wanted 1"; sed 's/^/    /' err.txt | head -8; }
grep -q "MD: no progress at t = " err.txt && ok || bad "message names the time ($(head -3 err.txt))"
grep -q "grain 0 " err.txt && ok || bad "message names the grain"
grep -q "(plate)" err.txt && ok || bad "message names the event"
grep -q "md.rest_speed" err.txt && ok || bad "message names the model's setting"
grep -q "the run cannot progress: the state of the last stop" err.txt && ok || bad "message names the checkpoint"
[ -f s.checkpoint.h5 ] && ok || bad "checkpoint of the last stop written"
[ ! -e s.h5 ] && ok || bad "no output written"
left=$(find "$work" -name '*.tmp-*' -o -name '*.lock' | head -3)
[ -z "$left" ] && ok || bad "left behind: $left"

finish
