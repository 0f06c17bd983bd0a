#include "vtkRAContourEditor.h"

#include "vtkRAContourSchema.h"
#include "vtkRAContoursToLabelMap.h"
#include "vtkRALabelMapToContours.h"

#include "vtkBoundedPlanePointPlacer.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkContourWidget.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkImageProperty.h"
#include "vtkImageSlice.h"
#include "vtkImageSliceMapper.h"
#include "vtkIntArray.h"
#include "vtkLinearContourLineInterpolator.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkOrientedGlyphContourRepresentation.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

vtkStandardNewMacro(vtkRAContourEditor);

namespace
{
using Point = std::array<double, 2>;
using Loop = std::vector<Point>;
using SliceLoops = std::vector<Loop>;

/// Keeps at most about \a most nodes of a loop (evenly), so that it stays editable by hand.
Loop Thin(const Loop& loop, std::size_t most)
{
  if (loop.size() <= most)
  {
    return loop;
  }
  Loop out;
  const double step = static_cast<double>(loop.size()) / most;
  for (double i = 0; i < loop.size(); i += step)
  {
    out.push_back(loop[static_cast<std::size_t>(i)]);
  }
  return out;
}

bool Same(const SliceLoops& a, const SliceLoops& b)
{
  if (a.size() != b.size())
  {
    return false;
  }
  for (std::size_t l = 0; l < a.size(); ++l)
  {
    if (a[l].size() != b[l].size())
    {
      return false;
    }
    for (std::size_t p = 0; p < a[l].size(); ++p)
    {
      if (std::abs(a[l][p][0] - b[l][p][0]) > 1e-6 || std::abs(a[l][p][1] - b[l][p][1]) > 1e-6)
      {
        return false;
      }
    }
  }
  return true;
}
}

struct vtkRAContourEditor::Internals
{
  vtkSmartPointer<vtkImageData> Image, Labels, Local;
  double Origin[3] = { 0, 0, 0 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 }; // row major, LPS = O + D (local - O)
  std::map<int, SliceLoops> Original, Edited;
  SliceLoops Shown; // what the widgets were given on the current slice
  int Slice = 0;
  int Slices = 0;
  vtkSmartPointer<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkImageSliceMapper> Mapper;
  vtkNew<vtkImageSlice> ImageSlice;
  std::vector<vtkSmartPointer<vtkContourWidget>> Widgets;
  vtkNew<vtkCallbackCommand> KeyObserver;
  unsigned long KeyTag = 0;

  double SliceZ(int k) const { return this->Origin[2] + k * this->Local->GetSpacing()[2]; }

  void ToLocal(const double lps[3], double local[3]) const
  {
    const double d[3] = {
      lps[0] - this->Origin[0], lps[1] - this->Origin[1], lps[2] - this->Origin[2]
    };
    for (int r = 0; r < 3; ++r)
    {
      local[r] = this->Origin[r];
      for (int c = 0; c < 3; ++c)
      {
        local[r] += this->Direction[3 * c + r] * d[c];
      }
    }
  }

  void ToLPS(const double local[3], double lps[3]) const
  {
    const double d[3] = {
      local[0] - this->Origin[0], local[1] - this->Origin[1], local[2] - this->Origin[2]
    };
    for (int r = 0; r < 3; ++r)
    {
      lps[r] = this->Origin[r];
      for (int c = 0; c < 3; ++c)
      {
        lps[r] += this->Direction[3 * r + c] * d[c];
      }
    }
  }

  /// The loops the widgets hold now (those with at least 3 nodes).
  SliceLoops FromWidgets() const
  {
    SliceLoops loops;
    for (const auto& widget : this->Widgets)
    {
      auto* rep = vtkContourRepresentation::SafeDownCast(widget->GetRepresentation());
      if (!rep || rep->GetNumberOfNodes() < 3)
      {
        continue;
      }
      Loop loop;
      for (int n = 0; n < rep->GetNumberOfNodes(); ++n)
      {
        double x[3];
        rep->GetNthNodeWorldPosition(n, x);
        loop.push_back({ x[0], x[1] });
      }
      loops.push_back(loop);
    }
    return loops;
  }

  /// Records the current slice as edited when its widgets changed.
  void Commit()
  {
    if (this->Widgets.empty())
    {
      return;
    }
    const SliceLoops now = this->FromWidgets();
    if (!Same(now, this->Shown))
    {
      this->Edited[this->Slice] = now;
      this->Shown = now;
    }
  }

