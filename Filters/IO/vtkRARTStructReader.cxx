#include "vtkRARTStructReader.h"
#include "RADicomScreen.h"

#include "vtkRAContourSchema.h"
#include "vtkRADicomText.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <gdcmReader.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmTag.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

namespace
{
const char* const RTStructStorageUID = "1.2.840.10008.5.1.4.1.1.481.3";

struct Contour
{
  std::vector<std::array<double, 3>> Points;
  double Position = 0.0;
  int SliceIndex = 0;
};

struct ROI
{
  int Number = -1;
  std::string Name;
  std::vector<Contour> Contours; // usable closed planar contours only
  std::array<double, 3> Normal{ 0.0, 0.0, 1.0 };
  int SliceCount = 0;
  int Skipped = 0; // contours that were not CLOSED_PLANAR or had < 3 points
};

std::string Trim(std::string s)
{
  const char* space = " \t\r\n";
  s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
  const auto b = s.find_first_not_of(space);
  if (b == std::string::npos)
  {
    return std::string();
  }
  return s.substr(b, s.find_last_not_of(space) - b + 1);
}

std::string GetString(const gdcm::DataSet& ds, const gdcm::Tag& tag)
{
  if (!ds.FindDataElement(tag))
  {
    return std::string();
  }
  const gdcm::ByteValue* bv = ds.GetDataElement(tag).GetByteValue();
  return bv ? Trim(std::string(bv->GetPointer(), bv->GetLength())) : std::string();
}

gdcm::SmartPointer<gdcm::SequenceOfItems> GetSequence(const gdcm::DataSet& ds, const gdcm::Tag& tag)
{
  if (!ds.FindDataElement(tag))
  {
    return nullptr;
  }
  return ds.GetDataElement(tag).GetValueAsSQ();
}

using vtkRADicomText::ParseDecimals;

/// Newell's normal: area-weighted, robust for any simple polygon.
std::array<double, 3> NewellNormal(const std::vector<std::array<double, 3>>& p)
{
  std::array<double, 3> n{ 0, 0, 0 };
  for (size_t i = 0; i < p.size(); ++i)
  {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return n;
}
} // namespace

struct vtkRARTStructReader::Internals
{
  std::vector<ROI> ROIs;
  int Selected = -1;
};

vtkStandardNewMacro(vtkRARTStructReader);

vtkRARTStructReader::vtkRARTStructReader()
  : Impl(new Internals)
{
  this->SetNumberOfInputPorts(0);
}

vtkRARTStructReader::~vtkRARTStructReader() = default;

int vtkRARTStructReader::GetNumberOfROIs() const
{
  return static_cast<int>(this->Impl->ROIs.size());
}

const char* vtkRARTStructReader::GetROINameByIndex(int index) const
{
  return index >= 0 && index < this->GetNumberOfROIs() ? this->Impl->ROIs[index].Name.c_str()
                                                       : nullptr;
}

int vtkRARTStructReader::GetROINumberByIndex(int index) const
{
  return index >= 0 && index < this->GetNumberOfROIs() ? this->Impl->ROIs[index].Number : -1;
}

int vtkRARTStructReader::GetROIContourCount(int index) const
{
  return index >= 0 && index < this->GetNumberOfROIs()
    ? static_cast<int>(this->Impl->ROIs[index].Contours.size())
    : 0;
}

int vtkRARTStructReader::GetROISliceCount(int index) const
{
  return index >= 0 && index < this->GetNumberOfROIs() ? this->Impl->ROIs[index].SliceCount : 0;
}

bool vtkRARTStructReader::IsRTStructFile(const char* path)
{
  std::error_code ec;
  if (!path || !std::filesystem::is_regular_file(path, ec))
  {
    return false;
  }
  if (!ra::DicomStructureProblem(path).empty())
  {
    return false;
  }
  gdcm::Reader reader;
  reader.SetFileName(path);
  const gdcm::Tag sopClass(0x0008, 0x0016);
  if (!reader.ReadUpToTag(gdcm::Tag(0x0008, 0x0060)))
  {
    return false;
  }
  const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
  return GetString(ds, sopClass) == RTStructStorageUID ||
    GetString(ds, gdcm::Tag(0x0008, 0x0060)) == "RTSTRUCT";
}

namespace
{
/// The closed planar contours of the ROI Contour Sequence, each to its ROI (by number);
/// others, and contours of fewer than three points, counted as skipped.
void ReadContours(const gdcm::DataSet& ds,
  const std::map<int, size_t>& byNumber,
  std::vector<ROI>& rois)
{
  auto contourSequence = GetSequence(ds, gdcm::Tag(0x3006, 0x0039));
  for (size_t i = 1; contourSequence && i <= contourSequence->GetNumberOfItems(); ++i)
  {
    const gdcm::DataSet& item = contourSequence->GetItem(i).GetNestedDataSet();
    const int number = std::atoi(GetString(item, gdcm::Tag(0x3006, 0x0084)).c_str());
    auto it = byNumber.find(number);
    auto contours = GetSequence(item, gdcm::Tag(0x3006, 0x0040));
    if (it == byNumber.end() || !contours)
    {
      continue;
    }
    ROI& roi = rois[it->second];
    for (size_t c = 1; c <= contours->GetNumberOfItems(); ++c)
    {
      const gdcm::DataSet& cds = contours->GetItem(c).GetNestedDataSet();
      const std::string type = GetString(cds, gdcm::Tag(0x3006, 0x0042));
      const std::vector<double> xyz = ParseDecimals(GetString(cds, gdcm::Tag(0x3006, 0x0050)));
      if (type != "CLOSED_PLANAR" || xyz.size() < 9 || xyz.size() % 3 != 0)
      {
        ++roi.Skipped;
        continue;
      }
      Contour contour;
      for (size_t p = 0; p + 2 < xyz.size(); p += 3)
      {
        const std::array<double, 3> pt{ xyz[p], xyz[p + 1], xyz[p + 2] };
        // Some planning systems repeat the first point at the end; the polyline closes itself.
        if (p + 3 == xyz.size() && !contour.Points.empty() && contour.Points.front() == pt)
        {
          continue;
        }
        contour.Points.push_back(pt);
      }
      if (contour.Points.size() < 3)
      {
        ++roi.Skipped;
        continue;
      }
      roi.Contours.push_back(std::move(contour));
    }
  }
}

/// One slice normal per ROI: the sum of the contours' Newell normals, each turned to agree with
/// the first, so oblique (non-axial) structure sets keep their true slice direction; then each
/// contour's position along it and the rank of its slice.
void PlaceOnSlices(ROI& roi)
{
  std::array<double, 3> sum{ 0, 0, 0 }, ref{ 0, 0, 0 };
  for (const Contour& c : roi.Contours)
  {
    const auto n = NewellNormal(c.Points);
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len < 1e-12)
    {
      continue;
    }
    if (ref == std::array<double, 3>{ 0, 0, 0 })
    {
      ref = n;
    }
    const double sign = (n[0] * ref[0] + n[1] * ref[1] + n[2] * ref[2]) < 0 ? -1.0 : 1.0;
    for (int k = 0; k < 3; ++k)
    {
      sum[k] += sign * n[k] / len;
    }
  }
  const double len = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
  if (len > 1e-12)
  {
    for (int k = 0; k < 3; ++k)
    {
      roi.Normal[k] = sum[k] / len;
    }
    // Point the normal along the slice axis direction closest to +x/+y/+z (axial: +z, superior).
    int major = 0;
    for (int k = 1; k < 3; ++k)
    {
      if (std::fabs(roi.Normal[k]) > std::fabs(roi.Normal[major]))
      {
        major = k;
      }
    }
    if (roi.Normal[major] < 0)
    {
      for (auto& v : roi.Normal)
      {
        v = -v;
      }
    }
  }
  std::vector<double> positions;
  for (Contour& c : roi.Contours)
  {
    double mean = 0.0;
    for (const auto& p : c.Points)
    {
      mean += p[0] * roi.Normal[0] + p[1] * roi.Normal[1] + p[2] * roi.Normal[2];
    }
    c.Position = mean / c.Points.size();
    positions.push_back(c.Position);
  }
  std::sort(positions.begin(), positions.end());
  // Contours of one slice share its position to within rounding of the decimal strings.
  const double tolerance = 0.01;
  std::vector<double> slices;
  for (double p : positions)
  {
    if (slices.empty() || p - slices.back() > tolerance)
    {
      slices.push_back(p);
    }
  }
  roi.SliceCount = static_cast<int>(slices.size());
  for (Contour& c : roi.Contours)
  {
    const auto it = std::lower_bound(slices.begin(), slices.end(), c.Position - tolerance);
    c.SliceIndex = static_cast<int>(it - slices.begin());
  }
}
}

