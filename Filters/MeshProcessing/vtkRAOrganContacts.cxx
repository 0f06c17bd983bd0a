#include "vtkRAOrganContacts.h"

#include "RAOrganContacts.h"

#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTypeInt64Array.h"
#include "vtkVariant.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>

vtkStandardNewMacro(vtkRAOrganContacts);

namespace
{
struct Organ
{
  std::string Name;
  int Label = -1;
  vtkPolyData* Input = nullptr;
  ra::SurfaceMesh Mesh;
};

/// The triangles of \a input as they are (no merging: the output keeps the input's points).
std::string ImportTriangles(vtkPolyData* input, ra::SurfaceMesh& mesh)
{
  if (input->GetNumberOfPolys() == 0 || input->GetNumberOfPolys() != input->GetNumberOfCells())
  {
    return "has no triangles, or cells other than triangles";
  }
  const vtkIdType np = input->GetNumberOfPoints();
  mesh.Points.resize(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      return "has NaN or infinite coordinates";
    }
    mesh.Points[i] = { p[0], p[1], p[2] };
  }
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = input->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    if (n != 3)
    {
      return "has polygons other than triangles";
    }
    mesh.Triangles.push_back(
      { static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
  }
  return "";
}

/// Centres of the voxel faces between two labels, by label pair (smaller value first).
std::map<std::pair<int, int>, std::vector<ra::Vec3>> SharedFaces(vtkImageData* labels)
{
  std::map<std::pair<int, int>, std::vector<ra::Vec3>> faces;
  vtkDataArray* scalars = labels ? labels->GetPointData()->GetScalars() : nullptr;
  if (!scalars)
  {
    return faces;
  }
  int dims[3];
  labels->GetDimensions(dims);
  auto at = [&](int i, int j, int k)
  {
    return static_cast<int>(scalars->GetTuple1(
      i + static_cast<vtkIdType>(dims[0]) * (j + static_cast<vtkIdType>(dims[1]) * k)));
  };
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        const int a = at(i, j, k);
        if (a == 0)
        {
          continue;
        }
        const int step[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
        for (const auto& s : step)
        {
          const int ni = i + s[0], nj = j + s[1], nk = k + s[2];
          if (ni >= dims[0] || nj >= dims[1] || nk >= dims[2])
          {
            continue;
          }
          const int b = at(ni, nj, nk);
          if (b == 0 || b == a)
          {
            continue;
          }
          double xyz[3];
          labels->TransformContinuousIndexToPhysicalPoint(
            i + 0.5 * s[0], j + 0.5 * s[1], k + 0.5 * s[2], xyz);
          faces[{ std::min(a, b), std::max(a, b) }].push_back({ xyz[0], xyz[1], xyz[2] });
        }
      }
  return faces;
}

double LargestMove(const std::vector<ra::Vec3>& before, const std::vector<ra::Vec3>& after)
{
  double move = 0;
  for (size_t i = 0; i < before.size(); ++i)
  {
    move = std::max(move, ra::Distance(before[i], after[i]));
  }
  return move;
}

/// The organs of \a input (names from the block metadata, labels from a "Label" field array);
/// the empty string, or what is wrong with one.
std::string ImportOrgans(vtkMultiBlockDataSet* input, std::vector<Organ>& organs)
{
  for (unsigned int b = 0; b < input->GetNumberOfBlocks(); ++b)
  {
    vtkPolyData* block = vtkPolyData::SafeDownCast(input->GetBlock(b));
    std::string name = "block " + std::to_string(b);
    if (input->HasMetaData(b) && input->GetMetaData(b)->Has(vtkCompositeDataSet::NAME()))
    {
      name = input->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
    }
    if (!block)
    {
      return "organ " + name + " is not a surface (vtkPolyData)";
    }
    Organ organ;
    organ.Name = name;
    organ.Input = block;
    if (vtkDataArray* label = block->GetFieldData()->GetArray("Label"))
    {
      organ.Label = static_cast<int>(label->GetTuple1(0));
    }
    const std::string problem = ImportTriangles(block, organ.Mesh);
    if (!problem.empty())
    {
      return "organ " + name + " " + problem;
    }
    organs.push_back(std::move(organ));
  }
  return std::string();
}

/// One signed distance per organ serves all its pairs.
std::vector<std::unique_ptr<ra::SignedDistance>> Distances(const std::vector<ra::SurfaceMesh>& of)
{
  std::vector<std::unique_ptr<ra::SignedDistance>> d;
  for (const ra::SurfaceMesh& mesh : of)
  {
    d.push_back(std::make_unique<ra::SignedDistance>(mesh, ra::DistanceCell(mesh)));
  }
  return d;
}

/// The pairs of organs whose boxes overlap or whose labels touch (\a labelsTouch), and how they
/// meet.
std::vector<std::pair<size_t, size_t>> TouchingPairs(const std::vector<ra::SurfaceMesh>& meshes,
  const std::vector<std::unique_ptr<ra::SignedDistance>>& distances,
  const std::function<bool(size_t, size_t)>& labelsTouch,
  std::vector<ra::ContactMeasure>& measures)
{
  std::vector<std::pair<size_t, size_t>> pairs;
  std::vector<ra::Box> boxes;
  for (const ra::SurfaceMesh& mesh : meshes)
  {
    boxes.push_back(ra::BoxOf(mesh));
  }
  for (size_t i = 0; i < meshes.size(); ++i)
  {
    for (size_t j = i + 1; j < meshes.size(); ++j)
    {
      if (boxes[i].Overlaps(boxes[j]) || labelsTouch(i, j))
      {
        pairs.emplace_back(i, j);
        measures.push_back(ra::MeasureContact(meshes[i], *distances[i], meshes[j], *distances[j]));
      }
    }
  }
  return pairs;
}

/// The organ's input with its points moved to \a mesh's (normals dropped: they no longer fit).
vtkSmartPointer<vtkPolyData> MovedOrgan(const Organ& organ, const ra::SurfaceMesh& mesh)
{
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  moved->ShallowCopy(organ.Input);
  vtkNew<vtkPoints> points;
  points->SetDataType(organ.Input->GetPoints()->GetDataType());
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.Points.size()));
  for (size_t v = 0; v < mesh.Points.size(); ++v)
  {
    const ra::Vec3& p = mesh.Points[v];
    points->SetPoint(static_cast<vtkIdType>(v), p.X, p.Y, p.Z);
  }
  moved->SetPoints(points);
  vtkNew<vtkPointData> pointData;
  pointData->ShallowCopy(organ.Input->GetPointData());
  pointData->RemoveArray("Normals");
  pointData->SetNormals(nullptr);
  moved->GetPointData()->ShallowCopy(pointData);
  return moved;
}