  void ClearWidgets()
  {
    for (auto& widget : this->Widgets)
    {
      widget->Off();
      widget->SetInteractor(nullptr);
    }
    this->Widgets.clear();
  }

  vtkSmartPointer<vtkContourWidget> MakeWidget(double z)
  {
    vtkNew<vtkOrientedGlyphContourRepresentation> rep;
    vtkNew<vtkLinearContourLineInterpolator> interpolator;
    rep->SetLineInterpolator(interpolator);
    vtkNew<vtkBoundedPlanePointPlacer> placer;
    placer->SetProjectionNormalToZAxis();
    placer->SetProjectionPosition(z);
    rep->SetPointPlacer(placer);
    rep->GetLinesProperty()->SetColor(1.0, 0.8, 0.1);
    rep->GetLinesProperty()->SetLineWidth(2);
    rep->GetProperty()->SetColor(0.2, 0.9, 0.3);
    rep->GetActiveProperty()->SetColor(1.0, 0.2, 0.2);
    auto widget = vtkSmartPointer<vtkContourWidget>::New();
    widget->SetInteractor(this->Interactor);
    widget->SetRepresentation(rep);
    widget->On();
    return widget;
  }

  void Show(int k)
  {
    this->Commit();
    this->ClearWidgets();
    this->Slice = std::max(0, std::min(this->Slices - 1, k));
    this->Mapper->SetSliceNumber(this->Slice);
    const double z = this->SliceZ(this->Slice);
    auto edited = this->Edited.find(this->Slice);
    auto original = this->Original.find(this->Slice);
    this->Shown = edited != this->Edited.end()
      ? edited->second
      : (original != this->Original.end() ? original->second : SliceLoops());
    for (const Loop& loop : this->Shown)
    {
      vtkNew<vtkPoints> points;
      vtkNew<vtkCellArray> line;
      line->InsertNextCell(static_cast<vtkIdType>(loop.size() + 1));
      for (const Point& p : loop)
      {
        line->InsertCellPoint(points->InsertNextPoint(p[0], p[1], z));
      }
      line->InsertCellPoint(0);
      vtkNew<vtkPolyData> pd;
      pd->SetPoints(points);
      pd->SetLines(line);
      auto widget = this->MakeWidget(z);
      widget->Initialize(pd, 1);
      this->Widgets.push_back(widget);
    }
    // A slice without a contour gets one empty widget, ready to draw in.
    if (this->Shown.empty())
    {
      this->Widgets.push_back(this->MakeWidget(z));
    }
    // The widgets read their nodes back from the placer: keep what they hold as the baseline.
    this->Shown = this->FromWidgets();
    // Camera on the slice; the image's patient axes as the screen's (L to the right, A up).
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    double focal[3];
    camera->GetFocalPoint(focal);
    focal[2] = z;
    double direction[3];
    camera->GetDirectionOfProjection(direction);
    camera->SetFocalPoint(focal);
    camera->SetPosition(focal[0] - 1000 * direction[0],
      focal[1] - 1000 * direction[1],
      focal[2] - 1000 * direction[2]);
    this->Renderer->ResetCameraClippingRange();
    if (this->Interactor->GetRenderWindow())
    {
      this->Interactor->GetRenderWindow()->Render();
    }
  }

  static void OnKey(vtkObject* caller, unsigned long, void* clientData, void*)
  {
    auto* self = static_cast<vtkRAContourEditor*>(clientData);
    auto* interactor = vtkRenderWindowInteractor::SafeDownCast(caller);
    const std::string key = interactor->GetKeySym() ? interactor->GetKeySym() : "";
    if (key == "Up" || key == "Prior")
    {
      self->ShowSlice(self->GetSlice() + 1);
    }
    else if (key == "Down" || key == "Next")
    {
      self->ShowSlice(self->GetSlice() - 1);
    }
    else if (key == "s")
    {
      self->Impl->Commit();
      self->InvokeEvent(vtkRAContourEditor::SaveEvent);
    }
  }
};

vtkRAContourEditor::vtkRAContourEditor()
  : Impl(new Internals)
{
}

vtkRAContourEditor::~vtkRAContourEditor()
{
  this->Impl->ClearWidgets();
  if (this->Impl->Interactor && this->Impl->KeyTag)
  {
    this->Impl->Interactor->RemoveObserver(this->Impl->KeyTag);
  }
}

void vtkRAContourEditor::SetImage(vtkImageData* image)
{
  this->Impl->Image = image;
  this->Modified();
}

void vtkRAContourEditor::SetLabels(vtkImageData* labels)
{
  this->Impl->Labels = labels;
  this->Modified();
}

