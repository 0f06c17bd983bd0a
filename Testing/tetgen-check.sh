#!/usr/bin/env bash
# Checks that Debian's tetgen accepts a closed surface for constrained tetrahedralisation with a
# quality bound (tetgen -pq1.4): the mesh is converted to OFF (tetgen reads no binary STL/PLY),
# tetgen must exit 0, report no self-intersection and write a tetrahedral mesh. Several meshes
# are meshed together, as one domain of touching organs.
#   tetgen-check.sh MESH.vtp [MESH.vtp...] WORKDIR
set -eu
work=${!#}; meshes=("${@:1:$#-1}")
rm -rf "$work"; mkdir -p "$work"
/usr/bin/python3 - "$work/surface.off" "${meshes[@]}" <<'PY'
import sys
import vtk
union = vtk.vtkAppendPolyData()
for path in sys.argv[2:]:
    r = vtk.vtkXMLPolyDataReader() if path.endswith(".vtp") else vtk.vtkSTLReader()
    r.SetFileName(path); r.Update()
    part = vtk.vtkPolyData(); part.DeepCopy(r.GetOutput())
    union.AddInputData(part)
union.Update(); m = union.GetOutput()
with open(sys.argv[1], "w") as f:
    f.write("OFF\n%d %d 0\n" % (m.GetNumberOfPoints(), m.GetNumberOfPolys()))
    for i in range(m.GetNumberOfPoints()):
        f.write("%.17g %.17g %.17g\n" % m.GetPoint(i))
    ids = vtk.vtkIdList()
    for c in range(m.GetNumberOfCells()):
        m.GetCellPoints(c, ids)
        f.write("3 %d %d %d\n" % (ids.GetId(0), ids.GetId(1), ids.GetId(2)))
PY
cd "$work"
set +e
tetgen -pq1.4 surface.off > tetgen.log 2>&1; rc=$?
set -e
cat tetgen.log | tail -n 20
[ $rc -eq 0 ] || { echo "FAIL: tetgen exit status $rc"; exit 1; }
if grep -qi "intersect" tetgen.log; then echo "FAIL: tetgen reports intersections"; exit 1; fi
[ -s surface.1.ele ] || { echo "FAIL: no tetrahedra written"; exit 1; }
echo "tetgen accepted $(head -n 1 surface.1.ele | awk '{print $1}') tetrahedra"