int vtkRARTStructReader::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector*)
{
  Internals& d = *this->Impl;
  d = Internals();
  const std::string& path = this->FileName;
  std::error_code ec;
  if (path.empty())
  {
    vtkErrorMacro("No RT Structure Set file name given.");
    return 0;
  }
  if (!std::filesystem::is_regular_file(path, ec))
  {
    vtkErrorMacro(<< path << ": no such file.");
    return 0;
  }
  const std::string problem = ra::DicomStructureProblem(path);
  if (!problem.empty())
  {
    vtkErrorMacro(<< path << ": not a readable DICOM file (" << problem << ").");
    return 0;
  }
  gdcm::Reader reader;
  reader.SetFileName(path.c_str());
  if (!reader.Read())
  {
    vtkErrorMacro(<< path << ": not a readable DICOM file.");
    return 0;
  }
  const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
  auto roiSequence = GetSequence(ds, gdcm::Tag(0x3006, 0x0020));
  if (GetString(ds, gdcm::Tag(0x0008, 0x0016)) != RTStructStorageUID || !roiSequence)
  {
    vtkErrorMacro(<< path << ": not an RT Structure Set (no Structure Set ROI Sequence).");
    return 0;
  }
  std::map<int, size_t> byNumber;
  for (size_t i = 1; i <= roiSequence->GetNumberOfItems(); ++i)
  {
    const gdcm::DataSet& item = roiSequence->GetItem(i).GetNestedDataSet();
    ROI roi;
    roi.Number = std::atoi(GetString(item, gdcm::Tag(0x3006, 0x0022)).c_str());
    roi.Name = GetString(item, gdcm::Tag(0x3006, 0x0026));
    byNumber[roi.Number] = d.ROIs.size();
    d.ROIs.push_back(roi);
  }

  ReadContours(ds, byNumber, d.ROIs);

  for (ROI& roi : d.ROIs)
  {
    PlaceOnSlices(roi);
  }

  // Resolve the selection now so a bad ROI fails before any data is requested.
  if (this->ROINumber >= 0 || !this->ROIName.empty())
  {
    for (size_t i = 0; i < d.ROIs.size(); ++i)
    {
      if ((this->ROINumber >= 0 && d.ROIs[i].Number == this->ROINumber) ||
        (this->ROINumber < 0 && d.ROIs[i].Name == this->ROIName))
      {
        d.Selected = static_cast<int>(i);
      }
    }
  }
  return 1;
}

int vtkRARTStructReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  Internals& d = *this->Impl;
  if (d.Selected < 0)
  {
    std::ostringstream names;
    for (size_t i = 0; i < d.ROIs.size(); ++i)
    {
      names << (i ? ", " : "") << "'" << d.ROIs[i].Name << "'";
    }
    if (this->ROINumber < 0 && this->ROIName.empty())
    {
      vtkErrorMacro(<< this->FileName << ": no ROI chosen; the file has " << names.str() << ".");
    }
    else if (this->ROINumber >= 0)
    {
      vtkErrorMacro(<< this->FileName << ": no ROI number " << this->ROINumber << "; the file has "
                    << names.str() << ".");
    }
    else
    {
      vtkErrorMacro(<< this->FileName << ": no ROI named '" << this->ROIName << "'; the file has "
                    << names.str() << ".");
    }
    return 0;
  }
  const ROI& roi = d.ROIs[d.Selected];
  if (roi.Contours.empty())
  {
    vtkErrorMacro(<< this->FileName << ": ROI '" << roi.Name << "' has no closed planar contours"
                  << (roi.Skipped ? " with three or more points" : "") << ".");
    return 0;
  }
  if (roi.Skipped > 0)
  {
    vtkWarningMacro(<< this->FileName << ": ROI '" << roi.Name << "': skipped " << roi.Skipped
                    << " contours that are not CLOSED_PLANAR or have fewer than 3 points.");
  }

  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  const auto position = vtkRAContourSchema::NewSlicePositionArray();
  const auto sliceIndex = vtkRAContourSchema::NewSliceIndexArray();
  vtkNew<vtkStringArray> roiName;
  roiName->SetName(vtkRAContourSchema::ROIName);
  for (const Contour& c : roi.Contours)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    lines->InsertNextCell(static_cast<vtkIdType>(c.Points.size() + 1));
    for (const auto& p : c.Points)
    {
      lines->InsertCellPoint(points->InsertNextPoint(p.data()));
    }
    lines->InsertCellPoint(first);
    position->InsertNextValue(c.Position);
    sliceIndex->InsertNextValue(c.SliceIndex);
    roiName->InsertNextValue(roi.Name);
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(position);
  output->GetCellData()->AddArray(sliceIndex);
  output->GetCellData()->AddArray(roiName);

  vtkNew<vtkStringArray> fieldName;
  fieldName->SetName(vtkRAContourSchema::ROIName);
  fieldName->InsertNextValue(roi.Name);
  vtkNew<vtkIntArray> fieldNumber;
  fieldNumber->SetName(vtkRAContourSchema::ROINumber);
  fieldNumber->InsertNextValue(roi.Number);
  vtkNew<vtkDoubleArray> normal;
  normal->SetName(vtkRAContourSchema::SliceNormal);
  normal->SetNumberOfComponents(3);
  normal->InsertNextTuple(roi.Normal.data());
  output->GetFieldData()->AddArray(fieldName);
  output->GetFieldData()->AddArray(fieldNumber);
  output->GetFieldData()->AddArray(normal);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRARTStructReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "ROIName: " << this->ROIName << "\n";
  os << indent << "ROINumber: " << this->ROINumber << "\n";
  os << indent << "NumberOfROIs: " << this->Impl->ROIs.size() << "\n";
}