vtkRenderer* vtkRAContourEditor::GetRenderer() const
{
  return this->Impl->Renderer;
}

bool vtkRAContourEditor::Initialize(vtkRenderWindowInteractor* interactor, int slice)
{
  Internals& d = *this->Impl;
  if (!interactor || !interactor->GetRenderWindow())
  {
    vtkErrorMacro("Initialize needs an interactor with a render window.");
    return false;
  }
  if (!d.Image || !d.Labels || !d.Image->GetPointData()->GetScalars() ||
    !d.Labels->GetPointData()->GetScalars())
  {
    vtkErrorMacro("Set an image and a label map with voxel values first.");
    return false;
  }
  int dims[3], labelDims[3];
  d.Image->GetDimensions(dims);
  d.Labels->GetDimensions(labelDims);
  if (!std::equal(dims, dims + 3, labelDims))
  {
    vtkErrorMacro("The label map's grid (" << labelDims[0] << " x " << labelDims[1] << " x "
                                           << labelDims[2] << ") is not the image's (" << dims[0]
                                           << " x " << dims[1] << " x " << dims[2] << ").");
    return false;
  }
  d.Interactor = interactor;
  d.Slices = dims[2];
  d.Image->GetOrigin(d.Origin);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      d.Direction[3 * r + c] = d.Image->GetDirectionMatrix()->GetElement(r, c);
    }
  }
  d.Local = vtkSmartPointer<vtkImageData>::New();
  d.Local->ShallowCopy(d.Image);
  d.Local->SetDirectionMatrix(1, 0, 0, 0, 1, 0, 0, 0, 1);

  // The label's contours, per slice, in the local frame.
  vtkNew<vtkRALabelMapToContours> contours;
  contours->SetInputData(d.Labels);
  contours->SetLabel(this->Label);
  contours->Update();
  vtkPolyData* loops = contours->GetOutput();
  vtkDataArray* sliceIndex = loops->GetCellData()->GetArray(vtkRAContourSchema::SliceIndex);
  d.Original.clear();
  d.Edited.clear();
  std::map<int, std::size_t> area;
  if (sliceIndex)
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    vtkIdType cell = 0;
    vtkCellArray* lines = loops->GetLines();
    for (lines->InitTraversal(); lines->GetNextCell(n, ids); ++cell)
    {
      const int k = static_cast<int>(sliceIndex->GetTuple1(cell));
      Loop loop;
      for (vtkIdType p = 0; p + 1 < n; ++p) // the last id repeats the first
      {
        double lps[3], local[3];
        loops->GetPoint(ids[p], lps);
        d.ToLocal(lps, local);
        loop.push_back({ local[0], local[1] });
      }
      area[k] += loop.size();
      d.Original[k].push_back(Thin(loop, 48));
    }
  }

  d.Mapper->SetInputData(d.Local);
  d.Mapper->SliceAtFocalPointOff();
  d.Mapper->SliceFacesCameraOff();
  d.Mapper->SetOrientationToZ();
  d.ImageSlice->SetMapper(d.Mapper);
  d.ImageSlice->GetProperty()->SetColorWindow(this->ColorWindow);
  d.ImageSlice->GetProperty()->SetColorLevel(this->ColorLevel);
  d.ImageSlice->GetProperty()->SetInterpolationTypeToNearest();
  d.Renderer->AddViewProp(d.ImageSlice);
  d.Renderer->SetBackground(0.05, 0.05, 0.08);
  interactor->GetRenderWindow()->AddRenderer(d.Renderer);

  // Screen axes: patient left to the right, anterior up (radiological), when the image's axes
  // allow it with the view along its k axis.
  vtkCamera* camera = d.Renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  double right[3], up[3];
  for (int r = 0; r < 3; ++r)
  {
    right[r] = d.Direction[3 * 0 + r]; // local image of LPS +x (L)
    up[r] = -d.Direction[3 * 1 + r];   // local image of LPS -y (A)
  }
  double view[3] = { up[1] * right[2] - up[2] * right[1],
    up[2] * right[0] - up[0] * right[2],
    up[0] * right[1] - up[1] * right[0] };
  if (std::abs(view[2]) < 0.9)
  {
    view[0] = view[1] = 0;
    view[2] = 1;
    up[0] = 0;
    up[1] = -1;
    up[2] = 0;
  }
  double bounds[6];
  d.Local->GetBounds(bounds);
  const double centre[3] = {
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])
  };
  camera->SetFocalPoint(centre);
  camera->SetPosition(
    centre[0] - 1000 * view[0], centre[1] - 1000 * view[1], centre[2] - 1000 * view[2]);
  camera->SetViewUp(up);
  camera->SetParallelScale(0.5 * std::max(bounds[1] - bounds[0], bounds[3] - bounds[2]));

  d.KeyObserver->SetCallback(&Internals::OnKey);
  d.KeyObserver->SetClientData(this);
  d.KeyTag = interactor->AddObserver(vtkCommand::KeyPressEvent, d.KeyObserver, 1.0);

  int start = slice;
  if (start < 0)
  {
    start = dims[2] / 2;
    std::size_t most = 0;
    for (const auto& s : area)
    {
      if (s.second > most)
      {
        most = s.second;
        start = s.first;
      }
    }
  }
  d.Show(start);
  return true;
}

