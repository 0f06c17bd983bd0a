// Mesh processing (paper §5) beside the peers, in one run on the same input: a TotalSegmentator
// liver reconstructed at P_spacing 0.5 mm (about 180k faces).
//  - Simplification to 10% of the faces: vtkRAQuadricSimplification, vtkQuadricDecimation,
//    CGAL edge_collapse with Garland-Heckbert plane policies, and meshoptimizer's
//    meshopt_simplify (the speed limit to aim at; it does not keep the mesh closed).
//  - Remeshing to about 40k faces: vtkRAAdvancingFrontRemeshing (uniform, and graded by
//    curvature) and CGAL
//    PMP::isotropic_remeshing (3 iterations) at the same target edge length.
// Every output is measured with vtkRAMeshQuality against the input (Hausdorff and mean distance,
// angles, watertight, CGAL self-intersections).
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
#include "vtkQuadricDecimation.h"

#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <meshoptimizer.h>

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

double Seconds(const std::function<void()>& f)
{
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Report(const char* name, double seconds, vtkPolyData* mesh, vtkPolyData* reference)
{
  vtkNew<vtkRAMeshQuality> q;
  q->SetInputData(mesh);
  q->SetInputData(1, reference);
  q->Update();
  std::printf("  %-34s %8.3f s %8lld faces  angles [%5.1f, %5.1f]  Hausdorff %6.3f mm  mean "
              "%6.4f mm  watertight %d  self-intersections %lld\n",
    name,
    seconds,
    static_cast<long long>(q->GetNumberOfTriangles()),
    q->GetMinimumAngle(),
    q->GetMaximumAngle(),
    q->GetHausdorffDistance(),
    q->GetMeanDistance(),
    q->GetWatertight(),
    static_cast<long long>(q->GetSelfIntersections()));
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

  std::printf("Simplification to 10%% of the faces:\n");
  vtkNew<vtkRAQuadricSimplification> ours;
  ours->SetInputData(input);
  ours->SetTargetReduction(0.9);
  Report(
    "RapidAnatomy (quadric, manifold)", Seconds([&] { ours->Update(); }), ours->GetOutput(), input);
  vtkNew<vtkQuadricDecimation> vtk;
  vtk->SetInputData(input);
  vtk->SetTargetReduction(0.9);
  Report("vtkQuadricDecimation", Seconds([&] { vtk->Update(); }), vtk->GetOutput(), input);
  {
    Mesh mesh = ToCGAL(input);
    namespace SMS = CGAL::Surface_mesh_simplification;
    const double s = Seconds(
      [&]
      {
        // CGAL 5.5 counts edges: a closed mesh has 3/2 as many edges as faces.
        SMS::Count_stop_predicate<Mesh> stop(static_cast<std::size_t>(3 * faces / 20));
        SMS::GarlandHeckbert_plane_policies<Mesh, Kernel> policies(mesh);
        SMS::edge_collapse(mesh,
          stop,
          CGAL::parameters::get_cost(policies.get_cost()).get_placement(policies.get_placement()));
      });
    mesh.collect_garbage();
    Report("CGAL edge_collapse (GH plane)", s, FromCGAL(mesh), input);
  }
  {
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
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < faces; ++c)
    {
      input->GetCellPoints(c, ids);
      for (int k = 0; k < 3; ++k)
      {
        indices.push_back(static_cast<unsigned int>(ids->GetId(k)));
      }
    }
    std::vector<unsigned int> out(indices.size());
    size_t count = 0;
    const double s = Seconds(
      [&]
      {
        float error = 0;
        count = meshopt_simplify(out.data(),
          indices.data(),
          indices.size(),
          xyz.data(),
          input->GetNumberOfPoints(),
          3 * sizeof(float),
          indices.size() / 10,
          1.0f,
          0,
          &error);
      });
    vtkNew<vtkCellArray> polys;
    for (size_t i = 0; i + 2 < count; i += 3)
    {
      const vtkIdType t[3] = { out[i], out[i + 1], out[i + 2] };
      polys->InsertNextCell(3, t);
    }
    vtkNew<vtkPolyData> simplified;
    simplified->SetPoints(input->GetPoints());
    simplified->SetPolys(polys);
    Report("meshopt_simplify", s, simplified, input);
  }

  // Remeshing to about 40k faces: the edge length of 40k equilateral triangles of this area.
  vtkNew<vtkRAMeshQuality> area;
  area->SetInputData(input);
  area->ComputeSelfIntersectionsOff();
  area->Update();
  const double h = std::sqrt(4.0 * area->GetArea() / (std::sqrt(3.0) * 40000.0));
  std::printf("\nRemeshing to about 40k faces (edge length %.3f mm):\n", h);
  vtkNew<vtkRAAdvancingFrontRemeshing> remesh;
  remesh->SetInputData(input);
  remesh->SetTargetEdgeLength(h);
  Report("RapidAnatomy (advancing front)",
    Seconds([&] { remesh->Update(); }),
    remesh->GetOutput(),
    input);
  vtkNew<vtkRAAdvancingFrontRemeshing> graded;
  graded->SetInputData(input);
  graded->SetTargetEdgeLength(h);
  graded->GradeByCurvatureOn();
  Report("RapidAnatomy, graded by curvature",
    Seconds([&] { graded->Update(); }),
    graded->GetOutput(),
    input);
  {
    Mesh mesh = ToCGAL(input);
    const double s = Seconds(
      [&]
      {
        CGAL::Polygon_mesh_processing::isotropic_remeshing(
          CGAL::faces(mesh), h, mesh, CGAL::parameters::number_of_iterations(3));
      });
    mesh.collect_garbage();
    Report("CGAL isotropic_remeshing (3 it.)", s, FromCGAL(mesh), input);
  }
  return 0;
}
