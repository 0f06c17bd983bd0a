"""The RapidAnatomy ParaView plugin from pvpython: the plugin loads, every filter's proxy
matches its class, and the chain built from proxies, as a ParaView user builds it in the Pipeline
Browser, gives a closed mesh of the expected size.

    pvpython test_paraview_pipeline.py --plugin RapidAnatomy.so|BUILD_DIR [--data DIR] [--output DIR]

Run by CTest (ParaView.Pipeline); without --data the real-scan case is skipped."""
import argparse
import json
import os
import re
import sys
import unittest

from paraview import servermanager
from paraview import simple
from vtkmodules.vtkCommonCore import vtkIdList

ARGS = None
SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))


def fetch(proxy, port=0):
    proxy.UpdatePipeline()
    return servermanager.Fetch(proxy, idx=port)


def field(data, name):
    array = data.GetFieldData().GetArray(name)
    assert array is not None, "no field data %r" % name
    return array.GetTuple1(0)


def open_edges(mesh):
    """Edges used by other than two triangles, counted here in Python, independently of the
    plugin's own quality filter."""
    uses = {}
    ids = vtkIdList()
    for c in range(mesh.GetNumberOfCells()):
        mesh.GetCellPoints(c, ids)
        n = ids.GetNumberOfIds()
        for k in range(n):
            a, b = ids.GetId(k), ids.GetId((k + 1) % n)
            key = (a, b) if a < b else (b, a)
            uses[key] = uses.get(key, 0) + 1
    return sum(1 for count in uses.values() if count != 2)


class Proxies(unittest.TestCase):
    """Every filter module's public property has a proxy property of the same name that calls it;
    every proxy's defaults are the class's (read from the headers) unless documented otherwise."""

    CLASSES = {
        "RAMedicalImageReader": ("sources", "Filters/IO/vtkRAMedicalImageReader.h"),
        "RARTStructReader": ("sources", "Filters/IO/vtkRARTStructReader.h"),
        "RAAbdominalPhantom": ("sources", "Filters/Phantom/vtkRAAbdominalPhantomSource.h"),
        "RAMixtureOfGaussiansSegmentation":
            ("filters", "Filters/Segmentation/vtkRAMixtureOfGaussiansSegmentation.h"),
        "RAPropagationLearningSegmentation":
            ("filters", "Filters/Segmentation/vtkRAPropagationLearningSegmentation.h"),
        "RAFlippingFreeDeformationSegmentation":
            ("filters", "Filters/Segmentation/vtkRAFlippingFreeDeformationSegmentation.h"),
        "RAContoursToLabelMap": ("filters", "Filters/Segmentation/vtkRAContoursToLabelMap.h"),
        "RALabelMapToContours": ("filters", "Filters/Reconstruction/vtkRALabelMapToContours.h"),
        "RAPlanarContoursToSurface":
            ("filters", "Filters/Reconstruction/vtkRAPlanarContoursToSurface.h"),
        "RAQuadricSimplification":
            ("filters", "Filters/MeshProcessing/vtkRAQuadricSimplification.h"),
        "RAAdvancingFrontRemeshing":
            ("filters", "Filters/MeshProcessing/vtkRAAdvancingFrontRemeshing.h"),
        "RAMeshQuality": ("filters", "Filters/MeshProcessing/vtkRAMeshQuality.h"),
        "RASurfaceFairing": ("filters", "Filters/MeshProcessing/vtkRASurfaceFairing.h"),
        "RALabelMapIslands": ("filters", "Filters/Reconstruction/vtkRALabelMapIslands.h"),
        "RAOrganContacts": ("filters", "Filters/MeshProcessing/vtkRAOrganContacts.h"),
        "RAMeshWriter": ("writers", "Filters/IO/vtkRAMeshWriter.h"),
        "RAMedicalImageWriter": ("writers", "Filters/IO/vtkRAMedicalImageWriter.h"),
    }
    # Where ParaView's default differs from the class's, on purpose (said in the XML).
    DIFFERENT_DEFAULTS = {("RAQuadricSimplification", "TargetReduction")}

    @staticmethod
    def header_properties(header):
        """Property name -> in-class default (a list of numbers, or None) of a class header."""
        with open(os.path.join(SOURCE_DIR, header)) as f:
            text = f.read()
        names = re.findall(r"vtkSet(?:Clamp|Vector[23]|StdStringFromChar)?Macro\((\w+)", text)
        defaults = {}
        for name in names:
            m = re.search(r"^\s+[\w:<>]+ %s(?:\[\d\])? = \{?([^;}]+)\}?;" % name, text, re.M)
            value = None
            if m:
                try:
                    value = [float({"true": 1, "false": 0}.get(v.strip(), v.strip()))
                             for v in m.group(1).split(",")]
                except ValueError:
                    value = None  # a string default
            defaults[name] = value
        return defaults

    def test_every_property_is_a_proxy_property_with_the_class_default(self):
        checked = 0
        for proxy_name, (group, header) in sorted(self.CLASSES.items()):
            manager = servermanager.vtkSMProxyManager.GetProxyManager().GetActiveSessionProxyManager()
            proxy = manager.NewProxy(group, proxy_name)
            self.assertIsNotNone(proxy, "no proxy %s/%s in the plugin" % (group, proxy_name))
            for name, default in self.header_properties(header).items():
                prop = proxy.GetProperty(name)
                self.assertIsNotNone(prop, "%s has no property %s" % (proxy_name, name))
                self.assertEqual(prop.GetCommand(), "Set" + name, "%s.%s" % (proxy_name, name))
                doc = prop.GetDocumentation()
                self.assertTrue(doc is not None and doc.GetDescription().strip(),
                                "%s.%s is undocumented" % (proxy_name, name))
                if default is not None and (proxy_name, name) not in self.DIFFERENT_DEFAULTS:
                    # A new proxy holds its XML defaults.
                    values = [prop.GetElement(i) for i in range(prop.GetNumberOfElements())]
                    self.assertEqual([float(v) for v in values], default,
                                     "%s.%s default" % (proxy_name, name))
                checked += 1
            proxy.UnRegister(None)
        self.assertGreaterEqual(checked, 60)  # the headers were parsed
        print("paraview proxies: %d properties match their classes" % checked)


