#!/usr/bin/env bash
# End-to-end checks of input refused by the shaker executable (issue 17, classes 4 and 5): scene
# files that are not regular files, hostile TOML, --set values, repeated options, and scenes that
# `check` must refuse because `run` would. Every refusal: exit 2, "error: FILE: KEY" lines.
set -u
: "${SHAKER:?}" "${SRC:?}"
EXPECT_TIMEOUT=60  # a refusal is immediate; a hang would be the bug
. "$SRC/tests/unit/app/testlib.sh"
tiny="$SRC/tests/regression/tiny.toml"

# Class 4: only regular files are scenes (a directory used to run the default scene; a FIFO
# would block).
mkdir adir
expect_status 2 "directory as scene" -- "$SHAKER" check adir
expect_err '^error: adir: not a scene file \(given a directory' "directory message"
expect_status 2 "directory as scene (run)" -- "$SHAKER" run adir -o x.h5 --quiet
[ ! -e x.h5 ] && ok || bad "nothing written for a directory scene"
mkfifo afifo
expect_status 2 "FIFO as scene" -- "$SHAKER" check afifo
expect_err '^error: afifo: not a scene file \(given a FIFO' "FIFO message"
expect_status 2 "device as scene" -- "$SHAKER" check /dev/null
expect_err '^error: /dev/null: not a scene file \(given a device' "device message"

# Bounded before parsing: a 50 000-level dotted header (crashed inside toml++) and a huge file.
/usr/bin/python3 -c "print('[' + '.'.join(['a'] * 50000) + ']')" > deep.toml
expect_status 2 "deep header" -- "$SHAKER" check deep.toml
expect_err '^error: deep.toml: tables, keys or arrays nested too deep' "deep header message"
/usr/bin/python3 -c "
import sys
sys.stdout.write('[grains]\n' + ''.join('k%d = %d\n' % (i, i) for i in range(600000)))" > huge.toml
expect_status 2 "huge scene" -- "$SHAKER" check huge.toml
expect_err '^error: huge.toml: scene too large' "huge scene message"
# A screenful of errors, then a count.
/usr/bin/python3 -c "
print('[grains]')
for i in range(5000): print('k%d = %d' % (i, i))" > keys.toml
expect_status 2 "many unknown keys" -- "$SHAKER" check keys.toml
[ "$(wc -l < err.txt)" -eq 21 ] && ok || bad "20 errors and a count (got $(wc -l < err.txt) lines)"
expect_err '^error: keys.toml: 4980 more problems not shown' "count of the rest"

# --set: one TOML value; a line break used to drop the rest silently.
expect_status 2 "newline in --set" -- "$SHAKER" check "$tiny" --set $'grains.count=200\nbox.width=4'
expect_err '^error: --set: grains.count: must be one TOML value on one line' "newline message"
expect_status 2 "trailing text in --set" -- "$SHAKER" check "$tiny" --set 'grains.count=200 300'
expect_err '^error: --set: grains.count: not one TOML value' "trailing text message"
expect_status 2 "same key twice" -- "$SHAKER" check "$tiny" --set grains.count=200 --set grains.count=300
expect_err '^error: --set: grains.count: set twice' "same key message"
expect_status 0 "bare word" -- "$SHAKER" check "$tiny" --set scene.mode=dsmc

# check refuses what run would: the initial lattice above the lid was found by run only
# ("initial layer reaches the lid", no file or key).
expect_status 2 "lattice above the lid (check)" -- "$SHAKER" check "$tiny" --set box.height=40 --set grains.count=2000 --set scene.mode=hybrid --set hybrid.band=manual --set hybrid.band_bottom=14 --set hybrid.band_top=20
expect_err '^error: --set: grains.count: the initial lattice does not fit below the lid .*allowed at most 1568 grains' "lattice message"
expect_status 2 "lattice above the lid (run)" -- "$SHAKER" run "$tiny" -o lat.h5 --quiet --set box.height=40 --set grains.count=2000 --set scene.mode=hybrid --set hybrid.band_bottom=14 --set hybrid.band_top=20
[ ! -e lat.h5 ] && [ ! -e lat.checkpoint.h5 ] && ok || bad "nothing written for a refused lattice"
expect_status 2 "MD cell grid too large" -- "$SHAKER" check "$tiny" --set box.width=70000 --set grains.count=10 --set sampling.lateral_column_width=1000
expect_err '^error: --set: box.width: too large for the MD.s cell grid' "cell grid message"
expect_status 2 "DSMC cells too many" -- "$SHAKER" check "$tiny" --set scene.mode=dsmc --set dsmc.cell_width=1e-3
expect_err '^error: --set: dsmc.cell_height: too many DSMC collision cells' "DSMC cells message"
expect_status 2 "blocks too many" -- "$SHAKER" check "$tiny" --set run.sample_cycles=100000000 --set run.block_cycles=1
expect_err 'the profiles would not fit in memory' "profile memory message"
expect_status 2 "schedule too long" -- "$SHAKER" check "$tiny" --set run.sample_cycles=100000000 --set run.transient_cycles=100000000 --set run.block_cycles=1000000
expect_err '^error: --set: run.transient_cycles: the run.s schedule and energy series would not fit in memory' "schedule memory message"

# Class 5: limits stated, sources named, no false second error.
expect_status 2 "frequency above its limit" -- "$SHAKER" check "$tiny" --set plate.frequency=2e7
expect_err '^error: --set: plate.frequency: out of range \(given 20000000.0, allowed 0 < value <= 1e7 \(Hz\)\)$' "frequency limit"
expect_status 2 "seed 2^63" -- "$SHAKER" check "$tiny" --set scene.seed=9223372036854775808
expect_err '^error: --set: scene.seed: out of range' "2^63 out of range"
expect_status 2 "cross-key error from --set" -- "$SHAKER" check "$tiny" --set box.height=7
expect_err '^error: --set: plate.amplitude: the plate reaches the lid .*from --set: box.height' "cross-key source"
expect_status 2 "refused value, no second error" -- "$SHAKER" check "$tiny" --set box.height=-3 --set grains.count=100000
[ "$(wc -l < err.txt)" -eq 1 ] && ok || bad "one error for one refused value (got $(wc -l < err.txt))"
expect_status 2 "two -o" -- "$SHAKER" run "$tiny" -o a.h5 -o b.h5 --quiet
expect_err '^error: command line: -o: given twice' "two -o message"
expect_status 2 "two --force" -- "$SHAKER" run "$tiny" --force --force --quiet
expect_err '^error: command line: --force: given twice' "two --force message"
expect_status 2 "-o followed by an option" -- "$SHAKER" run "$tiny" -o --force --quiet
expect_err '^error: command line: -o: needs a file path \(given "--force", an option' "-o option message"
[ ! -e ./--force ] && ok || bad "no file named --force"
mkdir -p outdir
expect_status 2 "-o a folder" -- "$SHAKER" run "$tiny" -o outdir/ --quiet
expect_err '^error: outdir/: output path is a directory' "-o folder message"
[ -z "$(ls outdir)" ] && ok || bad "nothing written into the folder"

finish
