#!/usr/bin/env python3
"""Makes a hostile scene for the scene page: 100 organs whose names carry spaces, quotes,
markup, ampersands and non-ASCII letters, some without textures, under a title full of markup.

    make-web-inputs.py OUT_DIR

writes OUT_DIR/scene.glb (vtkRAModelExporter), OUT_DIR/index.html (vtkRAScenePageWriter) and
OUT_DIR/title.txt (the title, for the browser test to compare with what the page shows).
"""
import os
import sys

import vtk
import rapidanatomy as ra

ORGANS = 100
HOSTILE_NAMES = [
    "left kidney",
    'the "quoted" organ',
    "<img src=x onerror=alert(1)>",
    "</script><script>alert(2)</script>",
    "a & b; c < d > e",
    "Leber (größer), Bauchspeicheldrüse",
    "肝臓",
    "ʻOumuamua's lobe",
    "   ",
]
TITLE = "<b>Patient</b> & 'co' \"scene\" — 患者"


def sphere(center, radius):
    source = vtk.vtkSphereSource()
    source.SetCenter(center)
    source.SetRadius(radius)
    source.SetThetaResolution(24)
    source.SetPhiResolution(16)
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputConnection(source.GetOutputPort())
    normals = vtk.vtkPolyDataNormals()
    normals.SetInputConnection(triangles.GetOutputPort())
    normals.SplittingOff()
    texturing = ra.vtkRASurfaceTexturing()
    texturing.SetInputConnection(normals.GetOutputPort())
    texturing.Update()
    mesh = vtk.vtkPolyData()
    mesh.DeepCopy(texturing.GetOutput())
    return mesh


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    textures = ra.vtkRAOrganTextureSource()
    textures.SetOrgan("liver")
    textures.Update()
    exporter = ra.vtkRAModelExporter()
    for i in range(ORGANS):
        name = HOSTILE_NAMES[i] if i < len(HOSTILE_NAMES) else f"organ {i + 1}"
        mesh = sphere((25.0 * (i % 10), 0.0, 25.0 * (i // 10)), 9.0)
        color = (0.2 + 0.6 * (i % 7) / 6, 0.3, 0.8 - 0.6 * (i % 5) / 4)
        if i % 3 == 0:  # every third organ has no texture: its base colour alone
            exporter.AddOrgan(name, mesh, color, None, None, 0.6, i + 1)
        else:
            exporter.AddOrgan(name, mesh, color, textures.GetColorOutput(), textures.GetNormalOutput(), 0.5, i + 1)
    if not exporter.WriteGLB(os.path.join(out, "scene.glb")):
        sys.exit(f"{out}/scene.glb: not written")
    page = ra.vtkRAScenePageWriter()
    page.SetSceneFileName(os.path.join(out, "scene.glb"))
    page.SetFileName(os.path.join(out, "index.html"))
    page.SetTitle(TITLE)
    if not page.Write():
        sys.exit(f"{out}/index.html: not written")
    with open(os.path.join(out, "title.txt"), "w", encoding="utf-8") as f:
        f.write(TITLE)
    print(f"{out}: {ORGANS} organs, {len(HOSTILE_NAMES)} hostile names, title {TITLE!r}")


if __name__ == "__main__":
    main()