def gallbladder_preset():
    with open(os.path.join(SOURCE_DIR, "Resources", "organ-presets.json")) as f:
        row = json.load(f)["gallbladder"]
    return {"LowerIntensity": row["intensity_window"][0],
            "UpperIntensity": row["intensity_window"][1],
            "SmoothingSigma": row["smoothing_sigma_mm"]}, row


class PhantomChain(unittest.TestCase):
    """The embedded phantom through every stage, built from proxies."""

    def setUp(self):
        self.phantom = simple.RAAbdominalPhantom(Dimensions=[128, 128], PixelSpacing=3.0,
                                                 SliceSpacing=3.0, NumberOfSlices=40)

    def test_liver_labels_to_remeshed_closed_surface(self):
        contours = simple.RALabelMapToContours(Input=simple.OutputPort(self.phantom, 1), Label=1)
        surface = simple.RAPlanarContoursToSurface(Input=contours)
        simplified = simple.RAQuadricSimplification(Input=surface, TargetReduction=0.5)
        remeshed = simple.RAAdvancingFrontRemeshing(Input=simplified, TargetNumberOfFaces=4000)
        quality = simple.RAMeshQuality(Input=remeshed, Reference=surface)
        mesh = fetch(quality)
        reference = fetch(surface)
        quality.UpdatePropertyInformation()
        self.assertEqual(open_edges(reference), 0)
        self.assertEqual(open_edges(mesh), 0)
        self.assertEqual(field(mesh, "Watertight"), 1)
        self.assertEqual(quality.GetPropertyValue("BoundaryEdges"), 0)
        self.assertEqual(quality.GetPropertyValue("SelfIntersections"), 0)
        self.assertLess(abs(mesh.GetNumberOfCells() - 4000), 800)
        self.assertLess(field(mesh, "MeanDistance"), 0.5)
        simplified.UpdatePropertyInformation()
        self.assertLessEqual(simplified.GetPropertyValue("NumberOfOutputFaces"),
                             reference.GetNumberOfCells() // 2 + 1)
        print("paraview phantom liver: %d faces, angles [%.1f, %.1f], mean distance %.3f mm"
              % (mesh.GetNumberOfCells(), field(mesh, "MinimumAngle"),
                 field(mesh, "MaximumAngle"), field(mesh, "MeanDistance")))

    def test_gallbladder_segmented_from_the_ct(self):
        truth = fetch(self.phantom, 1)
        labels = truth.GetPointData().GetScalars()
        # The seed: the gallbladder voxel nearest its centroid, as a user would click.
        inside = [i for i in range(labels.GetNumberOfTuples()) if labels.GetTuple1(i) == 2]
        centre = [sum(truth.GetPoint(i)[a] for i in inside) / len(inside) for a in range(3)]
        seed = min((sum((truth.GetPoint(i)[a] - centre[a]) ** 2 for a in range(3)), i)
                   for i in inside)[1]
        seed = list(truth.GetPoint(seed))
        window, row = gallbladder_preset()
        start = simple.RAMixtureOfGaussiansSegmentation(
            Input=simple.OutputPort(self.phantom, 0), SeedPoint=seed,
            SamplingRadius=row["sampling_radius_mm"], OpeningRadius=row["opening_radius_mm"],
            ClosingRadius=row["closing_radius_mm"], MaximumVolume=row["expected_volume_ml"][1],
            **window)
        propagation = simple.RAPropagationLearningSegmentation(
            Input=simple.OutputPort(self.phantom, 0), InitialSegmentation=start, SeedPoint=seed,
            **window)
        ours = fetch(propagation).GetPointData().GetScalars()
        both = mine = theirs = 0
        for i in range(ours.GetNumberOfTuples()):
            a, b = ours.GetTuple1(i) != 0, labels.GetTuple1(i) == 2
            both += a and b
            mine += a
            theirs += b
        dice = 2.0 * both / (mine + theirs)
        contours = fetch(propagation, 1)
        self.assertGreater(contours.GetNumberOfCells(), 3)
        propagation.UpdatePropertyInformation()
        self.assertGreater(propagation.GetPropertyValue("SegmentedVolume"), 0)
        self.assertGreater(dice, 0.85)
        print("paraview phantom gallbladder: Dice %.3f, %d contours" % (dice,
                                                                          contours.GetNumberOfCells()))


class RealLiver(unittest.TestCase):
    """The TotalSegmentator liver label map through the chain, written by the plugin's writer."""

    def test_liver_label_map_to_written_model(self):
        path = os.path.join(ARGS.data or "", "totalseg-abdomen-3mm", "liver.nii.gz")
        if not ARGS.data or not os.path.exists(path):
            self.skipTest("no test data")
        reader = simple.RAMedicalImageReader(FileName=path)
        contours = simple.RALabelMapToContours(Input=reader, Label=1)
        surface = simple.RAPlanarContoursToSurface(Input=contours, PointSpacing=3.0)
        remeshed = simple.RAAdvancingFrontRemeshing(Input=surface, TargetNumberOfFaces=12000)
        quality = simple.RAMeshQuality(Input=remeshed, Reference=surface)
        mesh = fetch(quality)
        self.assertEqual(open_edges(mesh), 0)
        self.assertEqual(field(mesh, "Watertight"), 1)
        self.assertEqual(field(mesh, "SelfIntersections"), 0)
        self.assertLess(abs(mesh.GetNumberOfCells() - 12000), 2400)
        self.assertLessEqual(field(mesh, "MeanDistance"), 0.3)
        self.assertGreaterEqual(field(mesh, "MinimumAngle"), 30.0)
        self.assertLessEqual(field(mesh, "MaximumAngle"), 120.0)

        out = os.path.join(ARGS.output, "paraview-liver.vtp")
        if os.path.exists(out):
            os.remove(out)
        writer = servermanager.writers.RAMeshWriter(Input=remeshed, FileName=out)
        writer.UpdatePipeline()
        back = simple.XMLPolyDataReader(FileName=[out])
        self.assertEqual(fetch(back).GetNumberOfCells(), mesh.GetNumberOfCells())
        print("paraview real liver: %d faces, angles [%.1f, %.1f], mean distance %.3f mm -> %s"
              % (mesh.GetNumberOfCells(), field(mesh, "MinimumAngle"),
                 field(mesh, "MaximumAngle"), field(mesh, "MeanDistance"), out))


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", default="")
    parser.add_argument("--output", default=".")
    ARGS, rest = parser.parse_known_args()
    plugin = ARGS.plugin
    if os.path.isdir(plugin):  # a build folder: the plugin is in lib/paraview-X.Y/plugins/
        found = [os.path.join(d, "RapidAnatomy.so") for d, _, files in os.walk(plugin)
                 if "RapidAnatomy.so" in files]
        if len(found) != 1:
            sys.exit("no single RapidAnatomy.so under %s: %s" % (plugin, found))
        plugin = found[0]
    simple.LoadPlugin(plugin, remote=False)
    result = unittest.main(argv=[sys.argv[0]] + rest, verbosity=2, exit=False).result
    sys.exit(0 if result.wasSuccessful() else 1)
