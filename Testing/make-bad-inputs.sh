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
# Contours as legacy VTK polydata: a self-crossing figure of eight above a square, a single
# slice, and open polylines (closed with a warning).
polydata() { # name, points (x y z per line), lines (count then ids per line)
  local name=$1 points=$2 lines=$3
  {
    echo "# vtk DataFile Version 3.0"; echo "$name"; echo "ASCII"; echo "DATASET POLYDATA"
    echo "POINTS $(echo "$points" | grep -c .) double"; echo "$points"
    local n; n=$(echo "$lines" | grep -c .); local size; size=$(echo "$lines" | wc -w)
    echo "LINES $n $size"; echo "$lines"
  } > "$out/$name.vtk"
}
polydata figure8 "$(printf '%s\n' '-10 -10 0' '10 -10 0' '10 10 0' '-10 10 0' '-10 -5 3' '10 5 3' '10 -5 3' '-10 5 3')" \
  "$(printf '%s\n' '5 0 1 2 3 0' '5 4 5 6 7 4')"
polydata single "$(printf '%s\n' '-10 -10 0' '10 -10 0' '10 10 0' '-10 10 0')" "5 0 1 2 3 0"
polydata open "$(printf '%s\n' '-10 -10 0' '10 -10 0' '10 10 0' '-10 10 0' '-10 -10 3' '10 -10 3' '10 10 3' '-10 10 3' '0 0 3' '1 1 3')" \
  "$(printf '%s\n' '4 0 1 2 3' '4 4 5 6 7' '2 8 9')"
# Meshes as legacy VTK polydata: an open square of two triangles, and three triangles on one
# edge (non-manifold).
mesh() { # name, points (x y z per line), triangles (ids per line)
  local name=$1 points=$2 tris=$3
  {
    echo "# vtk DataFile Version 3.0"; echo "$name"; echo "ASCII"; echo "DATASET POLYDATA"
    echo "POINTS $(echo "$points" | grep -c .) double"; echo "$points"
    local n; n=$(echo "$tris" | grep -c .)
    echo "POLYGONS $n $((4 * n))"; echo "$tris" | sed 's/^/3 /'
  } > "$out/$name.vtk"
}
mesh open-mesh "$(printf '%s\n' '0 0 0' '10 0 0' '10 10 0' '0 10 0')" "$(printf '%s\n' '0 1 2' '0 2 3')"
mesh nonmanifold-mesh "$(printf '%s\n' '0 0 0' '10 0 0' '0 10 0' '0 -10 0' '0 0 10')" \
  "$(printf '%s\n' '0 1 2' '0 1 3' '0 1 4')"
# Hostile image files (NaN and absurd spacings, headers claiming more voxels than the file holds,
# a missing data file, garbage compressed data, an unknown voxel type, random bytes).
python3 "$(dirname "$0")/make-hostile-inputs.py" "$out/hostile"
