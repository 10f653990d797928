#!/usr/bin/env bash
# End-to-end checks that input and output cannot lose work: output paths refused before the first
# event, a second run on one output refused, signals answered inside long advances, interrupted
# runs resumed bit for bit, corrupted and edited checkpoints refused, no temporary file left.
# Time bounds here are generous fixed limits (a run that ignores a signal would take minutes),
# not performance assertions.
set -u
: "${SHAKER:?}" "${SRC:?}"
SAME="$SRC/tests/unit/app/same_output.py"
R="$SRC/tests/regression"
pids=()
io_cleanup() {  # background runs killed, the full-disk mount undone, read-only folders made removable
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; done
  mountpoint -q "$work/full" 2>/dev/null && umount "$work/full"
  chmod -R u+w "$work" 2>/dev/null
}
CLEANUP=io_cleanup
. "$SRC/tests/unit/app/testlib.sh"
no_progress() {  # refused before the first event: no progress line at all
  if grep -q '^shaker:' err.txt; then bad "$1: a progress line was printed"; else ok; fi
}
# start_bg OUTFILE command...: runs in the background, its pid in $bg
start_bg() {
  local log=$1; shift
  "$@" >/dev/null 2>"$log" &
  bg=$!
  pids+=("$bg")
}
# wait_exit PID SECONDS: sets $st to the exit status, or 255 when still running after SECONDS
wait_exit() {
  local pid=$1 limit=$2 k=0
  while kill -0 "$pid" 2>/dev/null; do
    k=$((k + 1))
    if [ "$k" -gt $((limit * 10)) ]; then kill -KILL "$pid" 2>/dev/null; wait "$pid" 2>/dev/null; st=255; return; fi
    sleep 0.1
  done
  wait "$pid"; st=$?
}
wait_file() {  # wait_file PATH: up to 20 s for PATH to appear
  local k=0
  while [ ! -e "$1" ] && [ "$k" -lt 200 ]; do sleep 0.1; k=$((k + 1)); done
  [ -e "$1" ]
}
leftovers() {  # no temporary or lock file anywhere under the work folder
  local left
  left=$(find "$work" -name '*.tmp-*' -o -name '*.lock' | head -3)
  if [ -z "$left" ]; then ok; else bad "$1: left behind: $left"; fi
}

# A cube whose one advance lasts minutes (two stops: t = 0 and the end), in md and dsmc, and a
# hybrid bed with many cycles.
LONG_MD=("$R/tiny_cube.toml" --set run.duration=1000000 --set sampling.timeseries_points=2 --set grains.restitution=1)
LONG_DSMC=("$R/tiny_dsmc_cube.toml" --set run.duration=1000000 --set sampling.timeseries_points=2 --set grains.restitution=1)
LONG_HYB=("$R/tiny_hybrid.toml" --set run.sample_cycles=100000)

# 1. Unwritable outputs are refused before the first event, and nothing is left behind.
mkdir -p empty
expect_status 2 "missing output folder" -- "$SHAKER" run "$R/tiny.toml" -o nodir/x.h5
expect_err '^error: nodir/x.h5: the output folder nodir does not exist' "missing folder message"
no_progress "missing output folder"
expect_status 2 "output is a directory" -- "$SHAKER" run "$R/tiny.toml" -o empty
expect_err '^error: empty: output path is a directory' "directory message"
no_progress "output is a directory"
expect_status 2 "output is a device, with --force" -- "$SHAKER" run "$R/tiny.toml" -o /dev/null --force
expect_err '^error: /dev/null: the output path is not a regular file.*--force replaces only regular files' "device message"
[ -c /dev/null ] && ok || bad "/dev/null is still a device"
[ ! -e /dev/null.lock ] && ok || bad "no lock file beside /dev/null"
expect_status 2 "output in a folder that takes no file" -- "$SHAKER" run "$R/tiny.toml" -o /proc/shaker-io-test.h5
expect_err '^error: /proc/shaker-io-test.h5: ' "no-file folder message"
no_progress "folder that takes no file"
if [ "$(id -u)" -ne 0 ]; then  # root writes into read-only folders
  mkdir ro && chmod 555 ro
  expect_status 2 "read-only output folder" -- "$SHAKER" run "$R/tiny.toml" -o ro/x.h5
  expect_err '^error: ro/x.h5: the output folder ro is not writable' "read-only folder message"
