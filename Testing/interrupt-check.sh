#!/usr/bin/env bash
# Interrupts a running command with SIGTERM after SECONDS and checks what it leaves in FOLDER:
# exit status 143, an "interrupted" line on stderr, and no temporary (.partial-) file anywhere.
#   interrupt-check.sh SECONDS FOLDER -- COMMAND ARGS...
set -u
seconds=$1; folder=$2; shift 3
rm -rf "$folder"
err=$(mktemp); trap 'rm -f "$err"' EXIT
"$@" >/dev/null 2>"$err" &
pid=$!
sleep "$seconds"
kill -TERM "$pid"
wait "$pid"; rc=$?
echo "--- exit status $rc; stderr:"; cat "$err"
status=0
[ $rc -eq 143 ] || { echo "FAIL: expected exit status 143 (finished before the signal?)"; status=1; }
grep -q "^rapid-anatomy: interrupted" "$err" || { echo "FAIL: no 'interrupted' line"; status=1; }
left=$(find "$folder" -name '.*.partial-*' 2>/dev/null)
[ -z "$left" ] || { echo "FAIL: temporary files left: $left"; status=1; }
echo "files left: $(find "$folder" -type f 2>/dev/null | wc -l) (complete ones)"
exit $status