/// The contacts as a table, a row each.
void FillContactsTable(const std::vector<vtkRAOrganContacts::Contact>& contacts, vtkTable* table)
{
  vtkNew<vtkStringArray> organA, organB;
  organA->SetName("OrganA");
  organB->SetName("OrganB");
  table->AddColumn(organA);
  table->AddColumn(organB);
  const char* counts[] = { "CrossingBefore",
    "AInsideBBefore",
    "BInsideABefore",
    "CrossingAfter",
    "AInsideBAfter",
    "BInsideAAfter",
    "SharedPoints" };
  const char* lengths[] = {
    "DepthBefore", "DepthAfter", "GapMean", "GapP95", "GapMaximum", "MoveA", "MoveB"
  };
  for (const char* name : counts)
  {
    vtkNew<vtkTypeInt64Array> a;
    a->SetName(name);
    table->AddColumn(a);
  }
  for (const char* name : lengths)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    table->AddColumn(a);
  }
  table->SetNumberOfRows(static_cast<vtkIdType>(contacts.size()));
  for (vtkIdType r = 0; r < static_cast<vtkIdType>(contacts.size()); ++r)
  {
    const vtkRAOrganContacts::Contact& c = contacts[r];
    organA->SetValue(r, c.OrganA);
    organB->SetValue(r, c.OrganB);
    const long long countValues[] = { c.CrossingBefore,
      c.AInsideBBefore,
      c.BInsideABefore,
      c.CrossingAfter,
      c.AInsideBAfter,
      c.BInsideAAfter,
      c.SharedPoints };
    const double lengthValues[] = {
      c.DepthBefore, c.DepthAfter, c.GapMean, c.GapP95, c.GapMaximum, c.MoveA, c.MoveB
    };
    for (int k = 0; k < 7; ++k)
    {
      table->GetColumnByName(counts[k])->SetVariantValue(r, vtkVariant(countValues[k]));
      table->GetColumnByName(lengths[k])->SetVariantValue(r, vtkVariant(lengthValues[k]));
    }
  }
}
} // namespace

vtkRAOrganContacts::vtkRAOrganContacts()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

void vtkRAOrganContacts::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Separate: " << this->Separate << "\n";
  os << indent << "Clearance: " << this->Clearance << "\n";
  os << indent << "MaximumRounds: " << this->MaximumRounds << "\n";
  os << indent << "Separated: " << this->Separated << "\n";
  os << indent << "Contacts: " << this->Contacts.size() << "\n";
}

vtkDataObject* vtkRAOrganContacts::GetContactsOutput()
{
  return this->GetOutputDataObject(1);
}

int vtkRAOrganContacts::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkRAOrganContacts::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkMultiBlockDataSet" : "vtkTable");
  return 1;
}

