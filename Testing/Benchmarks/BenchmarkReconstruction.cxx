// Label map -> surface, end to end: RapidAnatomy (label map -> planar contours -> paper §4
// reconstruction) beside 3D Slicer's recipe rebuilt from VTK (vtkDiscreteFlyingEdges3D +
// vtkWindowedSincPolyDataFilter, 20 iterations, pass band 0.01) on the same label maps, in one run.
// Each measurement runs in a forked child so that its peak memory is its own.
//
//   ra-benchmark-reconstruction [--quick]
#include "RASlicerRecipe.h"
#include "vtkRAAbdominalPhantomSource.h"
#include "vtkRALabelMapToContours.h"
#include "vtkRAMedicalImageReader.h"
#include "vtkRAMeshQuality.h"
#include "vtkRAPlanarContoursToSurface.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDiscreteFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRuledSurfaceFilter.h"
#include "vtkSMPTools.h"
#include "vtkTriangleFilter.h"
#include "vtkWindowedSincPolyDataFilter.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
struct Figures
{
  double Seconds = 0, PeakMB = 0, MinAngle = 0, MaxAngle = 0, MeanDistance = -1, Hausdorff = -1;
  long Faces = 0, SelfIntersections = -1;
  int Watertight = 0;
};

using Input = std::function<vtkSmartPointer<vtkImageData>()>;
using Method = std::function<vtkSmartPointer<vtkPolyData>(vtkImageData*, int)>;

vtkSmartPointer<vtkPolyData> Ours(vtkImageData* labels, int label)
{
  vtkNew<vtkRALabelMapToContours> contours;
  contours->SetInputData(labels);
  contours->SetLabel(label);
  vtkNew<vtkRAPlanarContoursToSurface> surface;
  surface->SetInputConnection(contours->GetOutputPort());
  surface->SetPointSpacing(std::min(labels->GetSpacing()[0], labels->GetSpacing()[1]));
  surface->Update();
  return surface->GetOutput();
}

/// Our contours alone (label map -> planar contours), the part of Ours the recipe does not do.
vtkSmartPointer<vtkPolyData> OurContours(vtkImageData* labels, int label)
{
  vtkNew<vtkRALabelMapToContours> contours;
  contours->SetInputData(labels);
  contours->SetLabel(label);
  contours->Update();
  return contours->GetOutput();
}

/// The label's voxel-boundary surface (no smoothing), the reference for surface distances.
vtkSmartPointer<vtkPolyData> VoxelSurface(vtkImageData* labels, int label)
{
  vtkNew<vtkDiscreteFlyingEdges3D> iso;
  iso->SetInputData(labels);
  iso->SetValue(0, label);
  iso->ComputeNormalsOff();
  iso->Update();
  return iso->GetOutput(); // flying edges maps through the direction matrix itself
}

using rabench::SlicerRecipe;

/// vtkRuledSurfaceFilter between consecutive contours, where it applies: one contour per slice.
/// It makes an open tube (no caps), so it is measured as the peer for the stitching alone.
vtkSmartPointer<vtkPolyData> RuledSurface(vtkImageData* labels, int label)
{
  vtkNew<vtkRALabelMapToContours> contours;
  contours->SetInputData(labels);
  contours->SetLabel(label);
  contours->Update();
  vtkDataArray* slice = contours->GetOutput()->GetCellData()->GetArray("SliceIndex");
  for (vtkIdType c = 1; c < slice->GetNumberOfTuples(); ++c)
  {
    if (slice->GetComponent(c, 0) == slice->GetComponent(c - 1, 0))
    {
      return vtkSmartPointer<vtkPolyData>::New(); // does not apply
    }
  }
  vtkNew<vtkRuledSurfaceFilter> ruled;
  ruled->SetInputConnection(contours->GetOutputPort());
  ruled->SetRuledModeToResample();
  ruled->SetResolution(200, 1);
  ruled->CloseSurfaceOn();
  vtkNew<vtkTriangleFilter> triangles; // quads and strips to triangles, for the quality measures
  triangles->SetInputConnection(ruled->GetOutputPort());
  triangles->Update();
  return triangles->GetOutput();
}

/// Runs input + method in a child process; the parent gets time (method only), memory, quality.
Figures Measure(const Input& input, const Method& method, int label, bool quality)
{
  int fd[2];
  if (pipe(fd) != 0)
  {
    return {};
  }
  const pid_t pid = fork();
  if (pid == 0)
  {
    close(fd[0]);
    Figures f;
    vtkSmartPointer<vtkImageData> labels = input();
    const auto t0 = std::chrono::steady_clock::now();
    vtkSmartPointer<vtkPolyData> mesh = method(labels, label);
    f.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    f.PeakMB = usage.ru_maxrss / 1024.0;
    if (mesh->GetNumberOfPolys() == 0 && mesh->GetNumberOfStrips() == 0)
    {
      // Contours (lines only) have a time and no surface; no output: the method does not apply.
      f.Faces = mesh->GetNumberOfLines() > 0 ? 0 : -1;
      if (write(fd[1], &f, sizeof f) != static_cast<ssize_t>(sizeof f))
      {
        _exit(1);
      }
      _exit(0);
    }
    vtkNew<vtkRAMeshQuality> q;
    q->SetInputData(mesh);
    q->SetInputData(1, VoxelSurface(labels, label));
    q->SetComputeSelfIntersections(quality);
    q->Update();
    f.Faces = static_cast<long>(q->GetNumberOfTriangles());
    f.MinAngle = q->GetMinimumAngle();
    f.MaxAngle = q->GetMaximumAngle();
    f.Watertight = q->GetWatertight() ? 1 : 0;
    f.SelfIntersections = static_cast<long>(q->GetSelfIntersections());
    f.MeanDistance = q->GetMeanDistance();
    f.Hausdorff = q->GetHausdorffDistance();
    if (write(fd[1], &f, sizeof f) != static_cast<ssize_t>(sizeof f))
    {
      _exit(1);
    }
    _exit(0);
  }
  close(fd[1]);
  Figures f;
  if (read(fd[0], &f, sizeof f) != static_cast<ssize_t>(sizeof f))
  {
    f.Seconds = -1;
  }
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return f;
}