fi
expect_status 2 "checkpoint path is a directory" -- bash -c "mkdir -p cpdir.checkpoint.h5 && '$SHAKER' run '$R/tiny.toml' -o cpdir.h5"
expect_err '^error: cpdir.checkpoint.h5: the checkpoint path is a directory' "checkpoint directory message"
rmdir cpdir.checkpoint.h5
[ -z "$(ls empty)" ] && ok || bad "nothing written into the refused directory"
leftovers "refused outputs"
# A full disk (a small tmpfs, where this machine lets us mount one): refused before the first
# event when nothing fits; when it fills up at a checkpoint, exit 1 with nothing left behind.
mkdir -p full
if mount -t tmpfs -o size=64k tmpfs full 2>/dev/null; then
  dd if=/dev/zero of=full/fill bs=1k count=100 2>/dev/null
  expect_status 2 "full disk" -- "$SHAKER" run "$R/tiny.toml" -o full/x.h5
  expect_err '^error: full/x.h5: cannot write in the output folder \(No space left on device' "full disk message"
  no_progress "full disk"
  rm full/fill; dd if=/dev/zero of=full/fill bs=1k count=40 2>/dev/null
  expect_status 1 "disk full at a checkpoint" -- "$SHAKER" run "$R/tiny.toml" -o full/x.h5 --quiet
  expect_err '^error: full/x.checkpoint.h5: HDF5: .*\(is the disk full\?\)' "disk full at a checkpoint message"
  [ "$(ls full)" = fill ] && ok || bad "a full disk: nothing left ($(ls full))"
  umount full
fi

# 2. A second run on the same output is refused while the first runs (even with --force), and a
# signal inside the first one's long advance is answered within seconds with a checkpoint.
start_bg first.err "$SHAKER" run "${LONG_MD[@]}" -o c.h5 --quiet
first=$bg
wait_file c.lock && ok || bad "the first run holds c.lock"
expect_status 2 "concurrent second run" -- "$SHAKER" run "$R/tiny_cube.toml" -o c.h5 --quiet
expect_err '^error: c.h5: another shaker run is using this output \(lock c.lock held by process [0-9]+\)' "second run message"
expect_status 2 "concurrent second run with --force" -- "$SHAKER" run "$R/tiny_cube.toml" -o c.h5 --quiet --force
expect_err 'another shaker run is using this output' "second forced run message"
sleep 0.5
kill -INT "$first"
wait_exit "$first" 10
[ "$st" -eq 1 ] && ok || bad "SIGINT in a long MD advance: exit $st within 10 s, wanted 1"
grep -q "interrupted between stops" first.err && ok || bad "MD: interrupted inside the advance ($(cat first.err))"
[ -f c.checkpoint.h5 ] && [ ! -e c.h5 ] && ok || bad "MD: a checkpoint and no result after SIGINT"
leftovers "interrupted MD run"
# A later run never deletes that waiting checkpoint without --force.
cp c.checkpoint.h5 keep.h5
expect_status 2 "fresh run over a waiting checkpoint" -- "$SHAKER" run "$R/tiny_cube.toml" -o c.h5 --quiet
expect_err '^error: c.checkpoint.h5: a checkpoint of an interrupted run on this output exists' "waiting checkpoint message"
cmp -s c.checkpoint.h5 keep.h5 && ok || bad "the waiting checkpoint is untouched"
# Resuming it, then SIGTERM: again a checkpoint within seconds; a concurrent resume is refused.
start_bg resume.err "$SHAKER" resume c.checkpoint.h5 --quiet
res=$bg
wait_file c.lock && ok || bad "the resume holds c.lock"
expect_status 2 "concurrent resume" -- "$SHAKER" resume c.checkpoint.h5 --quiet
expect_err 'another shaker run is using this output' "concurrent resume message"
sleep 0.5
kill -TERM "$res"
wait_exit "$res" 10
[ "$st" -eq 1 ] && ok || bad "SIGTERM in a resumed long advance: exit $st within 10 s, wanted 1"
leftovers "interrupted resume"

