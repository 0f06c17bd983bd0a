"""The whole pipeline composed by hand from Python: reader -> contours -> surface ->
simplification -> remeshing -> quality, with the C++ tests' assertions; every public property
settable; progress observers fire. Run by CTest with PYTHONPATH at the build tree's package."""
import os
import sys
import unittest

import vtk  # noqa: F401 (Debian's python3-vtk9)
import rapidanatomy as ra

DATA = os.environ.get("RA_TEST_DATA_DIR", "")


# Base classes that only their subclasses instantiate.
ABSTRACT = {"vtkRAOrganSegmentation"}


class Properties(unittest.TestCase):
    def test_abstract_bases_have_subclasses(self):
        for base in ABSTRACT:
            subclasses = [n for n in dir(ra) if n.startswith("vtkRA") and n not in ABSTRACT and
                          getattr(ra, n)().IsA(base)]
            self.assertGreaterEqual(len(subclasses), 2, base)

    def test_every_property_round_trips(self):
        checked = 0
        for name in sorted(n for n in dir(ra) if n.startswith("vtkRA") and n not in ABSTRACT):
            obj = getattr(ra, name)()
            for method in dir(obj):
                if not method.startswith("Set") or not hasattr(obj, "Get" + method[3:]):
                    continue
                getter = getattr(obj, "Get" + method[3:])
                try:
                    value = getter()
                except TypeError:
                    continue  # a getter with arguments
                if not isinstance(value, (bool, int, float, str, tuple)) or value is None:
                    continue
                setter = getattr(obj, method)
                try:
                    setter(*value) if isinstance(value, tuple) else setter(value)
                except TypeError:
                    continue  # not a plain property setter
                self.assertEqual(getter(), value, "%s.%s" % (name, method))
                checked += 1
        self.assertGreater(checked, 60)


@unittest.skipUnless(os.path.exists(os.path.join(DATA, "totalseg-abdomen-3mm", "liver.nii.gz")),
                     "no test data")
class Pipeline(unittest.TestCase):
    def test_liver_from_label_map_to_remeshed_model(self):
        reader = ra.vtkRAMedicalImageReader()
        reader.SetFileName(os.path.join(DATA, "totalseg-abdomen-3mm", "liver.nii.gz"))
        contours = ra.vtkRALabelMapToContours()
        contours.SetInputConnection(reader.GetOutputPort())
        contours.SetLabel(1)
        surface = ra.vtkRAPlanarContoursToSurface()
        surface.SetInputConnection(contours.GetOutputPort())
        surface.SetPointSpacing(3.0)
        # As `rapid-anatomy build` does: the reconstruction is under twice the budget, so the
        # remeshing starts from it; the simplification is checked on its own below.
        remeshing = ra.vtkRAAdvancingFrontRemeshing()
        remeshing.SetInputConnection(surface.GetOutputPort())
        remeshing.SetTargetNumberOfFaces(12000)
        progress = []
        remeshing.AddObserver("ProgressEvent", lambda caller, event: progress.append(caller.GetProgress()))
        quality = ra.vtkRAMeshQuality()
        quality.SetInputConnection(0, remeshing.GetOutputPort())
        quality.SetInputConnection(1, surface.GetOutputPort())
        quality.Update()

        reconstructed = ra.vtkRAMeshQuality()
        reconstructed.SetInputConnection(surface.GetOutputPort())
        reconstructed.Update()
        self.assertTrue(reconstructed.GetWatertight())
        self.assertEqual(reconstructed.GetSelfIntersections(), 0)

        self.assertTrue(quality.GetWatertight())
        self.assertTrue(quality.GetConsistentlyOriented())
        self.assertEqual(quality.GetSelfIntersections(), 0)
        self.assertEqual(quality.GetGenus(), reconstructed.GetGenus())
        self.assertLess(abs(quality.GetVolume() / reconstructed.GetVolume() - 1), 0.01)
        self.assertLessEqual(quality.GetMeanDistance(), 0.3)
        self.assertLess(abs(quality.GetNumberOfTriangles() - 12000), 2400)
        self.assertTrue(progress and max(progress) == 1.0, "progress events from the remeshing")
        self.assertGreaterEqual(quality.GetMinimumAngle(), 30.0)
        self.assertLessEqual(quality.GetMaximumAngle(), 120.0)

        simplification = ra.vtkRAQuadricSimplification()
        simplification.SetInputConnection(surface.GetOutputPort())
        simplification.SetTargetReduction(0.9)
        simplified = ra.vtkRAMeshQuality()
        simplified.SetInputConnection(simplification.GetOutputPort())
        simplified.Update()
        self.assertTrue(simplified.GetWatertight())
        self.assertEqual(simplified.GetSelfIntersections(), 0)
        self.assertEqual(simplified.GetGenus(), reconstructed.GetGenus())
        self.assertLess(simplified.GetNumberOfTriangles(), 0.11 * reconstructed.GetNumberOfTriangles())
        print("python pipeline: %d faces, angles [%.1f, %.1f], mean distance %.3f mm, volume %.1f ml"
              % (quality.GetNumberOfTriangles(), quality.GetMinimumAngle(), quality.GetMaximumAngle(),
                 quality.GetMeanDistance(), quality.GetVolume() / 1000))


class Segmentation(unittest.TestCase):
    def test_phantom_gallbladder_from_its_ct(self):
        phantom = ra.vtkRAAbdominalPhantomSource()
        phantom.SetDimensions(128, 128)
        phantom.SetPixelSpacing(3.0)
        phantom.SetSliceSpacing(3.0)
        phantom.SetNumberOfSlices(40)
        phantom.Update()
        seed = [0.0, 0.0, 0.0]
        self.assertTrue(ra.vtkRAAbdominalPhantomSource.GetOrganSeedPoint(2, seed))
        preset = ra.vtkRAOrganPreset()
        self.assertTrue(preset.Load("gallbladder"))
        start = ra.vtkRAMixtureOfGaussiansSegmentation()
        start.SetInputConnection(phantom.GetOutputPort(0))
        start.SetPreset(preset)
        start.SetSeedPoint(seed)
        propagation = ra.vtkRAPropagationLearningSegmentation()
        propagation.SetInputConnection(0, phantom.GetOutputPort(0))
        propagation.SetInitialSegmentationConnection(start.GetOutputPort())
        propagation.SetPreset(preset)
        propagation.SetSeedPoint(seed)
        propagation.Update()
        ours = propagation.GetOutput().GetPointData().GetScalars()
        truth = phantom.GetOutputDataObject(1).GetPointData().GetScalars()
        both = mine = theirs = 0
        for i in range(ours.GetNumberOfTuples()):
            a, b = ours.GetTuple1(i) != 0, truth.GetTuple1(i) == 2
            both += a and b
            mine += a
            theirs += b
        self.assertGreater(2.0 * both / (mine + theirs), 0.85)


if __name__ == "__main__":
    sys.exit(unittest.main(verbosity=2, exit=False).result.wasSuccessful() is False)