Input Phantom(int size, double pixel, int slices, double gap)
{
  return [=]()
  {
    vtkNew<vtkRAAbdominalPhantomSource> p;
    p->SetDimensions(size, size);
    p->SetPixelSpacing(pixel);
    p->SetNumberOfSlices(slices);
    p->SetSliceSpacing(gap);
    p->Update();
    return vtkSmartPointer<vtkImageData>(vtkImageData::SafeDownCast(p->GetOutputDataObject(1)));
  };
}

Input File(const std::string& path)
{
  return [=]()
  {
    vtkNew<vtkRAMedicalImageReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    return vtkSmartPointer<vtkImageData>(r->GetOutput());
  };
}
} // namespace

int main(int argc, char** argv)
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  struct Case
  {
    const char* Name;
    Input Labels;
    int Label;
  };
  std::vector<Case> cases;
  const std::string data = RA_DATA_DIR;
  if (std::filesystem::exists(data + "/totalseg-abdomen-3mm/liver.nii.gz"))
  {
    cases.push_back({ "TotalSegmentator liver, 42 slices, 3 mm",
      File(data + "/totalseg-abdomen-3mm/liver.nii.gz"),
      1 });
    cases.push_back({ "TotalSegmentator gallbladder, 12 slices",
      File(data + "/totalseg-abdomen-3mm/gallbladder.nii.gz"),
      1 });
  }
  cases.push_back({ "phantom liver, 512x512 x 60 slices (0.75 x 3 mm)",
    Phantom(512, 0.75, 60, 3.0),
    vtkRAAbdominalPhantomSource::Liver });
  if (!quick)
  {
    cases.push_back({ "phantom liver, 512x512 x 300 slices (0.75 x 0.6 mm)",
      Phantom(512, 0.75, 300, 0.6),
      vtkRAAbdominalPhantomSource::Liver });
    if (std::filesystem::exists(data + "/frog-tissue/frogtissue.mhd"))
    {
      cases.push_back(
        { "frog liver, 500x470 x 136 slices", File(data + "/frog-tissue/frogtissue.mhd"), 10 });
    }
  }
  std::printf("Label map -> surface, end to end (input reading excluded). Threads: %d (%s).\n",
    vtkSMPTools::GetEstimatedNumberOfThreads(),
    vtkSMPTools::GetBackend());
  std::printf("Distances (mm) to the label's voxel-boundary surface, both ways: mean / max.\n"
              "Peak MB is the whole child process, making the input included.\n");
  std::printf("%-52s %-26s %9s %9s %9s %6s %8s %17s %15s\n",
    "case",
    "method",
    "seconds",
    "peak MB",
    "faces",
    "closed",
    "self-int",
    "angles (deg)",
    "distance");
  for (const Case& c : cases)
  {
    const std::pair<const char*, Method> methods[] = { { "RapidAnatomy (paper §4)", Ours },
      { "  of which contours alone", OurContours },
      { "Slicer recipe (FE+sinc)", SlicerRecipe },
      { "vtkRuledSurfaceFilter", RuledSurface } };
    for (const auto& m : methods)
    {
      const Figures f = Measure(c.Labels, m.second, c.Label, true);
      if (f.Faces == 0)
      {
        std::printf("%-52s %-26s %9.3f %9.1f\n", c.Name, m.first, f.Seconds, f.PeakMB);
        std::fflush(stdout);
        continue;
      }
      if (f.Faces < 0)
      {
        std::printf(
          "%-52s %-26s   (does not apply: several contours on a slice)\n", c.Name, m.first);
        std::fflush(stdout);
        continue;
      }
      std::printf("%-52s %-26s %9.3f %9.1f %9ld %6s %8ld %7.2f - %7.2f %6.2f / %6.2f\n",
        c.Name,
        m.first,
        f.Seconds,
        f.PeakMB,
        f.Faces,
        f.Watertight ? "yes" : "no",
        f.SelfIntersections,
        f.MinAngle,
        f.MaxAngle,
        f.MeanDistance,
        f.Hausdorff);
      std::fflush(stdout);
    }
  }
  std::printf(
    "Paper (Table 1): 59-slice liver 14.906 s, 306-slice liver 78.576 s (Core2 Duo, 2 GHz).\n");
  return 0;
}
