#!/usr/bin/env bash
# Makes the bad inputs of the CLI tests in folder $1 from the real data in $2.
set -eu
out=$1; data=$2
rm -rf "$out"; mkdir -p "$out/empty-folder" "$out/one-slice" "$out/results"
echo "not an image" > "$out/text.nii.gz"
head -c 700000 "$data/totalseg-abdomen-3mm/ct.nii.gz" > "$out/truncated.nii.gz"
ln -s "$(ls -d "$data"/totalseg-abdomen-dicom/series/* | head -n 1)" "$out/one-slice/slice"
# 8 x 8 x 4 voxels of zeros: an empty label map, and the same voxels with broken spacing.
head -c 256 /dev/zero > "$out/zeros.raw"
for case in "empty:1 1 1" "zero-spacing:1 0 1" "negative-spacing:1 1 -3"; do
  name=${case%%:*}; spacing=${case#*:}
  printf 'ObjectType = Image\nNDims = 3\nDimSize = 8 8 4\nElementSpacing = %s\nElementType = MET_UCHAR\nElementDataFile = zeros.raw\n' \
    "$spacing" > "$out/$name.mhd"
done
