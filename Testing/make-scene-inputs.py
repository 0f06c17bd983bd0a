"""Makes the scene tests' awkward label maps from the phantom's (argument 1) in folder argument 2:
- specks.nii.gz: the phantom with a speck of spleen (2 voxels) far from the spleen, which the
  scene drops as an island, and one voxel of a new label 20, too small to build;
- empty.nii.gz: the same grid with no organ at all;
- bad-names.json: a names table whose keys are not label values;
- sheet.nii.gz: a ball (label 1) cut by a slanted sheet one voxel thick (label 2), on a grid of
  its own (40 x 40 x 24, 1 x 1 x 1.5 mm): an organ thinner than the other's edges."""
import json
import os
import sys

import vtk
import rapidanatomy as ra

labels_path, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
reader = ra.vtkRAMedicalImageReader()
reader.SetFileName(labels_path)
reader.Update()
image = vtk.vtkImageData()
image.DeepCopy(reader.GetOutput())
nx, ny, nz = image.GetDimensions()
scalars = image.GetPointData().GetScalars()


def put(i, j, k, value):
    index = i + nx * (j + ny * k)
    assert scalars.GetTuple1(index) == 0, "the speck must land in the background"
    scalars.SetTuple1(index, value)


# Corners of the field of view lie in air, far from every organ.
put(2, 2, nz // 2, 5)
put(3, 2, nz // 2, 5)
put(nx - 3, 2, nz // 2, 20)
writer = ra.vtkRAMedicalImageWriter()
writer.SetFileName(os.path.join(out, "specks.nii.gz"))
writer.SetInputData(image)
writer.Write()
for i in range(scalars.GetNumberOfTuples()):
    scalars.SetTuple1(i, 0)
writer.SetFileName(os.path.join(out, "empty.nii.gz"))
writer.Write()
with open(os.path.join(out, "bad-names.json"), "w") as f:
    json.dump({"one": "liver"}, f)

sheet = vtk.vtkImageData()
sheet.SetDimensions(40, 40, 24)
sheet.SetSpacing(1.0, 1.0, 1.5)
sheet.AllocateScalars(vtk.VTK_UNSIGNED_CHAR, 1)
values = sheet.GetPointData().GetScalars()
values.SetName("Labels")
for k in range(24):
    for j in range(40):
        for i in range(40):
            x, y, z = i - 20.0, j - 20.0, 1.5 * k - 18.0
            inside = x * x + y * y + z * z < 12.0**2
            values.SetTuple1(i + 40 * (j + 40 * k), (2 if abs(x + 0.3 * y) < 0.6 else 1) if inside else 0)
writer.SetFileName(os.path.join(out, "sheet.nii.gz"))
writer.SetInputData(sheet)
writer.Write()
