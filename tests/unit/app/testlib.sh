# Shared by the end-to-end scripts of tests/unit/app: a scratch folder (removed at exit, after the
# script's own cleanup hook if it sets CLEANUP), the pass/fail count and the two expectations.
# Sourced, not run; the script sets -u and checks SHAKER and SRC itself.
PY=/usr/bin/python3
work=$(mktemp -d)
CLEANUP=${CLEANUP:-:}
trap 'eval "$CLEANUP"; rm -rf "$work"' EXIT
cd "$work" || exit 1
fails=0; passes=0
ok() { passes=$((passes + 1)); }
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }
expect_status() {  # expect_status CODE DESCRIPTION -- command...   (within EXPECT_TIMEOUT s if set)
  local want=$1 what=$2; shift 3
  if [ -n "${EXPECT_TIMEOUT:-}" ]; then timeout "$EXPECT_TIMEOUT" "$@" >out.txt 2>err.txt; else "$@" >out.txt 2>err.txt; fi
  local got=$?
  if [ "$got" -eq "$want" ]; then ok; else bad "$what: exit $got, wanted $want"; sed 's/^/    /' err.txt | head -5; fi
}
expect_err() {  # expect_err PATTERN DESCRIPTION
  if grep -qE -- "$1" err.txt; then ok; else bad "$2: stderr lacks /$1/"; sed 's/^/    /' err.txt | head -5; fi
}
# The closing line ctest's log shows, and the script's status.
finish() {
  echo "$passes passed, $fails failed"
  [ "$fails" -eq 0 ]
}
