#!/bin/sh
# Opens a `rapid-anatomy report` page in headless Chromium (Debian's) and checks what a reader
# sees: the stage table's rows and how many embedded images the browser decoded.
#   chromium-check.sh CHROMIUM REPORT.html ROWS IMAGES
set -u
browser=$1; page=$2; rows=$3; images=$4
dom=$("$browser" --headless --no-sandbox --disable-gpu --virtual-time-budget=5000 \
  --dump-dom "file://$(realpath "$page")" 2>/dev/null) || { echo "FAIL: $browser could not load $page"; exit 1; }
got_rows=$(printf '%s' "$dom" | grep -o '<tr><td>' | wc -l)
got_images=$(printf '%s' "$dom" | sed -n 's/.*data-images-decoded="\([0-9]*\)".*/\1/p' | head -n 1)
echo "$page in $browser: $got_rows table rows, ${got_images:-no} images decoded"
[ "$got_rows" -eq "$rows" ] || { echo "FAIL: expected $rows rows"; exit 1; }
[ "${got_images:-0}" -eq "$images" ] || { echo "FAIL: expected $images decoded images"; exit 1; }