int vtkRAOrganContacts::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* input = vtkMultiBlockDataSet::GetData(inputVector[0]);
  vtkImageData* labels = vtkImageData::GetData(inputVector[1]);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  this->Contacts.clear();
  this->Separated = false;
  if (!input || !output || !table)
  {
    vtkErrorMacro(<< "needs a multiblock of organ surfaces");
    return 0;
  }

  std::vector<Organ> organs;
  const std::string problem = ImportOrgans(input, organs);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return 0;
  }

  std::vector<ra::SurfaceMesh> meshes;
  for (const Organ& organ : organs)
  {
    meshes.push_back(organ.Mesh);
  }
  const auto shared = SharedFaces(labels);
  auto sharedOf = [&](size_t i, size_t j) -> const std::vector<ra::Vec3>*
  {
    if (organs[i].Label < 0 || organs[j].Label < 0)
    {
      return nullptr;
    }
    const auto found = shared.find(
      { std::min(organs[i].Label, organs[j].Label), std::max(organs[i].Label, organs[j].Label) });
    return found != shared.end() ? &found->second : nullptr;
  };
  const auto distanceBefore = Distances(meshes);
  std::vector<ra::ContactMeasure> before;
  const std::vector<std::pair<size_t, size_t>> pairs = TouchingPairs(
    meshes, distanceBefore, [&](size_t i, size_t j) { return sharedOf(i, j) != nullptr; }, before);
  this->UpdateProgress(0.1);

  bool separated = true;
  if (this->Separate)
  {
    ra::SeparationTuning tuning;
    tuning.Clearance = this->Clearance;
    tuning.MaximumRounds = this->MaximumRounds;
    std::vector<ra::SharedBoundary> boundaries;
    if (labels)
    {
      const double* spacing = labels->GetSpacing();
      const double voxel = std::max({ spacing[0], spacing[1], spacing[2] });
      tuning.GapReach = voxel;
      tuning.GapLeft = 0.25 * voxel;
      tuning.BoundaryLeft = 0.1 * voxel;
      for (const auto& [i, j] : pairs)
      {
        if (const std::vector<ra::Vec3>* points = sharedOf(i, j))
        {
          boundaries.push_back({ i, j, *points });
        }
      }
    }
    separated = ra::SeparateOrgans(
      meshes, boundaries, tuning, [this](double f) { this->UpdateProgress(0.1 + 0.7 * f); });
  }

  const auto distanceAfter =
    this->Separate ? Distances(meshes) : std::vector<std::unique_ptr<ra::SignedDistance>>();
  for (size_t p = 0; p < pairs.size(); ++p)
  {
    const auto [i, j] = pairs[p];
    const ra::ContactMeasure after = this->Separate
      ? ra::MeasureContact(meshes[i], *distanceAfter[i], meshes[j], *distanceAfter[j])
      : before[p];
    Contact c;
    c.OrganA = organs[i].Name;
    c.OrganB = organs[j].Name;
    c.CrossingBefore = static_cast<long long>(before[p].CrossingPairs);
    c.AInsideBBefore = static_cast<long long>(before[p].AInsideB);
    c.BInsideABefore = static_cast<long long>(before[p].BInsideA);
    c.DepthBefore = before[p].MaximumDepth;
    c.CrossingAfter = static_cast<long long>(after.CrossingPairs);
    c.AInsideBAfter = static_cast<long long>(after.AInsideB);
    c.BInsideAAfter = static_cast<long long>(after.BInsideA);
    c.DepthAfter = after.MaximumDepth;
    separated = separated && after.CrossingPairs == 0 && after.AInsideB == 0 && after.BInsideA == 0;
    if (const std::vector<ra::Vec3>* points = sharedOf(i, j))
    {
      const ra::GapMeasure gap = ra::MeasureGap(meshes[i], meshes[j], *points);
      c.SharedPoints = static_cast<long long>(gap.Points);
      c.GapMean = gap.Mean;
      c.GapP95 = gap.P95;
      c.GapMaximum = gap.Maximum;
    }
    c.MoveA = LargestMove(organs[i].Mesh.Points, meshes[i].Points);
    c.MoveB = LargestMove(organs[j].Mesh.Points, meshes[j].Points);
    const bool meet = c.CrossingBefore + c.AInsideBBefore + c.BInsideABefore + c.SharedPoints > 0;
    if (meet)
    {
      this->Contacts.push_back(c);
    }
  }
  this->Separated = separated;
  if (this->Separate && !separated)
  {
    vtkWarningMacro(<< "some organs still cross after the separation (see the contacts table)");
  }
  this->UpdateProgress(0.95);

  output->SetNumberOfBlocks(static_cast<unsigned int>(organs.size()));
  for (size_t i = 0; i < organs.size(); ++i)
  {
    output->SetBlock(static_cast<unsigned int>(i), MovedOrgan(organs[i], meshes[i]));
    output->GetMetaData(static_cast<unsigned int>(i))
      ->Set(vtkCompositeDataSet::NAME(), organs[i].Name.c_str());
  }
  FillContactsTable(this->Contacts, table);
  this->UpdateProgress(1.0);
  return 1;
}
