#include "vtkRALabelMapToContours.h"

#include "vtkRAContourSchema.h"
#include "vtkRAMarchingSquares.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <vector>

namespace
{
/// How far from the iso value a pixel's field is kept on its own side of the mask.
constexpr float TopologyMargin = 0.05f;

/// The columns and rows of a slice that hold \a label, and how many voxels.
struct SliceBox
{
  int I0 = 0, I1 = -1, J0 = 0, J1 = -1;
  size_t Count = 0;
};

template<typename T>
SliceBox FindLabel(const T* slice, int nx, int ny, double label)
{
  SliceBox box;
  box.I0 = nx;
  box.J0 = ny;
  for (int j = 0; j < ny; ++j)
  {
    const T* src = slice + static_cast<size_t>(j) * nx;
    for (int i = 0; i < nx; ++i)
    {
      if (static_cast<double>(src[i]) == label)
      {
        box.I0 = std::min(box.I0, i);
        box.I1 = std::max(box.I1, i);
        box.J0 = std::min(box.J0, j);
        box.J1 = std::max(box.J1, j);
        ++box.Count;
      }
    }
  }
  return box;
}

/// The mask of \a label over the window [x0, x0 + cw) x [y0, y0 + ch) of the slice padded by
/// \a pad (window coordinates include the padding; outside the slice is 0).
template<typename T>
void FillMask(const T* slice,
  int nx,
  int ny,
  double label,
  float* field,
  int x0,
  int y0,
  int cw,
  int ch,
  int pad)
{
  for (int y = 0; y < ch; ++y)
  {
    const int j = y0 + y - pad;
    float* dst = field + static_cast<size_t>(y) * cw;
    for (int x = 0; x < cw; ++x)
    {
      const int i = x0 + x - pad;
      dst[x] = i >= 0 && i < nx && j >= 0 && j < ny &&
          static_cast<double>(slice[static_cast<size_t>(j) * nx + i]) == label
        ? 1.0f
        : 0.0f;
    }
  }
}

/// Separable Gaussian blur of a w x h field in place (tmp: scratch of the same size).
void Blur(std::vector<float>& field, std::vector<float>& tmp, int w, int h, double sigma)
{
  const int r = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<float> kernel(2 * r + 1);
  double sum = 0.0;
  for (int t = -r; t <= r; ++t)
  {
    kernel[t + r] = static_cast<float>(std::exp(-0.5 * t * t / (sigma * sigma)));
    sum += kernel[t + r];
  }
  for (auto& v : kernel)
  {
    v = static_cast<float>(v / sum);
  }
  std::fill(tmp.begin(), tmp.end(), 0.0f);
  for (int j = 0; j < h; ++j)
  {
    for (int i = r; i < w - r; ++i)
    {
      const float* src = &field[static_cast<size_t>(j) * w + i - r];
      float acc = 0.0f;
      for (int t = 0; t <= 2 * r; ++t)
      {
        acc += kernel[t] * src[t];
      }
      tmp[static_cast<size_t>(j) * w + i] = acc;
    }
  }
  std::fill(field.begin(), field.end(), 0.0f);
  for (int j = r; j < h - r; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      float acc = 0.0f;
      for (int t = 0; t <= 2 * r; ++t)
      {
        acc += kernel[t] * tmp[static_cast<size_t>(j - r + t) * w + i];
      }
      field[static_cast<size_t>(j) * w + i] = acc;
    }
  }
}

/// Why a label map gives no contour of \a label: it is empty, or which labels it holds.
std::string NoLabelMessage(vtkDataArray* scalars, int label)
{
  std::set<double> present;
  const vtkIdType n = scalars->GetNumberOfTuples();
  for (vtkIdType v = 0; v < n && present.size() < 16; ++v)
  {
    const double value = scalars->GetComponent(v, 0);
    if (value != 0)
    {
      present.insert(value);
    }
  }
  if (present.empty())
  {
    return "The label map is empty: every voxel is 0.";
  }
  std::ostringstream message;
  message << "Label " << label << " is absent from the label map (labels present: ";
  for (double v : present)
  {
    message << (v == *present.begin() ? "" : ", ") << v;
  }
  message << (present.size() >= 16 ? ", ..." : "") << ").";
  return message.str();
}

/// The unit normal of the image's slices (the third column of its direction, from the cross
/// product of the first two).
void SliceNormal(vtkImageData* image, double normal[3])
{
  const double* d = image->GetDirectionMatrix()->GetData();
  normal[0] = d[3] * d[7] - d[6] * d[4];
  normal[1] = d[6] * d[1] - d[0] * d[7];
  normal[2] = d[0] * d[4] - d[3] * d[1];
  const double len =
    std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  for (int a = 0; a < 3; ++a)
  {
    normal[a] /= len;
  }
}
} // namespace

vtkStandardNewMacro(vtkRALabelMapToContours);

vtkRALabelMapToContours::vtkRALabelMapToContours() = default;