void vtkRAContourEditor::ShowSlice(int k)
{
  if (this->Impl->Interactor)
  {
    this->Impl->Show(k);
  }
}

int vtkRAContourEditor::GetSlice() const
{
  return this->Impl->Slice;
}

int vtkRAContourEditor::GetNumberOfContourWidgets() const
{
  return static_cast<int>(this->Impl->Widgets.size());
}

vtkContourWidget* vtkRAContourEditor::GetContourWidget(int i) const
{
  return i >= 0 && i < this->GetNumberOfContourWidgets() ? this->Impl->Widgets[i].Get() : nullptr;
}

int vtkRAContourEditor::GetNumberOfEditedSlices()
{
  this->Impl->Commit();
  return static_cast<int>(this->Impl->Edited.size());
}

vtkSmartPointer<vtkPolyData> vtkRAContourEditor::GetEditedContours()
{
  Internals& d = *this->Impl;
  d.Commit();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  const auto sliceIndex = vtkRAContourSchema::NewSliceIndexArray();
  const auto slicePosition = vtkRAContourSchema::NewSlicePositionArray();
  double normal[3];
  const double k0[3] = { d.Origin[0], d.Origin[1], d.Origin[2] };
  const double k1[3] = { d.Origin[0], d.Origin[1], d.Origin[2] + 1 };
  double n0[3], n1[3];
  d.ToLPS(k0, n0);
  d.ToLPS(k1, n1);
  for (int a = 0; a < 3; ++a)
  {
    normal[a] = n1[a] - n0[a];
  }
  for (const auto& slice : d.Edited)
  {
    const double z = d.SliceZ(slice.first);
    for (const Loop& loop : slice.second)
    {
      const vtkIdType first = points->GetNumberOfPoints();
      lines->InsertNextCell(static_cast<vtkIdType>(loop.size() + 1));
      double position = 0;
      for (const Point& p : loop)
      {
        const double local[3] = { p[0], p[1], z };
        double lps[3];
        d.ToLPS(local, lps);
        position = lps[0] * normal[0] + lps[1] * normal[1] + lps[2] * normal[2];
        lines->InsertCellPoint(points->InsertNextPoint(lps));
      }
      lines->InsertCellPoint(first);
      sliceIndex->InsertNextValue(slice.first);
      slicePosition->InsertNextValue(position);
    }
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetLines(lines);
  out->GetCellData()->AddArray(sliceIndex);
  out->GetCellData()->AddArray(slicePosition);
  vtkRAContourSchema::AddSliceNormal(out->GetFieldData(), normal);
  vtkRAContourSchema::AddLabel(out->GetFieldData(), this->Label);
  // Slices whose every contour was deleted: the organ is not there.
  vtkNew<vtkIntArray> cleared;
  cleared->SetName("ClearedSlices");
  for (const auto& slice : d.Edited)
  {
    if (slice.second.empty())
    {
      cleared->InsertNextValue(slice.first);
    }
  }
  out->GetFieldData()->AddArray(cleared);
  return out;
}

vtkSmartPointer<vtkImageData> vtkRAContourEditor::GetCorrectedLabels()
{
  vtkNew<vtkRAContoursToLabelMap> writer;
  writer->SetInputData(this->Impl->Labels);
  writer->SetContoursData(this->GetEditedContours());
  writer->SetLabel(this->Label);
  writer->Update();
  return writer->GetOutput();
}

void vtkRAContourEditor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Label: " << this->Label << "\n";
  os << indent << "ColorWindow: " << this->ColorWindow << "\n";
  os << indent << "ColorLevel: " << this->ColorLevel << "\n";
  os << indent << "Slice: " << this->Impl->Slice << "\n";
  os << indent << "EditedSlices: " << this->Impl->Edited.size() << "\n";
}
