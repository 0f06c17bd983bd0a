"""Checks a folder written by `rapid-anatomy scene` against the scene's promises, measuring anew
rather than trusting report.json:
- every organ built is watertight, manifold, free of self-intersections (CGAL), with every angle
  in [30, 120] degrees and its volume within 1% of its reconstruction (or, with the label map,
  between that and its label's: closing the cracks moves a surface only toward its label);
- with the label map: Dice >= 0.97 against its label for organs over 20 ml (or within 0.01 of
  what its model built alone reaches, where that is less);
- for every pair of organs whose boxes meet: no two triangles cross (CGAL, on the union of the
  two closed surfaces) and no vertex of one lies inside the other (vtkSelectEnclosedPoints);
- with the label map, where two labels touch: at the centre of every voxel face they share, the
  crack between the two surfaces (the sum of the point's signed distances to them) is at most
  half a voxel, on all but CRACKS_ALLOWED of those points;
- scene.glb names one node per organ built; report.html has the contacts and every organ.
  check-scene.py SCENE_DIR [--labels LABELS] [--failures N] [--rtstruct]
Prints the figures as JSON; exit status 1 on any violation."""
import argparse
import json
import os
import struct
import sys

import numpy
import vtk
from vtk.util import numpy_support
import rapidanatomy as ra

# Where two labels touch, the share of their shared voxel faces that may keep a crack wider than
# half a voxel: the separation leaves alone what the models built alone lost (a rib's edge
# thinner than a voxel), which is the rare point.
CRACKS_ALLOWED = 0.02


