#!/usr/bin/env bash
# The cohort workflow end to end: three phantoms (different seeds) and one broken file, built with
# --cores 2; then the cohort table must list all four (the broken one failed, with its reason), a
# second run must have nothing to do, and changing one case must rebuild that case only.
#   cohort-test.sh RAPID_ANATOMY SNAKEFILE WORKDIR
set -eu
ra=$1; snakefile=$2; work=$3
rm -rf "$work"; mkdir -p "$work/cases"
for seed in 1 2 3; do
  "$ra" phantom --output "$work/cases/phantom$seed" --size 96 --pixel-spacing 4 --slices 24 --spacing 5 \
    --seed $seed >/dev/null 2>&1
done
echo "not an image" > "$work/cases/broken.nii.gz"
run() { snakemake -s "$snakefile" --cores 2 --directory "$work" \
  --config cases="$work/cases" out="$work/out" ra="$ra" "$@"; }
run > "$work/run1.log" 2>&1 || { cat "$work/run1.log"; echo "FAIL: the workflow failed"; exit 1; }
status=0
for seed in 1 2 3; do
  [ -s "$work/out/phantom$seed/scene.glb" ] || { echo "FAIL: no scene for phantom$seed"; status=1; }
done
python3 - "$work/out/cohort.csv" <<'PY' || status=1
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
cases = sorted({r["case"] for r in rows})
print("cohort.csv: %d rows, cases %s" % (len(rows), cases))
assert cases == ["broken", "phantom1", "phantom2", "phantom3"], cases
broken = [r for r in rows if r["case"] == "broken"]
assert len(broken) == 1 and broken[0]["status"] == "failed" and "not a readable image" in broken[0]["reason"], broken
built = [r for r in rows if r["case"] != "broken"]
assert len(built) == 24 and all(r["status"] == "built" for r in built), [r["status"] for r in built]
assert all(30 <= float(r["min_angle"]) and float(r["max_angle"]) <= 120 for r in built)
assert all(r["crossing_pairs"] == "0" and r["vertices_inside"] == "0" for r in built)
PY
grep -q "<table id='cohort'>" "$work/out/cohort.html" || { echo "FAIL: no table in cohort.html"; status=1; }
run -n > "$work/run2.log" 2>&1
grep -q "Nothing to be done" "$work/run2.log" || { cat "$work/run2.log"; echo "FAIL: a second run had work to do"; status=1; }
# A new label map for one case (Snakemake 7 compares content: a bare touch is not a change).
"$ra" phantom --output "$work/cases/phantom2" --size 96 --pixel-spacing 4 --slices 24 --spacing 5 \
  --seed 4 >/dev/null 2>&1
run -n > "$work/run3.log" 2>&1
jobs=$(awk '$1 == "scene" && $2 ~ /^[0-9]+$/ { print $2; exit }' "$work/run3.log")
grep -q "phantom2" "$work/run3.log" || { echo "FAIL: changing phantom2 did not rebuild it"; status=1; }
if grep -Eq "case=(phantom1|phantom3|broken)" "$work/run3.log"; then
  cat "$work/run3.log"; echo "FAIL: changing phantom2 rebuilt other cases"; status=1
fi
[ "$jobs" = "1" ] || { cat "$work/run3.log"; echo "FAIL: expected one scene job, got '$jobs'"; status=1; }
[ $status -eq 0 ] && echo "cohort: 4 cases, nothing to redo, one case rebuilt when changed"
exit $status
