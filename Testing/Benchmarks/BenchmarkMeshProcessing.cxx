// Mesh processing (paper §5) beside the peers, in one run on the same input: a TotalSegmentator
// liver reconstructed at P_spacing 0.5 mm (about 180k faces).
//  - Simplification to 10% of the faces: vtkRAQuadricSimplification, vtkQuadricDecimation,
//    CGAL edge_collapse with Garland-Heckbert plane policies, and meshoptimizer's
//    meshopt_simplify (the speed limit to aim at; it does not keep the mesh closed).
//  - Remeshing to about 40k faces: vtkRAAdvancingFrontRemeshing (uniform, and graded by
//    curvature) and CGAL
//    PMP::isotropic_remeshing (3 iterations) at the same target edge length.
// Every output is measured with vtkRAMeshQuality against the input (Hausdorff and mean distance,
// angles, watertight, CGAL self-intersections). Each method runs three times in turn with the
// others (ours, then the peers, then ours again...), and the median is printed with the fastest
// and slowest: on a shared 2-core machine one run of the same binary varies by a fifth, and
// running the methods in turn lets a slow spell of the machine fall on all of them alike.
//
//   ra-benchmark-mesh-processing [LABELS.nii.gz]
#include "vtkRAAdvancingFrontRemeshing.h"
#include "vtkRALabelMapToContours.h"
#include "vtkRAMedicalImageReader.h"
#include "vtkRAMeshQuality.h"
#include "vtkRAPlanarContoursToSurface.h"
#include "vtkRAQuadricSimplification.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkQuadricDecimation.h"
#include "vtkSmartPointer.h"

