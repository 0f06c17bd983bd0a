#!/usr/bin/env bash
# Runs one rapid-anatomy command and checks its outcome, for CTest.
#   cli-test.sh [--fail | --exit N] [--stderr REGEX] [--stdout REGEX] [--json PY_EXPR]
#               [--absent PATH]... [--present PATH]... -- COMMAND ARGS...
# --fail: the command must exit non-zero with a one-line "rapid-anatomy: error:" message.
# --exit N: the command must exit with status N (a partial result, say).
# --json: a Python expression over d (stdout parsed as JSON) that must be true.
# --absent: after the run, PATH must not exist, nor any temporary file beside it.
set -u
fail=0; expect=0; stderr_re=""; stdout_re=""; json=""; absent=(); present=()
while [ $# -gt 0 ]; do
  case "$1" in
    --fail) fail=1; shift ;;
    --exit) expect="$2"; shift 2 ;;
    --stderr) stderr_re="$2"; shift 2 ;;
    --stdout) stdout_re="$2"; shift 2 ;;
    --json) json="$2"; shift 2 ;;
    --absent) absent+=("$2"); shift 2 ;;
    --present) present+=("$2"); shift 2 ;;
    --) shift; break ;;
    *) echo "cli-test.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
out=$(mktemp); err=$(mktemp); trap 'rm -f "$out" "$err"' EXIT
for p in "${absent[@]}"; do rm -rf "$p"; done
"$@" >"$out" 2>"$err"; rc=$?
echo "--- exit status $rc; stderr:"; cat "$err"; echo "--- stdout (head):"; head -n 40 "$out"
status=0
if [ $fail = 1 ]; then
  [ $rc -ne 0 ] || { echo "FAIL: expected a non-zero exit status"; status=1; }
  grep -q "^rapid-anatomy: error: " "$err" || { echo "FAIL: no 'rapid-anatomy: error:' line"; status=1; }
  [ "$(grep -c "error" "$err")" -le 1 ] || { echo "FAIL: more than one error line"; status=1; }
else
  [ $rc -eq "$expect" ] || { echo "FAIL: expected exit status $expect"; status=1; }
fi
if [ -n "$stderr_re" ] && ! grep -Eq "$stderr_re" "$err"; then echo "FAIL: stderr lacks /$stderr_re/"; status=1; fi
if [ -n "$stdout_re" ] && ! grep -Eq "$stdout_re" "$out"; then echo "FAIL: stdout lacks /$stdout_re/"; status=1; fi
if [ -n "$json" ]; then
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if ($json) else 1)" "$out" \
    || { echo "FAIL: JSON check failed: $json"; status=1; }
fi
for p in "${absent[@]}"; do
  [ ! -e "$p" ] || { echo "FAIL: $p was written"; status=1; }
  dir=$(dirname "$p"); base=$(basename "$p"); stem=${base%%.*}
  if [ -d "$dir" ] && ls -a "$dir" | grep -q "^\.$stem\.partial-"; then echo "FAIL: temporary file left in $dir"; status=1; fi
done
for p in "${present[@]}"; do [ -s "$p" ] || { echo "FAIL: $p missing or empty"; status=1; }; done
exit $status
