#!/usr/bin/env bash
# Every command-line message of the shaker executable, word for word where it is fixed: argument
# errors (exit 2, one line naming the argument and what is allowed), --stop-after (exit 1, the
# checkpoint and how to continue it) and the default output name (the scene's name with .h5, in
# the working directory).
set -u
: "${SHAKER:?}" "${SRC:?}"
. "$SRC/tests/unit/app/testlib.sh"
# expect CODE STDERR-LINE -- command...: the exit status and the whole of stderr, one line (blank
# lines aside: an interrupted --quiet run ends the progress line it did not draw).
expect() {
  local want=$1 line=$2; shift 3
  "$@" >out.txt 2>err.txt; local got=$?
  if [ "$got" -ne "$want" ]; then echo "FAIL: $*: exit $got, wanted $want"; fails=$((fails + 1)); return; fi
  if [ "$(grep -v '^$' err.txt)" != "$line" ]; then
    echo "FAIL: $*: stderr"; sed 's/^/    got:  /' err.txt; echo "    want: $line"; fails=$((fails + 1)); return
  fi
  passes=$((passes + 1))
}
cl="error: command line"
expect 2 "" -- "$SHAKER"
grep -q "^usage:" out.txt || { echo "FAIL: no arguments: no usage on stdout"; fails=$((fails + 1)); }
expect 2 "$cl: zzz: unknown command (allowed: run, check, resume)" -- "$SHAKER" zzz
expect 2 "$cl: run: needs an input file (see shaker run --help)" -- "$SHAKER" run
expect 2 "$cl: resume: needs an input file (see shaker resume --help)" -- "$SHAKER" resume
expect 2 "$cl: b.toml: unexpected argument (one input file is allowed)" -- "$SHAKER" run a.toml b.toml
expect 2 "$cl: --bogus: unknown option (see shaker check --help)" -- "$SHAKER" check a.toml --bogus
expect 2 "$cl: -o: needs a value" -- "$SHAKER" run a.toml -o
expect 2 "$cl: --set: needs a value" -- "$SHAKER" check a.toml --set
expect 2 "error: --set: grains: must be KEY=VALUE (given \"grains\", e.g. grains.restitution=0.85)" -- "$SHAKER" run a.toml --set=grains
expect 2 "$cl: --stop-after: needs a value" -- "$SHAKER" run a.toml --stop-after
expect 2 "$cl: --stop-after: must be a whole number >= 0 (given \"x\")" -- "$SHAKER" run a.toml --stop-after x
expect 2 "$cl: --stop-after: must be a whole number >= 0 (given \"-1\")" -- "$SHAKER" run a.toml --stop-after -1
expect 2 "$cl: --stop-after: must be a whole number >= 0 (given \"3x\")" -- "$SHAKER" run a.toml --stop-after 3x
expect 2 "$cl: check: check takes only SCENE.toml and --set" -- "$SHAKER" check a.toml -o y.h5
expect 2 "$cl: check: check takes only SCENE.toml and --set" -- "$SHAKER" check a.toml --force
expect 2 "$cl: check: check takes only SCENE.toml and --set" -- "$SHAKER" check a.toml --stop-after 1
expect 2 "$cl: --set: resume continues the scene as it was" -- "$SHAKER" resume a.h5 --set grains.count=3
for c in run check resume; do
  expect 0 "" -- "$SHAKER" $c --help
  grep -q "^usage: shaker $c " out.txt || { echo "FAIL: $c --help: no usage line"; fails=$((fails + 1)); }
done

# The default output name: the scene's file name with .h5, in the working directory; --stop-after
# stops as an interruption would (exit 1, a checkpoint, the line saying how to continue).
mkdir scenes
cp "$SRC/tests/regression/tiny.toml" scenes/mybed.toml
expect 1 "interrupted: checkpoint written to mybed.checkpoint.h5; continue with: shaker resume mybed.checkpoint.h5" \
  -- "$SHAKER" run scenes/mybed.toml --quiet --stop-after 3
[ -f mybed.checkpoint.h5 ] && [ ! -e mybed.h5 ] && [ ! -e scenes/mybed.h5 ] || { echo "FAIL: stop-after files: $(ls -R)"; fails=$((fails + 1)); }
expect 0 "" -- "$SHAKER" resume mybed.checkpoint.h5 --quiet
[ -f mybed.h5 ] && [ ! -e mybed.checkpoint.h5 ] || { echo "FAIL: resume files: $(ls -R)"; fails=$((fails + 1)); }
expect 2 "error: mybed.h5: output file exists (use --force to overwrite it)" -- "$SHAKER" run scenes/mybed.toml --quiet
expect 0 "" -- "$SHAKER" run scenes/mybed.toml --quiet --force --output=other.h5
[ -f other.h5 ] || { echo "FAIL: --output= not used"; fails=$((fails + 1)); }

finish