int vtkRALabelMapToContours::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkRALabelMapToContours::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfTuples() == 0)
  {
    vtkErrorMacro("The label map has no voxels.");
    return 0;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("The label map has " << scalars->GetNumberOfComponents()
                                       << " components per voxel; expected one label per voxel.");
    return 0;
  }
  int extent[6];
  image->GetExtent(extent);
  const int nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1,
            nz = extent[5] - extent[4] + 1;
  const double sigma = this->SmoothingSigma;
  const int blurRadius = sigma > 0 ? static_cast<int>(std::ceil(3.0 * sigma)) : 0;
  const int pad = blurRadius + 1;
  const int w = nx + 2 * pad, h = ny + 2 * pad;
  // Each slice is worked on in a window around its label only. The blur leaves a border of
  // blurRadius zeros and reaches blurRadius beyond the label: a window 2 * blurRadius + 1 wider
  // than the label on every side gives the very values, and loops, of the whole padded slice.
  const int margin = std::max(pad, 2 * blurRadius + 1);
  const double label = this->Label;
  const int type = scalars->GetDataType();
  const void* base = scalars->GetVoidPointer(0);
  const size_t sliceVoxels = static_cast<size_t>(nx) * ny;
  const size_t typeSize = scalars->GetDataTypeSize();

  std::vector<std::vector<vtkRAMarchingSquares::Loop>> loops(nz);
  std::vector<size_t> counts(nz, 0);
  // Slices in batches so that progress can be reported from this thread between them.
  const int batch = std::max(1, nz / 20);
  for (int k0 = 0; k0 < nz; k0 += batch)
  {
    const int k1 = std::min(nz, k0 + batch);
    vtkSMPTools::For(k0,
      k1,
      [&](vtkIdType begin, vtkIdType end)
      {
        std::vector<float> field, tmp, mask;
        for (vtkIdType k = begin; k < end; ++k)
        {
          const void* slice = static_cast<const char*>(base) + k * sliceVoxels * typeSize;
          SliceBox box;
          switch (type)
          {
            vtkTemplateMacro(box = FindLabel(static_cast<const VTK_TT*>(slice), nx, ny, label));
          }
          counts[k] = box.Count;
          if (box.Count == 0)
          {
            continue;
          }
          // The window in padded coordinates, within the padded slice.
          const int x0 = std::max(0, box.I0 + pad - margin);
          const int y0 = std::max(0, box.J0 + pad - margin);
          const int cw = std::min(w, box.I1 + pad + margin + 1) - x0;
          const int ch = std::min(h, box.J1 + pad + margin + 1) - y0;
          field.resize(static_cast<size_t>(cw) * ch);
          tmp.resize(field.size());
          switch (type)
          {
            vtkTemplateMacro(FillMask(
              static_cast<const VTK_TT*>(slice), nx, ny, label, field.data(), x0, y0, cw, ch, pad));
          }
          if (sigma > 0)
          {
            // The blur only moves crossings along grid edges: clamping it back to the mask's
            // side of the iso value at every pixel keeps the mask's topology exactly (no lost
            // one-pixel islands, no closed one-pixel gaps) while the boundary becomes sub-voxel.
            mask = field;
            Blur(field, tmp, cw, ch, sigma);
            for (size_t n = 0; n < field.size(); ++n)
            {
              field[n] = mask[n] > 0.5f ? std::max(field[n], 0.5f + TopologyMargin)
                                        : std::min(field[n], 0.5f - TopologyMargin);
            }
          }
          loops[k] = vtkRAMarchingSquares::Extract(field.data(), cw, ch, 0.5, x0, y0);
        }
      });
    this->UpdateProgress(0.9 * k1 / nz);
  }

  size_t total = 0;
  for (size_t c : counts)
  {
    total += c;
  }
  if (total == 0)
  {
    vtkErrorMacro(<< NoLabelMessage(scalars, this->Label));
    return 0;
  }

  double m[16];
  vtkMatrix4x4::DeepCopy(m, image->GetIndexToPhysicalMatrix());
  double normal[3];
  SliceNormal(image, normal);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  const auto sliceIndex = vtkRAContourSchema::NewSliceIndexArray();
  const auto slicePosition = vtkRAContourSchema::NewSlicePositionArray();
  for (int k = 0; k < nz; ++k)
  {
    for (const auto& loop : loops[k])
    {
      const vtkIdType first = points->GetNumberOfPoints();
      lines->InsertNextCell(static_cast<vtkIdType>(loop.size() + 1));
      double position = 0.0;
      for (const auto& p : loop)
      {
        const double ijk[3] = {
          p[0] - pad + extent[0], p[1] - pad + extent[2], static_cast<double>(k + extent[4])
        };
        double xyz[3];
        for (int r = 0; r < 3; ++r)
        {
          xyz[r] = m[4 * r] * ijk[0] + m[4 * r + 1] * ijk[1] + m[4 * r + 2] * ijk[2] + m[4 * r + 3];
        }
        position = xyz[0] * normal[0] + xyz[1] * normal[1] + xyz[2] * normal[2];
        lines->InsertCellPoint(points->InsertNextPoint(xyz));
      }
      lines->InsertCellPoint(first);
      sliceIndex->InsertNextValue(k + extent[4]);
      slicePosition->InsertNextValue(position);
    }
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(sliceIndex);
  output->GetCellData()->AddArray(slicePosition);
  vtkRAContourSchema::AddSliceNormal(output->GetFieldData(), normal);
  vtkRAContourSchema::AddLabel(output->GetFieldData(), this->Label);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRALabelMapToContours::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Label: " << this->Label << "\n";
  os << indent << "SmoothingSigma: " << this->SmoothingSigma << "\n";
}
