"""A seed anywhere inside the organ works: segments the liver of a CT series from the same point on
its first, middle and last slice (`rapid-anatomy segment`), and checks that each succeeds, that
each liver is large, and that the three agree (pairwise Dice).
  check-seeds.py RAPID_ANATOMY SERIES X Y WORKDIR"""
import json
import os
import subprocess
import sys

import vtk
import rapidanatomy as ra

tool, series, x, y, work = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
os.makedirs(work, exist_ok=True)
reader = ra.vtkRAMedicalImageReader()
reader.SetFileName(series)
reader.UpdateInformation()
reader.Update()
image = reader.GetOutput()
slices = image.GetDimensions()[2]
masks, problems = [], []
for k in (0, slices // 2, slices - 1):
    z = [0.0, 0.0, 0.0]
    image.TransformIndexToPhysicalPoint(0, 0, k, z)
    out = os.path.join(work, "seed-slice-%d.nii.gz" % k)
    run = subprocess.run([tool, "segment", "--ct", series, "--organ", "liver",
                          "--seed=%g,%g,%g" % (x, y, z[2]), "--output", out],
                         capture_output=True, text=True)
    if run.returncode != 0:
        problems.append("slice %d: %s" % (k, run.stderr.strip()))
        continue
    stage = json.loads(run.stdout)
    print("slice %d: %.1f ml" % (k, stage["volume_ml"]))
    if stage["volume_ml"] < 200:
        problems.append("slice %d: only %.1f ml" % (k, stage["volume_ml"]))
    r = ra.vtkRAMedicalImageReader()
    r.SetFileName(out)
    r.Update()
    mask = vtk.vtkImageData()
    mask.DeepCopy(r.GetOutput())
    masks.append((k, mask))


def dice(a, b):
    sa, sb = a.GetPointData().GetScalars(), b.GetPointData().GetScalars()
    both = na = nb = 0
    for i in range(sa.GetNumberOfTuples()):
        x, y = sa.GetTuple1(i) > 0, sb.GetTuple1(i) > 0
        na += x
        nb += y
        both += x and y
    return 2.0 * both / max(na + nb, 1)


for i in range(len(masks)):
    for j in range(i + 1, len(masks)):
        d = dice(masks[i][1], masks[j][1])
        print("Dice slice %d vs %d: %.4f" % (masks[i][0], masks[j][0], d))
        if d < 0.95:
            problems.append("slices %d and %d disagree (Dice %.3f)" % (masks[i][0], masks[j][0], d))
for p in problems:
    print("FAIL: " + p)
sys.exit(1 if problems else 0)