start_bg dsmc.err "$SHAKER" run "${LONG_DSMC[@]}" -o d.h5 --quiet
wait_file d.lock; sleep 1
kill -INT "$bg"
wait_exit "$bg" 10
[ "$st" -eq 1 ] && ok || bad "SIGINT in a long DSMC advance: exit $st within 10 s, wanted 1"
grep -q "interrupted between stops" dsmc.err && ok || bad "DSMC: interrupted inside the advance ($(cat dsmc.err))"
start_bg hyb.err "$SHAKER" run "${LONG_HYB[@]}" -o h.h5 --quiet
wait_file h.lock; sleep 1
kill -TERM "$bg"
wait_exit "$bg" 10
[ "$st" -eq 1 ] && ok || bad "SIGTERM in a long hybrid run: exit $st within 10 s, wanted 1"
[ -f h.checkpoint.h5 ] && ok || bad "hybrid: checkpoint after SIGTERM"
# Two SIGINTs: the second exits at once (130) unless the first had already finished (1).
start_bg twice.err "$SHAKER" run "${LONG_MD[@]}" -o t.h5 --quiet
wait_file t.lock; sleep 0.5
kill -INT "$bg"; kill -INT "$bg"
wait_exit "$bg" 10
{ [ "$st" -eq 130 ] || [ "$st" -eq 1 ]; } && ok || bad "two SIGINTs: exit $st, wanted 130 (or 1)"
leftovers "signalled runs"

