/**
 * \class vtkRAMeshQuality
 * \brief Validity and shape measures of a triangle mesh: what the paper's Table 1 reports (angle
 * range) and what the pipeline promises (watertight, 2-manifold, consistently oriented, free of
 * self-intersections).
 *
 * The output is the input mesh with cell data "MinAngle", "MaxAngle" (degrees) and "AspectRatio"
 * (1 for an equilateral triangle), and the summary below as getters and as field data of the
 * same names (with "AngleHistogram": all corner angles in 10-degree bins). Self-intersections are
 * counted with CGAL, or the kernel's grid test (SelfIntersectionTest), as pairs of faces that
 * intersect other than along their shared edge or vertex, when the mesh is a valid 2-manifold;
 * then the cell data "SelfIntersecting" (1 for a
 * triangle of such a pair) marks them; otherwise the count is -1 (not computed).
 */
#ifndef vtkRAMeshQuality_h
#define vtkRAMeshQuality_h

#include "RapidAnatomyFiltersMeshProcessingModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <vector>

class RAPIDANATOMYFILTERSMESHPROCESSING_EXPORT vtkRAMeshQuality : public vtkPolyDataAlgorithm
{
public:
  static vtkRAMeshQuality* New();
  vtkTypeMacro(vtkRAMeshQuality, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Count self-intersections (the costly part). Default on.
  vtkSetMacro(ComputeSelfIntersections, bool);
  vtkGetMacro(ComputeSelfIntersections, bool);
  vtkBooleanMacro(ComputeSelfIntersections, bool);
  ///@}

  /// How self-intersections are counted: CGAL's Polygon_mesh_processing (the default, a check
  /// independent of this project's kernels), or the mesh-processing kernel's exact grid test
  /// (RASelfIntersections.h: the same answers, and the one the simplification and the remeshing
  /// rely on; about twice as fast on reconstructions, whose coplanar neighbours send CGAL's
  /// filter to exact arithmetic).
  enum SelfIntersectionTests
  {
    CGALTest = 0,
    GridTest = 1
  };
  ///@{
  /// The self-intersection test, one of SelfIntersectionTests. Default CGALTest.
  vtkSetClampMacro(SelfIntersectionTest, int, CGALTest, GridTest);
  vtkGetMacro(SelfIntersectionTest, int);
  void SetSelfIntersectionTestToCGAL() { this->SetSelfIntersectionTest(CGALTest); }
  void SetSelfIntersectionTestToGrid() { this->SetSelfIntersectionTest(GridTest); }
  ///@}

  ///@{
  /// Summary of the last update.
  vtkGetMacro(NumberOfTriangles, vtkIdType);
  vtkGetMacro(NumberOfVertices, vtkIdType);
  vtkGetMacro(MinimumAngle, double);
  vtkGetMacro(MaximumAngle, double);
  vtkGetMacro(BoundaryEdges, vtkIdType);
  vtkGetMacro(NonManifoldEdges, vtkIdType);
  vtkGetMacro(InconsistentEdges, vtkIdType);
  vtkGetMacro(DegenerateTriangles, vtkIdType);
  vtkGetMacro(SelfIntersections, vtkIdType);
  vtkGetMacro(NumberOfComponents, int);
  vtkGetMacro(Genus, int);
  vtkGetMacro(Volume, double);
  vtkGetMacro(Area, double);
  /// Mean angle between the normals of the two triangles at each edge, degrees: how rough the
  /// surface is at its own resolution (0 for a plane; slice terraces raise it).
  vtkGetMacro(MeanNormalDeviation, double);
  /// With a reference on port 1: symmetric mean and Hausdorff distance (mm); else -1.
  vtkGetMacro(MeanDistance, double);
  vtkGetMacro(HausdorffDistance, double);
  /// Every corner angle of every triangle, counted in 18 bins of 10 degrees.
  const std::vector<vtkIdType>& GetAngleHistogram() const { return this->AngleHistogram; }
  /// No boundary and no non-manifold edge.
  bool GetWatertight() const { return this->BoundaryEdges == 0 && this->NonManifoldEdges == 0; }
  /// Every edge is used once in each direction.
  bool GetConsistentlyOriented() const { return this->InconsistentEdges == 0; }
  ///@}

protected:
  vtkRAMeshQuality();
  ~vtkRAMeshQuality() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool ComputeSelfIntersections = true;
  int SelfIntersectionTest = CGALTest;
  vtkIdType NumberOfTriangles = 0;
  vtkIdType NumberOfVertices = 0;
  double MinimumAngle = 0.0;
  double MaximumAngle = 0.0;
  vtkIdType BoundaryEdges = 0;
  vtkIdType NonManifoldEdges = 0;
  vtkIdType InconsistentEdges = 0;
  vtkIdType DegenerateTriangles = 0;
  vtkIdType SelfIntersections = -1;
  int NumberOfComponents = 0;
  int Genus = 0;
  double Volume = 0.0;
  double Area = 0.0;
  double MeanNormalDeviation = 0.0;
  double MeanDistance = -1.0;
  double HausdorffDistance = -1.0;
  std::vector<vtkIdType> AngleHistogram;

private:
  vtkRAMeshQuality(const vtkRAMeshQuality&) = delete;
  void operator=(const vtkRAMeshQuality&) = delete;
};

#endif