def read(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    out = vtk.vtkPolyData()
    out.DeepCopy(r.GetOutput())
    return out


def quality(mesh):
    q = ra.vtkRAMeshQuality()
    q.SetInputData(mesh)
    q.Update()
    return q


def to_image_frame(mesh, image):
    """The mesh in the image's axis-aligned frame (index * spacing + origin)."""
    o = image.GetOrigin()
    d = image.GetDirectionMatrix()
    m = vtk.vtkMatrix4x4()
    for r in range(3):
        for c in range(3):
            m.SetElement(r, c, d.GetElement(c, r))
    t = vtk.vtkTransform()
    t.Translate(o)
    t.Concatenate(m)
    t.Translate(-o[0], -o[1], -o[2])
    f = vtk.vtkTransformPolyDataFilter()
    f.SetInputData(mesh)
    f.SetTransform(t)
    f.Update()
    return f.GetOutput()


def dice(mesh, labels, value):
    stencil = vtk.vtkPolyDataToImageStencil()
    stencil.SetInputData(to_image_frame(mesh, labels))
    stencil.SetOutputOrigin(labels.GetOrigin())
    stencil.SetOutputSpacing(labels.GetSpacing())
    stencil.SetOutputWholeExtent(labels.GetExtent())
    image = vtk.vtkImageStencilToImage()
    image.SetInputConnection(stencil.GetOutputPort())
    image.SetInsideValue(1)
    image.SetOutsideValue(0)
    image.SetOutputScalarTypeToUnsignedChar()
    image.Update()
    inside = image.GetOutput().GetPointData().GetScalars()
    truth = labels.GetPointData().GetScalars()
    both = a = b = 0
    for i in range(truth.GetNumberOfTuples()):
        x = inside.GetTuple1(i) > 0
        y = int(truth.GetTuple1(i)) == value
        a += x
        b += y
        both += x and y
    return 2.0 * both / max(a + b, 1)


def crossing_pairs(a, b):
    union = vtk.vtkAppendPolyData()
    union.AddInputData(a)
    union.AddInputData(b)
    union.Update()
    return quality(union.GetOutput()).GetSelfIntersections()


def vertices_inside(a, b):
    """Vertices of a inside closed surface b."""
    box = b.GetBounds()
    candidates = vtk.vtkPoints()
    for i in range(a.GetNumberOfPoints()):
        p = a.GetPoint(i)
        if all(box[2 * k] <= p[k] <= box[2 * k + 1] for k in range(3)):
            candidates.InsertNextPoint(p)
    if candidates.GetNumberOfPoints() == 0:
        return 0
    points = vtk.vtkPolyData()
    points.SetPoints(candidates)
    select = vtk.vtkSelectEnclosedPoints()
    select.SetInputData(points)
    select.SetSurfaceData(b)
    select.SetTolerance(1e-6)
    select.Update()
    return sum(select.IsInside(i) for i in range(candidates.GetNumberOfPoints()))


def label_array(labels):
    """The label map as a numpy array indexed [i, j, k]."""
    nx, ny, nz = labels.GetDimensions()
    values = numpy_support.vtk_to_numpy(labels.GetPointData().GetScalars())
    return values.reshape(nz, ny, nx).transpose(2, 1, 0)


def shared_faces(labels):
    """{(a, b): centres of the voxel faces labels a < b share}, in the image's frame."""
    grid = label_array(labels)
    spacing = numpy.array(labels.GetSpacing())
    origin = numpy.array(labels.GetOrigin())
    faces = {}
    for axis in range(3):
        n = grid.shape[axis]
        lower = numpy.take(grid, range(0, n - 1), axis=axis)
        upper = numpy.take(grid, range(1, n), axis=axis)
        where = numpy.argwhere((lower != upper) & (lower > 0) & (upper > 0))
        a, b = lower[tuple(where.T)], upper[tuple(where.T)]
        centres = origin + (where + 0.5 * numpy.eye(3)[axis]) * spacing
        for la, lb, c in zip(a, b, centres):
            faces.setdefault((int(min(la, lb)), int(max(la, lb))), []).append(c)
    return faces


def cracks(mesh_a, mesh_b, points):
    """The crack between two closed surfaces through each point: the sum of its signed
    distances to them, 0 where they touch or overlap."""
    da, db = vtk.vtkImplicitPolyDataDistance(), vtk.vtkImplicitPolyDataDistance()
    da.SetInput(mesh_a)
    db.SetInput(mesh_b)
    return [max(0.0, da.EvaluateFunction(p) + db.EvaluateFunction(p)) for p in points]


def label_volume(labels, value):
    spacing = labels.GetSpacing()
    return float((label_array(labels) == value).sum()) * spacing[0] * spacing[1] * spacing[2] / 1000.0


def glb_nodes(path):
    with open(path, "rb") as f:
        data = f.read()
    length, kind = struct.unpack_from("<II", data, 12)
    assert kind == 0x4E4F534A, "first chunk is not JSON"
    doc = json.loads(data[20 : 20 + length])
    return doc["nodes"]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("scene")
    parser.add_argument("--labels")
    parser.add_argument("--failures", type=int, default=0)
    parser.add_argument("--rtstruct", action="store_true", help="overlaps are reported, not removed")
    args = parser.parse_args()
    report = json.load(open(os.path.join(args.scene, "report.json")))
    problems = []
    labels = None
    if args.labels:
        reader = ra.vtkRAMedicalImageReader()
        reader.SetFileName(args.labels)
        reader.Update()
        labels = reader.GetOutput()
    built = [o for o in report["organs"] if o["status"] == "built"]
    if len(report["failures"]) != args.failures:
        problems.append("%d failures, expected %d" % (len(report["failures"]), args.failures))
    figures = {"organs": {}, "pairs": []}
    meshes = {}
    for organ in built:
        mesh = read(os.path.join(args.scene, organ["folder"], "model.vtp"))
        meshes[organ["name"]] = mesh
        q = quality(mesh)
        stages = {s["name"]: s for s in organ["stages"]}
        volume = q.GetVolume() / 1000.0
        ratio = volume / stages["reconstruction"]["volume_ml"]
        row = {
            "faces": q.GetNumberOfTriangles(),
            "angles": [round(q.GetMinimumAngle(), 2), round(q.GetMaximumAngle(), 2)],
            "self_intersections": q.GetSelfIntersections(),
            "volume_ml": round(volume, 3),
            "volume_ratio": round(ratio, 4),
        }
        name = organ["name"]
        if not (q.GetWatertight() and q.GetNonManifoldEdges() == 0 and q.GetConsistentlyOriented()):
            problems.append(name + ": not watertight, manifold and oriented")
        if q.GetSelfIntersections() != 0:
            problems.append(name + ": %d self-intersections" % q.GetSelfIntersections())
        if q.GetMinimumAngle() < 30 or q.GetMaximumAngle() > 120:
            problems.append(name + ": angles %s" % row["angles"])
        towards_label = False
        if labels is not None:
            reconstruction = stages["reconstruction"]["volume_ml"]
            row["label_volume_ml"] = round(label_volume(labels, organ["label"]), 3)
            low, high = sorted((reconstruction, row["label_volume_ml"]))
            towards_label = low <= volume <= high
        if abs(ratio - 1) > 0.01 and not towards_label:
            problems.append(name + ": volume %.2f%% off its reconstruction" % (100 * (ratio - 1)))
        if labels is not None and volume > 20:
            # 0.97, or what the organ's model built alone reaches where that is less (a thin
            # bone at thick slices, a thin vessel): the contacts may cost it at most 0.01.
            built_alone = dice(read(os.path.join(args.scene, organ["folder"], "surface_remeshed.vtp")),
                               labels, organ["label"])
            row["dice"] = round(dice(mesh, labels, organ["label"]), 4)
            row["dice_built_alone"] = round(built_alone, 4)
            if row["dice"] < min(0.97, built_alone - 0.01):
                problems.append(name + ": Dice %.4f against its label" % row["dice"])
        figures["organs"][name] = row
    names = sorted(meshes)
    for i, a in enumerate(names):
        for b in names[i + 1 :]:
            ba, bb = meshes[a].GetBounds(), meshes[b].GetBounds()
            if any(ba[2 * k] > bb[2 * k + 1] or bb[2 * k] > ba[2 * k + 1] for k in range(3)):
                continue
            pair = {
                "organs": [a, b],
                "crossing_pairs": crossing_pairs(meshes[a], meshes[b]),
                "vertices_inside": vertices_inside(meshes[a], meshes[b])
                + vertices_inside(meshes[b], meshes[a]),
            }
            figures["pairs"].append(pair)
            if not args.rtstruct and (pair["crossing_pairs"] != 0 or pair["vertices_inside"] != 0):
                problems.append("%s and %s: %d crossing pairs, %d vertices inside" % (
                    a, b, pair["crossing_pairs"], pair["vertices_inside"]))
    if labels is not None and not args.rtstruct:
        by_label = {o["label"]: o["name"] for o in built}
        in_frame = {name: to_image_frame(mesh, labels) for name, mesh in meshes.items()}
        half_voxel = 0.5 * max(labels.GetSpacing())
        points = wide = 0
        for (la, lb), centres in sorted(shared_faces(labels).items()):
            if la not in by_label or lb not in by_label:
                continue
            a, b = by_label[la], by_label[lb]
            widths = sorted(cracks(in_frame[a], in_frame[b], centres))
            points += len(widths)
            wide += sum(w > half_voxel for w in widths)
            figures["pairs"].append({"organs": [a, b], "shared_faces": len(widths),
                "crack_p95_mm": round(widths[int(0.95 * (len(widths) - 1))], 3),
                "crack_max_mm": round(widths[-1], 3)})
        figures["cracks"] = {"shared_faces": points, "wider_than_half_a_voxel": wide}
        if points and wide > CRACKS_ALLOWED * points:
            problems.append("%d of %d shared voxel faces have a crack wider than half a voxel "
                            "(%.2f mm)" % (wide, points, half_voxel))
    page = open(os.path.join(args.scene, "report.html")).read()
    if "<table id='contacts'>" not in page or page.count("<section>") != len(built):
        problems.append("report.html lacks the contacts table or an organ's section")
    nodes = glb_nodes(os.path.join(args.scene, "scene.glb"))
    if len(nodes) != len(built):
        problems.append("scene.glb has %d nodes for %d organs" % (len(nodes), len(built)))
    if not args.rtstruct:
        labelled = sorted(n.get("extras", {}).get("label", -1) for n in nodes)
        if labelled != sorted(o["label"] for o in built):
            problems.append("scene.glb's node labels %s are not the organs'" % labelled)
    figures["problems"] = problems
    print(json.dumps(figures, indent=1))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
