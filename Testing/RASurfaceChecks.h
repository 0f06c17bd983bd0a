// Assertions on reconstructed surfaces shared by the reconstruction tests.
#ifndef RASurfaceChecks_h
#define RASurfaceChecks_h

#include "RATestSupport.h"

#include "vtkRALabelMapToContours.h"
#include "vtkRAMeshQuality.h"
#include "vtkRAPlanarContoursToSurface.h"

namespace ratest
{
struct Reconstruction
{
  vtkSmartPointer<vtkPolyData> Surface;
  std::vector<std::string> Errors, Warnings;
  double Spacing = 0;
};

/// The planar contours of one label (vtkRALabelMapToContours with its defaults).
inline vtkSmartPointer<vtkPolyData> LabelContours(vtkImageData* labels, int label)
{
  vtkNew<vtkRALabelMapToContours> contours;
  contours->SetInputData(labels);
  contours->SetLabel(label);
  contours->Update();
  return contours->GetOutput();
}

inline Reconstruction Reconstruct(vtkPolyData* contours, double spacing = 0.0)
{
  vtkNew<vtkRAPlanarContoursToSurface> filter;
  vtkNew<MessageLog> log;
  log->Watch(filter);
  filter->SetInputData(contours);
  filter->SetPointSpacing(spacing);
  filter->Update();
  return { filter->GetOutput(), log->Errors, log->Warnings, filter->GetEffectivePointSpacing() };
}

/// Closed, 2-manifold, consistently and outward oriented, no self-intersection (CGAL).
inline void ExpectValidClosedSurface(vtkPolyData* surface, const std::string& what, int genus = -1)
{
  vtkNew<vtkRAMeshQuality> quality;
  quality->SetInputData(surface);
  quality->Update();
  EXPECT_GT(quality->GetNumberOfTriangles(), 0) << what;
  EXPECT_EQ(quality->GetBoundaryEdges(), 0) << what << ": boundary edges (holes)";
  EXPECT_EQ(quality->GetNonManifoldEdges(), 0) << what << ": non-manifold edges";
  EXPECT_EQ(quality->GetInconsistentEdges(), 0) << what << ": inconsistent orientation";
  EXPECT_EQ(quality->GetSelfIntersections(), 0) << what << ": self-intersections";
  EXPECT_GT(quality->GetVolume(), 0.0) << what << ": normals must point outward";
  if (genus >= 0)
  {
    EXPECT_EQ(quality->GetGenus(), genus) << what;
  }
}
}

#endif