# 3. Interrupted inside an advance (at a reproducible collision), resumed: the same result as an
# uninterrupted run, in every particle mode.
resume_same() {  # resume_same NAME SCENE N SAME-ARGS... -- extra run args...
  local name=$1 scene=$2 n=$3; shift 3
  local same=() extra=()
  while [ $# -gt 0 ] && [ "$1" != -- ]; do same+=("$1"); shift; done
  [ $# -gt 0 ] && shift
  extra=("$@")
  expect_status 0 "$name: uninterrupted" -- "$SHAKER" run "$scene" -o "$name.h5" --quiet "${extra[@]}"
  expect_status 1 "$name: interrupted" -- "$SHAKER" run "$scene" -o "${name}_r.h5" --quiet --interrupt-after "$n" "${extra[@]}"
  expect_err "interrupted between stops" "$name: interrupted inside an advance"
  expect_status 0 "$name: resumed" -- "$SHAKER" resume "${name}_r.checkpoint.h5" --quiet
  $PY "$SAME" "$name.h5" "${name}_r.h5" "${same[@]}" && ok || bad "$name: resumed output equals uninterrupted output"
}
resume_same mdcube "$R/tiny_cube.toml" 20000 -- --set run.duration=200 --set sampling.timeseries_points=3 --set grains.restitution=1
resume_same dsmcbed "$R/tiny_dsmc.toml" 3000 --mode dsmc --attrs events,collisions,plate_collisions,steps,candidates
resume_same hybrid "$R/tiny_hybrid.toml" 3000 --mode hybrid --attrs events,collisions,md_events,dsmc_events,band_to_dsmc,band_to_md,band_exchanges

# 4. Resume writes beside the checkpoint, and checks its output before computing.
mkdir -p sub elsewhere
expect_status 1 "interrupted run in a subfolder" -- "$SHAKER" run "$R/tiny.toml" -o sub/s.h5 --quiet --stop-after 5
: > sub/s.h5
expect_status 2 "resume onto an existing output" -- "$SHAKER" resume sub/s.checkpoint.h5
expect_err '^error: sub/s.h5: output file exists' "resume output-exists message"
no_progress "resume onto an existing output"
rm sub/s.h5
(cd elsewhere && "$SHAKER" resume ../sub/s.checkpoint.h5 --quiet) && ok || bad "resume from another folder"
[ -f sub/s.h5 ] && [ ! -e elsewhere/s.h5 ] && [ ! -e sub/s.checkpoint.h5 ] && ok || bad "the result beside the checkpoint"

# 5. Checkpoints that were altered are refused, naming the checkpoint (exit 2).
expect_status 1 "checkpoint for the corruption tests" -- "$SHAKER" run "$R/tiny.toml" -o k.h5 --quiet --stop-after 9
cp k.checkpoint.h5 k.orig
# (a) one byte of the state's positions flipped in the file
$PY - <<'PYEOF' && ok || bad "flip a byte of /state/r"
import h5py
with h5py.File("k.checkpoint.h5", "r") as f:
    off = f["/state/r"].id.get_offset()
with open("k.checkpoint.h5", "r+b") as g:
    g.seek(off + 13); b = g.read(1); g.seek(off + 13); g.write(bytes([b[0] ^ 0x10]))
PYEOF
expect_status 2 "corrupted checkpoint" -- "$SHAKER" resume k.checkpoint.h5 --quiet
expect_err '^error: k.checkpoint.h5: checkpoint.checksum: the checkpoint.s contents do not match its checksum' "corrupted checkpoint message"
[ ! -e k.h5 ] && ok || bad "no result from a corrupted checkpoint"
# (b) the stored scene edited (one grain less), checksum left as it was
cp k.orig k.checkpoint.h5
$PY - <<'PYEOF' && ok || bad "edit the stored scene"
import h5py, numpy as np
with h5py.File("k.checkpoint.h5", "r+") as f:
    t = f["/scene"].attrs["toml"]
    t = t.decode() if isinstance(t, bytes) else t
    assert "count = 213" in t
    f["/scene"].attrs["toml"] = np.bytes_(t.replace("count = 213", "count = 212"))
PYEOF
expect_status 2 "edited checkpoint" -- "$SHAKER" resume k.checkpoint.h5 --quiet
expect_err '^error: k.checkpoint.h5: checkpoint.checksum: ' "edited checkpoint message"
# (c) the same edit with the checksum made to fit: the state is checked against the scene
$PY - <<'PYEOF' && ok || bad "refit the checksum"
# The checksum (core/hdf5_file.cpp digest_item): sum mod 2^64 over every item but the checksum of
# FNV-1a 64 over the item's name ("/path" or "/group:attribute") and a NUL, then its native bytes
# as little-endian 64-bit words and the last few bytes one by one.
import h5py, numpy as np
def fnv(name, data):
    h, m = 14695981039346656037, 2**64 - 1
    for b in name.encode() + b"\0":
        h = ((h ^ b) * 1099511628211) & m
    n = len(data) // 8
    for w in np.frombuffer(data[:8 * n], dtype="<u8").tolist():
        h = ((h ^ w) * 1099511628211) & m
    for b in data[8 * n:]:
        h = ((h ^ b) * 1099511628211) & m
    return h
def raw(v):
    return v if isinstance(v, bytes) else v.encode() if isinstance(v, str) else np.asarray(v).tobytes()
total = 0
with h5py.File("k.checkpoint.h5", "r+") as f:
    def visit(name, obj):
        global total
        path = "/" + name
        if isinstance(obj, h5py.Dataset):
            total += fnv(path, np.ascontiguousarray(obj[()]).tobytes())
        for k, v in obj.attrs.items():
            if not (path == "/checkpoint" and k == "checksum"):
                total += fnv(path + ":" + k, raw(v))
    for k, v in f.attrs.items():
        total += fnv("/:" + k, raw(v))
    f.visititems(visit)
    f["/checkpoint"].attrs["checksum"] = np.bytes_("%016x" % (total & (2**64 - 1)))
PYEOF
expect_status 2 "edited checkpoint, checksum refitted" -- "$SHAKER" resume k.checkpoint.h5 --quiet
expect_err '^error: k.checkpoint.h5: grains.count: checkpoint state does not match its scene \(the state holds 213 grains, the stored scene 212\)' "scene-state message"
[ ! -e k.h5 ] && ok || bad "no result from an edited checkpoint"
cp k.orig k.checkpoint.h5
expect_status 0 "the unaltered checkpoint resumes" -- "$SHAKER" resume k.checkpoint.h5 --quiet

# 6. hydro: a signal ends it with exit 1, nothing written and nothing left.
printf '[scene]\nmode = "hydro"\n[hydro]\nboundary_temperature = 100\nmass_above = 2\ngrid_points = 200000\n' > hy.toml
start_bg hydro.err "$SHAKER" run hy.toml -o hy.h5
wait_file hy.lock; sleep 0.5
kill -INT "$bg"
wait_exit "$bg" 10
if [ "$st" -eq 1 ]; then
  ok
  grep -q "interrupted: hydro keeps no checkpoint" hydro.err && ok || bad "hydro interrupt message ($(cat hydro.err))"
  [ ! -e hy.h5 ] && ok || bad "hydro: no result after SIGINT"
elif [ "$st" -eq 0 ]; then
  ok  # the solve had finished before the signal came
else
  bad "SIGINT in hydro: exit $st within 10 s, wanted 1"
fi
leftovers "hydro"
# Two SIGINTs while a Newton solve runs (the first is seen only before the next solve): the second
# exits at once with 130, and the lock file goes with it.
start_bg hydro2.err "$SHAKER" run hy.toml -o hy.h5
wait_file hy.lock; sleep 0.5
kill -INT "$bg"; kill -INT "$bg"
wait_exit "$bg" 10
{ [ "$st" -eq 130 ] || [ "$st" -eq 1 ]; } && ok || bad "two SIGINTs in hydro: exit $st, wanted 130 (or 1)"
[ ! -e hy.h5 ] && ok || bad "hydro: no result after two SIGINTs"
leftovers "hydro, two signals"

finish
