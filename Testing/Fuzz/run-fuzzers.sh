#!/usr/bin/env bash
# Runs every fuzz target of BUILD for SECONDS each, seeded from DATA (../shared/data) and the
# hostile inputs, and prints a line per target: executions, and the crashing inputs it found
# (saved under BUILD/fuzz-finds/; each one belongs in Testing/Fuzz/regressions/TARGET/ with its fix).
#   run-fuzzers.sh BUILD SECONDS DATA
set -u
build=$1; seconds=$2; data=$3
here=$(cd "$(dirname "$0")" && pwd)
corpus=$build/fuzz-corpus; finds=$build/fuzz-finds
mkdir -p "$finds"
seed() { # target, prefix byte (octal, or empty), file, bytes to keep
  local dir=$corpus/$1; mkdir -p "$dir"
  [ -f "$3" ] || return 0
  { [ -n "$2" ] && printf "\\$2"; head -c "$4" "$3"; } > "$dir/$(basename "$3").$2seed"
}
rm -rf "$corpus"; mkdir -p "$corpus"
python3 "$here/../make-hostile-inputs.py" "$corpus/hostile" >/dev/null
for f in "$corpus"/hostile/*.nii; do seed ImageReader 000 "$f" 65536; done
for f in "$corpus"/hostile/*.nii.gz; do seed ImageReader 001 "$f" 65536; done
for f in "$corpus"/hostile/*.nrrd; do seed ImageReader 002 "$f" 65536; done
seed ImageReader 001 "$data/totalseg-abdomen-3mm-small/labels.nii.gz" 65536
seed ImageReader 003 "$corpus/hostile/huge-spacing.mhd" 65536
seed DicomSeries "" "$(ls -d "$data"/totalseg-abdomen-dicom/series/* 2>/dev/null | head -n 1)" 600000
seed RTStruct "" "$data/dicompyler-breast-rtss/rtss.dcm" 200000
seed RTStruct "" "$data/rtstruct-pancreas-ct-cb-001/rtstruct.dcm" 200000
mkdir -p "$corpus/LabelMapToContours" "$corpus/ContoursToSurface"
printf "target | seconds | executions | finds\n---|---|---|---\n"
for target in ImageReader DicomSeries RTStruct LabelMapToContours ContoursToSurface; do
  log=$build/fuzz-$target.log
  ASAN_OPTIONS=detect_leaks=0 "$build/bin/fuzz-$target" "$corpus/$target" -max_total_time="$seconds" \
    -max_len=600000 -rss_limit_mb=2048 -timeout=20 -artifact_prefix="$finds/$target-" \
    -print_final_stats=1 > "$log" 2>&1
  runs=$(grep -o "stat::number_of_executed_units: *[0-9]*" "$log" | grep -o "[0-9]*$" | tail -n 1)
  found=$(ls "$finds" | grep -c "^$target-")
  printf "%s | %s | %s | %s\n" "$target" "$seconds" "${runs:-?}" "$found"
done
ls "$finds" | sed 's/^/find: /'