#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <meshoptimizer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace
{
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

Mesh ToCGAL(vtkPolyData* poly)
{
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v(poly->GetNumberOfPoints());
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
  {
    double x[3];
    poly->GetPoint(i, x);
    v[i] = mesh.add_vertex(Kernel::Point_3(x[0], x[1], x[2]));
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c)
  {
    poly->GetCellPoints(c, ids);
    mesh.add_face(v[ids->GetId(0)], v[ids->GetId(1)], v[ids->GetId(2)]);
  }
  return mesh;
}

vtkSmartPointer<vtkPolyData> FromCGAL(const Mesh& mesh)
{
  vtkNew<vtkPoints> points;
  std::vector<vtkIdType> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  for (auto v : mesh.vertices())
  {
    const auto& p = mesh.point(v);
    index[v] = points->InsertNextPoint(p.x(), p.y(), p.z());
  }
  vtkNew<vtkCellArray> polys;
  for (auto f : mesh.faces())
  {
    vtkIdType ids[3];
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      ids[k++ % 3] = index[v];
    }
    polys->InsertNextCell(3, ids);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(polys);
  return out;
}

/// One method of the comparison: \a prepare (untimed) sets up a run from the input, \a run is
/// timed, \a result gives the output of the last run.
struct Method
{
  std::string Name;
  std::function<void()> Prepare, Run;
  std::function<vtkSmartPointer<vtkPolyData>()> Result;
  std::vector<double> Seconds;
};

double Median(std::vector<double> s)
{
  std::sort(s.begin(), s.end());
  return s[s.size() / 2];
}

void Report(const Method& m, vtkPolyData* reference)
{
  std::vector<double> s = m.Seconds;
  std::sort(s.begin(), s.end());
  vtkNew<vtkRAMeshQuality> q;
  q->SetInputData(m.Result());
  q->SetInputData(1, reference);
  q->Update();
  std::printf("  %-34s %7.3f s (%.3f-%.3f) %7lld faces  angles [%5.1f, %5.1f]  Hausdorff %6.3f "
              "mm  mean %6.4f mm  watertight %d  self-intersections %lld\n",
    m.Name.c_str(),
    Median(s),
    s.front(),
    s.back(),
    static_cast<long long>(q->GetNumberOfTriangles()),
    q->GetMinimumAngle(),
    q->GetMaximumAngle(),
    q->GetHausdorffDistance(),
    q->GetMeanDistance(),
    q->GetWatertight(),
    static_cast<long long>(q->GetSelfIntersections()));
}

/// Runs every method \a repetitions times, in turn, then reports each.
void Compare(std::vector<Method>& methods, vtkPolyData* reference, int repetitions = 3)
{
  for (int r = 0; r < repetitions; ++r)
  {
    for (Method& m : methods)
    {
      if (m.Prepare)
      {
        m.Prepare();
      }
      const auto t0 = std::chrono::steady_clock::now();
      m.Run();
      m.Seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  for (const Method& m : methods)
  {
    Report(m, reference);
  }
}

/// A CGAL method's output: its mesh, compacted, as vtkPolyData.
std::function<vtkSmartPointer<vtkPolyData>()> CGALResult(Mesh& mesh)
{
  return [&mesh]
  {
    mesh.collect_garbage();
    return FromCGAL(mesh);
  };
}

/// A VTK filter as a method: each run updates it afresh.
Method Filter(const std::string& name, vtkPolyDataAlgorithm* filter)
{
  return { name,
    [filter] { filter->Modified(); },
    [filter] { filter->Update(); },
    [filter] { return vtkSmartPointer<vtkPolyData>(filter->GetOutput()); },
    {} };
}
}

int main(int argc, char** argv)
{
  const std::string labels =
    argc > 1 ? argv[1] : std::string(RA_DATA_DIR) + "/totalseg-abdomen-3mm/liver.nii.gz";
  vtkNew<vtkRAMedicalImageReader> reader;
  reader->SetFileName(labels.c_str());
  vtkNew<vtkRALabelMapToContours> contours;
  contours->SetInputConnection(reader->GetOutputPort());
  contours->SetLabel(1);
  vtkNew<vtkRAPlanarContoursToSurface> reconstruction;
  reconstruction->SetInputConnection(contours->GetOutputPort());
  reconstruction->SetPointSpacing(0.5);
  reconstruction->Update();
  vtkPolyData* input = reconstruction->GetOutput();
  if (input->GetNumberOfPolys() == 0)
  {
    std::fprintf(stderr, "ra-benchmark-mesh-processing: %s: no surface\n", labels.c_str());
    return 1;
  }
  const vtkIdType faces = input->GetNumberOfPolys();
  std::printf("Input: %s reconstructed at P_spacing 0.5 mm: %lld faces\n\n",
    labels.c_str(),
    static_cast<long long>(faces));

  std::printf("Simplification to 10%% of the faces (median of 3 runs, fastest-slowest):\n");
  vtkNew<vtkRAQuadricSimplification> ours;
  ours->SetInputData(input);
  ours->SetTargetReduction(0.9);
  vtkNew<vtkQuadricDecimation> vtk;
  vtk->SetInputData(input);
  vtk->SetTargetReduction(0.9);
  Mesh collapsed;
  // meshoptimizer's input: float coordinates and a flat index list.
  std::vector<float> xyz(3 * input->GetNumberOfPoints());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double x[3];
    input->GetPoint(i, x);
    for (int k = 0; k < 3; ++k)
    {
      xyz[3 * i + k] = static_cast<float>(x[k]);
    }
  }
  std::vector<unsigned int> indices;
  {
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < faces; ++c)
    {
      input->GetCellPoints(c, ids);
      for (int k = 0; k < 3; ++k)
      {
        indices.push_back(static_cast<unsigned int>(ids->GetId(k)));
      }
    }
  }
  std::vector<unsigned int> simplifiedIndices(indices.size());
  size_t simplifiedCount = 0;
  std::vector<Method> simplification;
  simplification.push_back(Filter("RapidAnatomy (quadric, manifold)", ours));
  simplification.push_back(Filter("vtkQuadricDecimation", vtk));
  simplification.push_back({ "CGAL edge_collapse (GH plane)",
    [&] { collapsed = ToCGAL(input); },
    [&]
    {
      // CGAL 5.5 counts edges: a closed mesh has 3/2 as many edges as faces.
      namespace SMS = CGAL::Surface_mesh_simplification;
      SMS::Count_stop_predicate<Mesh> stop(static_cast<std::size_t>(3 * faces / 20));
      SMS::GarlandHeckbert_plane_policies<Mesh, Kernel> policies(collapsed);
      SMS::edge_collapse(collapsed,
        stop,
        CGAL::parameters::get_cost(policies.get_cost()).get_placement(policies.get_placement()));
    },
    CGALResult(collapsed),
    {} });
  simplification.push_back({ "meshopt_simplify",
    nullptr,
    [&]
    {
      float error = 0;
      simplifiedCount = meshopt_simplify(simplifiedIndices.data(),
        indices.data(),
        indices.size(),
        xyz.data(),
        input->GetNumberOfPoints(),
        3 * sizeof(float),
        indices.size() / 10,
        1.0f,
        0,
        &error);
    },
    [&]
    {
      vtkNew<vtkCellArray> polys;
      for (size_t i = 0; i + 2 < simplifiedCount; i += 3)
      {
        const vtkIdType t[3] = {
          simplifiedIndices[i], simplifiedIndices[i + 1], simplifiedIndices[i + 2]
        };
        polys->InsertNextCell(3, t);
      }
      auto simplified = vtkSmartPointer<vtkPolyData>::New();
      simplified->SetPoints(input->GetPoints());
      simplified->SetPolys(polys);
      return simplified;
    },
    {} });
  Compare(simplification, input);
  std::printf("  RapidAnatomy's speed-up over vtkQuadricDecimation, run by run:");
  for (size_t r = 0; r < simplification[0].Seconds.size(); ++r)
  {
    std::printf(" %.1fx", simplification[1].Seconds[r] / simplification[0].Seconds[r]);
  }
  std::printf("\n");

  // Remeshing to about 40k faces: the edge length of 40k equilateral triangles of this area.
  vtkNew<vtkRAMeshQuality> area;
  area->SetInputData(input);
  area->ComputeSelfIntersectionsOff();
  area->Update();
  const double h = std::sqrt(4.0 * area->GetArea() / (std::sqrt(3.0) * 40000.0));
  std::printf(
    "\nRemeshing to about 40k faces (edge length %.3f mm; median of 3 runs, fastest-slowest):\n",
    h);
  vtkNew<vtkRAAdvancingFrontRemeshing> remesh;
  remesh->SetInputData(input);
  remesh->SetTargetEdgeLength(h);
  vtkNew<vtkRAAdvancingFrontRemeshing> graded;
  graded->SetInputData(input);
  graded->SetTargetEdgeLength(h);
  graded->GradeByCurvatureOn();
  Mesh remeshed;
  std::vector<Method> remeshing;
  remeshing.push_back(Filter("RapidAnatomy (advancing front)", remesh));
  remeshing.push_back(Filter("RapidAnatomy, graded by curvature", graded));
  remeshing.push_back({ "CGAL isotropic_remeshing (3 it.)",
    [&] { remeshed = ToCGAL(input); },
    [&]
    {
      CGAL::Polygon_mesh_processing::isotropic_remeshing(
        CGAL::faces(remeshed), h, remeshed, CGAL::parameters::number_of_iterations(3));
    },
    CGALResult(remeshed),
    {} });
  Compare(remeshing, input);
  // The 2 s is on a machine where vtkQuadricDecimation takes 1.7 s: as a ratio of the two,
  // a figure this shared machine's wandering speed moves less than either time.
  std::printf("  RapidAnatomy's uniform remesh over vtkQuadricDecimation's time (medians): %.2f "
              "(2 s where vtkQuadricDecimation takes 1.7 s: %.2f)\n",
    Median(remeshing[0].Seconds) / Median(simplification[1].Seconds),
    2.0 / 1.7);
  return 0;
}
