#include "vtkRAMedicalImageReader.h"

#include "RADicomScreen.h"
#include "vtkRADicomText.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <itkGDCMImageIO.h>
#include <itkMetaImageIO.h>
#include <itkNiftiImageIO.h>
#include <itkNrrdImageIO.h>

#include <gdcmDirectory.h>
#include <gdcmScanner.h>
#include <gdcmTag.h>

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace
{
using Vec3 = std::array<double, 3>;

double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

using vtkRADicomText::ParseDecimals;

std::string ScannerValue(const gdcm::Scanner& scanner,
  const std::string& file,
  const gdcm::Tag& tag)
{
  const char* value = scanner.GetValue(file.c_str(), tag);
  return value ? value : "";
}

int ToVTKType(itk::IOComponentEnum t)
{
  using C = itk::IOComponentEnum;
  switch (t)
  {
    case C::UCHAR:
      return VTK_UNSIGNED_CHAR;
    case C::CHAR:
      return VTK_SIGNED_CHAR;
    case C::USHORT:
      return VTK_UNSIGNED_SHORT;
    case C::SHORT:
      return VTK_SHORT;
    case C::UINT:
      return VTK_UNSIGNED_INT;
    case C::INT:
      return VTK_INT;
    case C::ULONG:
      return VTK_UNSIGNED_LONG;
    case C::LONG:
      return VTK_LONG;
    case C::ULONGLONG:
      return VTK_UNSIGNED_LONG_LONG;
    case C::LONGLONG:
      return VTK_LONG_LONG;
    case C::FLOAT:
      return VTK_FLOAT;
    case C::DOUBLE:
      return VTK_DOUBLE;
    default:
      return VTK_VOID;
  }
}

template<class Dst>
void CopyConverted(int srcType, const void* src, Dst* dst, size_t n)
{
  switch (srcType)
  {
    vtkTemplateMacro(std::transform(static_cast<const VTK_TT*>(src),
      static_cast<const VTK_TT*>(src) + n,
      dst,
      [](VTK_TT v) { return static_cast<Dst>(v); }));
  }
}

void CopyAnyToAny(int srcType, const void* src, int dstType, void* dst, size_t n)
{
  switch (dstType)
  {
    vtkTemplateMacro(CopyConverted<VTK_TT>(srcType, src, static_cast<VTK_TT*>(dst), n));
  }
}

/// NIfTI readers fill a short read with zeros instead of failing, so a truncated file would load
/// as a silently clipped volume. True when the (decompressed) file holds the header's voxel offset
/// plus \a dataBytes.
bool IsCompleteNifti(const std::string& path, uint64_t dataBytes)
{
  gzFile gz = gzopen(path.c_str(), "rb"); // reads plain files too
  if (!gz)
  {
    return false;
  }
  unsigned char header[548] = {};
  const int got = gzread(gz, header, sizeof(header));
  int32_t sizeofHeader = 0;
  std::memcpy(&sizeofHeader, header, 4);
  uint64_t voxOffset = 352;
  if (got >= 348 && sizeofHeader == 348)
  {
    float offset;
    std::memcpy(&offset, header + 108, 4);
    voxOffset = std::max<uint64_t>(352, static_cast<uint64_t>(offset));
  }
  else if (got >= 540 && sizeofHeader == 540)
  {
    int64_t offset;
    std::memcpy(&offset, header + 168, 8);
    voxOffset = std::max<int64_t>(544, offset);
  }
  const uint64_t expected = voxOffset + dataBytes;
  const bool compressed = gzdirect(gz) == 0;
  gzclose(gz);

  std::error_code ec;
  const uint64_t fileSize = fs::file_size(path, ec);
  if (ec)
  {
    return false;
  }
  if (!compressed)
  {
    return fileSize >= expected;
  }
  // Fast path: a gzip trailer stores the decompressed size modulo 2^32.
  if (FILE* f = std::fopen(path.c_str(), "rb"))
  {
    unsigned char b[4] = {};
    const bool ok = std::fseek(f, -4, SEEK_END) == 0 && std::fread(b, 1, 4, f) == 4;
    std::fclose(f);
    const uint32_t trailer =
      b[0] | (b[1] << 8) | (b[2] << 16) | (static_cast<uint32_t>(b[3]) << 24);
    if (ok && trailer == static_cast<uint32_t>(expected))
    {
      return true;
    }
  }
  // Otherwise (multi-member streams, or a damaged file) decompress and count.
  gz = gzopen(path.c_str(), "rb");
  if (!gz)
  {
    return false;
  }
  std::vector<char> buffer(1 << 20);
  uint64_t total = 0;
  int n;
  while ((n = gzread(gz, buffer.data(), static_cast<unsigned>(buffer.size()))) > 0)
  {
    total += static_cast<uint64_t>(n);
  }
  int err = Z_OK;
  gzerror(gz, &err);
  gzclose(gz);
  return n == 0 && err == Z_OK && total >= expected;
}

/// An ITK exception's description as one line, without the "ITK ERROR: Class(0x...): " prefix:
/// a refusal is one line naming the file and the problem.
std::string FirstLine(const char* text)
{
  std::string s = text ? text : "";
  const auto marker = s.find("): ");
  if (s.rfind("ITK ERROR", 0) == 0 && marker != std::string::npos)
  {
    s = s.substr(marker + 3);
  }
  s = s.substr(0, s.find('\n'));
  while (!s.empty() && (s.back() == ' ' || s.back() == ':' || s.back() == '.'))
  {
    s.pop_back();
  }
  return s.empty() ? "unreadable" : s;
}

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

/// Voxel spacings a scanner can produce, mm: beyond them a header is broken or hostile, and the
/// pipeline would allocate by it (contour point counts scale with the spacing).
constexpr double SmallestSpacing = 1e-3; // 1 µm
constexpr double LargestSpacing = 1e3;   // 1 m
/// Deflate never shrinks data more than about 1032 : 1, so compressed voxel data can justify at
/// most that many bytes per byte of file.
constexpr double DeflateRatio = 1032.0;

/// Empty when \a spacing (mm) is one a scanner can produce, else what is wrong with it.
std::string SpacingProblem(const double spacing[3])
{
  std::ostringstream s;
  s << "voxel spacing " << spacing[0] << " x " << spacing[1] << " x " << spacing[2] << " mm ";
  for (int a = 0; a < 3; ++a)
  {
    if (!std::isfinite(spacing[a]))
    {
      return s.str() + "is not a finite number";
    }
    if (!(spacing[a] > 0.0))
    {
      return s.str() + "is not positive";
    }
    if (spacing[a] <= SmallestSpacing || spacing[a] >= LargestSpacing)
    {
      return s.str() + "is absurd (at or under 1 µm, or at or over 1 m)";
    }
  }
  return "";
}

uint64_t FileSize(const std::string& path)
{
  std::error_code ec;
  const uint64_t size = fs::file_size(path, ec);
  return ec ? 0 : size;
}

/// The NIfTI header's own spacing and orientation, read before ITK does: ITK replaces a NaN
/// spacing with 1 mm without a word, and aborts on a NaN quaternion.
std::string NiftiHeaderProblem(const std::string& path)
{
  gzFile gz = gzopen(path.c_str(), "rb");
  if (!gz)
  {
    return "";
  }
  unsigned char h[540] = {};
  const int got = gzread(gz, h, sizeof(h));
  gzclose(gz);
  auto swapped = [](unsigned char* p, int n) { std::reverse(p, p + n); };
  int32_t size = 0;
  std::memcpy(&size, h, 4);
  bool swap = false;
  if (size != 348 && size != 540)
  {
    swapped(h, 4);
    std::memcpy(&size, h, 4);
    swap = true;
  }
  // A value of type T at byte \a at, in the file's byte order.
  auto read = [&](auto zero, int at)
  {
    unsigned char b[sizeof zero];
    std::memcpy(b, h + at, sizeof zero);
    if (swap)
    {
      swapped(b, static_cast<int>(sizeof zero));
    }
    decltype(zero) v;
    std::memcpy(&v, b, sizeof zero);
    return v;
  };
  auto f32 = [&](int at) { return static_cast<double>(read(0.0f, at)); };
  auto f64 = [&](int at) { return read(0.0, at); };
  auto i16 = [&](int at) { return read(int16_t{ 0 }, at); };
  if ((size != 348 || got < 348) && (size != 540 || got < 540))
  {
    return ""; // not NIfTI after all: ITK's own checks speak
  }
  // NIfTI's voxel types; anything else makes the nifti library print its own error first.
  static const int types[] = {
    2, 4, 8, 16, 32, 64, 128, 256, 512, 768, 1024, 1280, 1536, 1792, 2048, 2304
  };
  const int type = i16(size == 348 ? 70 : 12);
  if (std::find(std::begin(types), std::end(types), type) == std::end(types))
  {
    return "voxel type code " + std::to_string(type) + " is not one NIfTI defines";
  }
  double spacing[3];
  std::vector<double> orientation; // quaternion, offsets, affine rows
  if (size == 348 && got >= 348)
  {
    for (int a = 0; a < 3; ++a)
    {
      spacing[a] = f32(80 + 4 * a);
    }
    for (int at = 256; at < 328; at += 4)
    {
      orientation.push_back(f32(at));
    }
  }
  else if (size == 540 && got >= 540)
  {
    for (int a = 0; a < 3; ++a)
    {
      spacing[a] = f64(112 + 8 * a);
    }
    for (int at = 344; at < 488; at += 8)
    {
      orientation.push_back(f64(at));
    }
  }
  else
  {
    return ""; // not NIfTI after all: ITK's own checks speak
  }
  for (double& x : spacing)
  {
    x = std::abs(x); // NIfTI's pixdim may carry the qfac sign
  }
  const std::string problem = SpacingProblem(spacing);
  if (!problem.empty())
  {
    return problem;
  }
  for (double v : orientation)
  {
    if (!std::isfinite(v))
    {
      return "the orientation (qform or sform) holds a NaN or infinite value";
    }
  }
  return "";
}

/// "key: value" (NRRD) or "key = value" (MetaImage) split at the separator, both trimmed, the
/// key in lower case; false for a line that is neither (a comment, the NRRD magic line).
bool SplitField(std::string line, bool nrrd, std::string& key, std::string& value)
{
  if (!line.empty() && line.back() == '\r')
  {
    line.pop_back();
  }
  const auto at = line.find(nrrd ? ':' : '=');
  if (at == std::string::npos || line[0] == '#')
  {
    return false;
  }
  key = line.substr(0, at);
  value = line.substr(at + 1);
  for (std::string* t : { &key, &value })
  {
    t->erase(0, t->find_first_not_of(" \t="));
    t->erase(t->find_last_not_of(" \t") + 1);
  }
  key = Lower(key);
  return true;
}

/// The header's lines as in the file (a CR kept), up to the blank line (NRRD) or the
/// ElementDataFile line (MetaImage), which ends the header: the voxel data may follow.
std::vector<std::string> HeaderLines(const std::string& path, bool nrrd)
{
  // Headers are a few hundred bytes; past this, a file without the header's end is no header.
  constexpr std::size_t MaximumHeaderBytes = 1 << 16;
  std::vector<std::string> lines;
  std::ifstream in(path, std::ios::binary);
  std::size_t bytes = 0;
  for (std::string line; bytes < MaximumHeaderBytes && std::getline(in, line);)
  {
    bytes += line.size() + 1;
    lines.push_back(line);
    std::string key, value;
    if (nrrd ? (line.empty() || line == "\r")
             : SplitField(line, nrrd, key, value) && key == "elementdatafile")
    {
      break;
    }
  }
  return lines;
}

/// The header's fields, keys in lower case.
std::map<std::string, std::string> HeaderFields(const std::string& path, bool nrrd)
{
  std::map<std::string, std::string> fields;
  for (const std::string& line : HeaderLines(path, nrrd))
  {
    std::string key, value;
    if (SplitField(line, nrrd, key, value))
    {
      fields[key] = value;
    }
  }
  return fields;
}

std::vector<double> Numbers(std::string text)
{
  std::replace_if(
    text.begin(), text.end(), [](char c) { return c == '(' || c == ')' || c == ','; }, ' ');
  std::istringstream in(text);
  std::vector<double> values;
  for (std::string word; in >> word;)
  {
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    values.push_back(end && *end == '\0' ? v : std::nan(""));
  }
  return values;
}

/// Empty when the header of a NRRD or MetaImage file is plain text, else what is not: a control
/// character (other than tab and CR) anywhere in it, and in a MetaImage header a byte outside
/// ASCII or a line over 255 bytes (MetaIO's buffers; ITK's MetaIO reads and writes past them on
/// such headers before any check of ours could run).
std::string HeaderTextProblem(const std::string& path, bool nrrd)
{
  constexpr std::size_t MetaIOLineBytes = 255;
  std::size_t offset = 0;
  int number = 0;
  std::set<std::string> keys;
  for (const std::string& line : HeaderLines(path, nrrd))
  {
    ++number;
    // MetaIO sizes its arrays by the first NDims and reads the later ones into them (fuzzing
    // found a second NDims make it allocate without bound): every key may come once.
    const std::size_t equals = line.find('=');
    if (!nrrd && equals != std::string::npos)
    {
      std::string key = line.substr(0, equals);
      key.erase(key.find_last_not_of(" \t\r") + 1);
      key.erase(0, key.find_first_not_of(" \t"));
      if (!key.empty() && !keys.insert(key).second)
      {
        return "line " + std::to_string(number) + " of the header gives " + key + " again";
      }
      // MetaIO takes NDims as it comes (fuzzing found "3e30" make it loop for minutes): a few
      // dimensions, in digits.
      constexpr int MaximumMetaDimensions = 4;
      std::string value = line.substr(equals + 1);
      value.erase(value.find_last_not_of(" \t\r") + 1);
      value.erase(0, value.find_first_not_of(" \t"));
      if (key == "NDims" &&
        (value.empty() || value.size() > 1 || value[0] < '1' ||
          value[0] > '0' + MaximumMetaDimensions))
      {
        return "NDims is '" + value + "', not a number of dimensions from 1 to " +
          std::to_string(MaximumMetaDimensions);
      }
    }
    for (std::size_t i = 0; i < line.size(); ++i)
    {
      const unsigned char c = static_cast<unsigned char>(line[i]);
      if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f || (!nrrd && c >= 0x80))
      {
        return "byte " + std::to_string(offset + i) + " of the header is not text";
      }
    }
    if (!nrrd && line.size() > MetaIOLineBytes)
    {
      return "line " + std::to_string(number) + " of the header is over " +
        std::to_string(MetaIOLineBytes) + " bytes long";
    }
    offset += line.size() + 1;
  }
  return "";
}

/// NRRD and MetaImage spacings as the header states them, and whether the voxel data the header
/// claims (\a bytes) can be in the file: checked before anything is allocated for it.
std::string HeaderClaimsProblem(const std::string& path, const std::string& format, uint64_t bytes)
{
  const bool nrrd = format == "NRRD";
  const auto fields = HeaderFields(path, nrrd);
  auto field = [&](std::initializer_list<const char*> keys) -> std::string
  {
    for (const char* key : keys)
    {
      const auto it = fields.find(key);
      if (it != fields.end())
      {
        return it->second;
      }
    }
    return "";
  };
  std::vector<double> spacing;
  if (nrrd)
  {
    spacing = Numbers(field({ "spacings" }));
    const std::vector<double> directions = Numbers(field({ "space directions" }));
    if (spacing.empty() && directions.size() >= 9)
    {
      for (int a = 0; a < 3; ++a)
      {
        spacing.push_back(std::sqrt(directions[3 * a] * directions[3 * a] +
          directions[3 * a + 1] * directions[3 * a + 1] +
          directions[3 * a + 2] * directions[3 * a + 2]));
      }
    }
  }
  else
  {
    spacing = Numbers(field({ "elementspacing", "elementsize" }));
  }
  if (spacing.size() >= 3)
  {
    const double s[3] = { spacing[0], spacing[1], spacing[2] };
    const std::string problem = SpacingProblem(s);
    if (!problem.empty())
    {
      return problem;
    }
  }
  // Where the voxel data lives, and how much of it the file could hold.
  std::string data = nrrd ? field({ "data file", "datafile" }) : field({ "elementdatafile" });
  const std::string encoding = Lower(field({ "encoding" }));
  const bool compressed =
    nrrd ? (encoding == "gzip" || encoding == "gz") : Lower(field({ "compresseddata" })) == "true";
  if (nrrd && (encoding == "bzip2" || encoding == "bz2"))
  {
    return ""; // bzip2 has no useful bound
  }
  uint64_t available = 0;
  if (data.empty() || Lower(data) == "local")
  {
    available = FileSize(path);
  }
  else if (data.find('%') != std::string::npos || Lower(data).rfind("list", 0) == 0)
  {
    // One file per slice (a LIST, or a NRRD pattern): ITK reads them slice by slice. MetaImage's
    // numbered patterns ("slice%03d.raw 1 40 1") are refused: ITK 5.2's MetaIO reads past its
    // buffers and divides by zero on malformed ones, before any check of ours can run.
    if (!nrrd && data.find('%') != std::string::npos)
    {
      return "ElementDataFile \"" + data.substr(0, 60) + (data.size() > 60 ? "...\"" : "\"") +
        " is a numbered file pattern, which is not read (join the slices into one .mha, or use "
        "a LIST)";
    }
    return "";
  }
  else
  {
    const fs::path file =
      fs::path(data).is_absolute() ? fs::path(data) : fs::path(path).parent_path() / data;
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
    {
      return "its voxel data file " + file.string() + " is missing";
    }
    available = FileSize(file.string());
  }
  const double most =
    compressed ? DeflateRatio * available + 1024.0 : static_cast<double>(available);
  if (static_cast<double>(bytes) > most)
  {
    std::ostringstream s;
    s << "the header claims " << bytes << " bytes of voxel data, more than the "
      << (compressed ? "compressed " : "") << "data (" << available << " bytes) can hold";
    return s.str();
  }
  return "";
}

struct DicomSlice
{
  std::string File;
  Vec3 Position{};
  double Distance = 0.0; // position along the slice normal
};

struct DicomSeries
{
  std::string UID;
  std::vector<DicomSlice> Slices;
  std::vector<double> Orientation; // six direction cosines
};
} // namespace

struct vtkRAMedicalImageReader::Internals
{
  // What RequestInformation found; RequestData reads exactly this.
  std::string Key; // FileName + "|" + SeriesInstanceUID it was computed for
  std::string Kind;
  std::string Format;
  std::vector<DicomSeries> Series;
  int Selected = -1;
  int Dims[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  double Origin[3] = { 0, 0, 0 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  int ScalarType = VTK_VOID;
  itk::ImageIOBase::Pointer VolumeIO; // for single-file volumes
};

vtkStandardNewMacro(vtkRAMedicalImageReader);

vtkRAMedicalImageReader::vtkRAMedicalImageReader()
  : Impl(new Internals)
{
  this->SetNumberOfInputPorts(0);
}

vtkRAMedicalImageReader::~vtkRAMedicalImageReader() = default;

const char* vtkRAMedicalImageReader::GetInputKind() const
{
  return this->Impl->Kind.c_str();
}

const char* vtkRAMedicalImageReader::GetFormatName() const
{
  return this->Impl->Format.c_str();
}

int vtkRAMedicalImageReader::GetNumberOfSeries() const
{
  return static_cast<int>(this->Impl->Series.size());
}

const char* vtkRAMedicalImageReader::GetSeriesUID(int index) const
{
  const auto& s = this->Impl->Series;
  return (index >= 0 && index < static_cast<int>(s.size())) ? s[index].UID.c_str() : nullptr;
}

int vtkRAMedicalImageReader::GetSeriesSliceCount(int index) const
{
  const auto& s = this->Impl->Series;
  return (index >= 0 && index < static_cast<int>(s.size()))
    ? static_cast<int>(s[index].Slices.size())
    : 0;
}

const char* vtkRAMedicalImageReader::GetSelectedSeriesUID() const
{
  return this->Impl->Selected >= 0 ? this->Impl->Series[this->Impl->Selected].UID.c_str() : "";
}

namespace
{
/// The series' slices sorted along the normal of their orientation (\a row x \a col), with the
/// mean step and the smallest and largest gap; the empty string, or what is wrong.
std::string SortSlices(DicomSeries& series,
  const Vec3& row,
  const Vec3& col,
  Vec3& normal,
  double& step,
  double& minGap,
  double& maxGap)
{
  normal = Cross(row, col);
  const double nlen = std::sqrt(Dot(normal, normal));
  if (nlen < 1e-6)
  {
    return "Image Orientation Patient is degenerate.";
  }
  for (auto& c : normal)
  {
    c /= nlen;
  }
  for (auto& s : series.Slices)
  {
    s.Distance = Dot(s.Position, normal);
  }
  std::sort(series.Slices.begin(),
    series.Slices.end(),
    [](const DicomSlice& a, const DicomSlice& b) { return a.Distance < b.Distance; });
  const size_t n = series.Slices.size();
  minGap = 1e300;
  maxGap = 0;
  for (size_t i = 1; i < n; ++i)
  {
    const double gap = series.Slices[i].Distance - series.Slices[i - 1].Distance;
    minGap = std::min(minGap, gap);
    maxGap = std::max(maxGap, gap);
  }
  if (minGap < 1e-3)
  {
    return "two slices of series " + series.UID +
      " share one position (mixed acquisitions?); select the series to read.";
  }
  step = (series.Slices.back().Distance - series.Slices.front().Distance) / (n - 1);
  return std::string();
}

}

/// A DICOM folder: its image series (the largest, or the one asked for), slices sorted along
/// the normal, the grid from the first slice's header.
bool vtkRAMedicalImageReader::ReadSeriesInformation()
{
  Internals& d = *this->Impl;
  const std::string& path = this->FileName;
  d.Kind = "dicom-series";
  d.Format = "DICOM";
  gdcm::Directory dir;
  dir.Load(path, /*recursive=*/true);
  // Every file is walked before GDCM's scanner reads it: a DICOM file that fails is refused by
  // name, any other file (a README, a viewer's index) is left out.
  gdcm::Directory::FilenamesType files;
  for (const auto& file : dir.GetFilenames())
  {
    const std::string problem = ra::DicomStructureProblem(file);
    if (problem.empty())
    {
      files.push_back(file);
    }
    else if (ra::LooksLikeDicom(file))
    {
      vtkErrorMacro(<< file << ": not a readable DICOM file (" << problem << ").");
      return false;
    }
  }
  const gdcm::Tag tagSeries(0x0020, 0x000e), tagPosition(0x0020, 0x0032),
    tagOrientation(0x0020, 0x0037);
  gdcm::Scanner scanner;
  scanner.AddTag(tagSeries);
  scanner.AddTag(tagPosition);
  scanner.AddTag(tagOrientation);
  if (files.empty() || !scanner.Scan(files))
  {
    vtkErrorMacro(<< path << ": the folder holds no DICOM files.");
    return false;
  }
  std::map<std::string, DicomSeries> byUID;
  for (const auto& file : files)
  {
    // Non-DICOM files, and DICOM objects without a slice position (RTSTRUCT, DICOMDIR,
    // reports), are not slices of an image series.
    if (!scanner.IsKey(file.c_str()))
    {
      continue;
    }
    const auto position = ParseDecimals(ScannerValue(scanner, file, tagPosition));
    const auto orientation = ParseDecimals(ScannerValue(scanner, file, tagOrientation));
    if (position.size() != 3 || orientation.size() != 6)
    {
      continue;
    }
    // Anonymisers may blank the Series Instance UID; such slices form one unnamed series.
    const char* uid = scanner.GetValue(file.c_str(), tagSeries);
    std::string key(uid ? uid : "");
    key.erase(key.find_last_not_of(std::string(" \0", 2)) + 1);
    DicomSeries& series = byUID[key];
    series.UID = key;
    if (series.Orientation.empty())
    {
      series.Orientation = orientation;
    }
    series.Slices.push_back({ file, { position[0], position[1], position[2] }, 0.0 });
  }
  if (byUID.empty())
  {
    vtkErrorMacro(<< path << ": the folder holds no DICOM image slices.");
    return false;
  }
  for (auto& kv : byUID)
  {
    d.Series.push_back(std::move(kv.second));
  }
  std::stable_sort(d.Series.begin(),
    d.Series.end(),
    [](const DicomSeries& a, const DicomSeries& b) { return a.Slices.size() > b.Slices.size(); });
  if (!this->SeriesInstanceUID.empty())
  {
    for (size_t i = 0; i < d.Series.size(); ++i)
    {
      if (d.Series[i].UID == this->SeriesInstanceUID)
      {
        d.Selected = static_cast<int>(i);
      }
    }
    if (d.Selected < 0)
    {
      vtkErrorMacro(<< path << ": no series with UID " << this->SeriesInstanceUID << " (found "
                    << d.Series.size() << " series).");
      return false;
    }
  }
  else
  {
    d.Selected = 0;
    if (d.Series.size() > 1)
    {
      vtkWarningMacro(<< path << ": " << d.Series.size() << " series found; reading the largest, "
                      << (d.Series[0].UID.empty() ? "(no UID)" : d.Series[0].UID) << " ("
                      << d.Series[0].Slices.size()
                      << " slices). Choose another by its series UID.");
    }
  }
  DicomSeries& series = d.Series[d.Selected];
  if (series.Slices.size() < 2)
  {
    vtkErrorMacro(<< path << ": series " << series.UID
                  << " has only one slice; a volume needs at least two.");
    return false;
  }
  const Vec3 row{ series.Orientation[0], series.Orientation[1], series.Orientation[2] };
  const Vec3 col{ series.Orientation[3], series.Orientation[4], series.Orientation[5] };
  Vec3 normal;
  double step = 0, minGap = 0, maxGap = 0;
  const std::string problem = SortSlices(series, row, col, normal, step, minGap, maxGap);
  if (!problem.empty())
  {
    vtkErrorMacro(<< path << ": " << problem);
    return false;
  }
  if (maxGap - minGap > 0.05 * step)
  {
    vtkWarningMacro(<< path << ": uneven slice gaps (" << minGap << " to " << maxGap
                    << " mm); the volume uses their mean, " << step << " mm.");
  }
  const size_t n = series.Slices.size();

  itk::GDCMImageIO::Pointer io = itk::GDCMImageIO::New();
  io->SetFileName(series.Slices.front().File);
  try
  {
    io->ReadImageInformation();
  }
  catch (const itk::ExceptionObject& e)
  {
    vtkErrorMacro(<< series.Slices.front().File << ": unreadable DICOM slice ("
                  << FirstLine(e.GetDescription()) << ").");
    return false;
  }
  d.Dims[0] = static_cast<int>(io->GetDimensions(0));
  d.Dims[1] = static_cast<int>(io->GetDimensions(1));
  d.Dims[2] = static_cast<int>(n);
  d.Spacing[0] = io->GetSpacing(0);
  d.Spacing[1] = io->GetSpacing(1);
  d.Spacing[2] = step;
  for (int r = 0; r < 3; ++r)
  {
    d.Origin[r] = series.Slices.front().Position[r];
    d.Direction[3 * r + 0] = row[r];
    d.Direction[3 * r + 1] = col[r];
    d.Direction[3 * r + 2] = normal[r];
  }
  d.ScalarType = ToVTKType(io->GetComponentType());
  if (io->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro(<< path << ": series " << series.UID << " has " << io->GetNumberOfComponents()
                  << " components per pixel (colour?); a CT or MR volume has one.");
    return false;
  }
  return true;
}

/// A volume file (NIfTI, NRRD, MetaImage, one DICOM file): its header, screened before ITK
/// reads it, and the grid it gives.
bool vtkRAMedicalImageReader::ReadVolumeInformation()
{
  Internals& d = *this->Impl;
  const std::string& path = this->FileName;
  d.Kind = "volume";
  // GDCM's probe below reads a file's elements already: a DICOM file that fails the walk is
  // refused, any other file that fails it is not offered to GDCM.
  const std::string dicomProblem = ra::DicomStructureProblem(path);
  if (!dicomProblem.empty() && ra::LooksLikeDicom(path))
  {
    vtkErrorMacro(<< path << ": not a readable DICOM file (" << dicomProblem << ").");
    return false;
  }
  std::vector<std::pair<itk::ImageIOBase::Pointer, const char*>> candidates = {
    { itk::NiftiImageIO::New().GetPointer(), "NIfTI" },
    { itk::NrrdImageIO::New().GetPointer(), "NRRD" },
    { itk::MetaImageIO::New().GetPointer(), "MetaImage" },
    { itk::GDCMImageIO::New().GetPointer(), "DICOM" },
  };
  for (auto& c : candidates)
  {
    if (c.second == std::string("DICOM") && !dicomProblem.empty())
    {
      continue;
    }
    try
    {
      if (c.first->CanReadFile(path.c_str()))
      {
        d.VolumeIO = c.first;
        d.Format = c.second;
        break;
      }
    }
    catch (const itk::ExceptionObject&)
    {
      // A reader that throws on probing simply cannot read the file.
    }
  }
  if (!d.VolumeIO)
  {
    vtkErrorMacro(<< path << ": not a readable image (not NIfTI, NRRD, MetaImage or DICOM).");
    return false;
  }
  itk::ImageIOBase* io = d.VolumeIO;
  io->SetFileName(path);
  if (d.Format == std::string("NIfTI"))
  {
    const std::string problem = NiftiHeaderProblem(path);
    if (!problem.empty())
    {
      vtkErrorMacro(<< path << ": " << problem << ".");
      return false;
    }
  }
  if (d.Format == std::string("NRRD") || d.Format == std::string("MetaImage"))
  {
    const std::string problem = HeaderTextProblem(path, d.Format == std::string("NRRD"));
    if (!problem.empty())
    {
      vtkErrorMacro(<< path << ": not a " << d.Format << " header (" << problem << ").");
      return false;
    }
  }
  try
  {
    io->ReadImageInformation();
  }
  catch (const itk::ExceptionObject& e)
  {
    vtkErrorMacro(<< path << ": corrupt " << d.Format << " header ("
                  << FirstLine(e.GetDescription()) << ").");
    return false;
  }
  const unsigned nd = io->GetNumberOfDimensions();
  if (nd < 3)
  {
    vtkErrorMacro(<< path << ": a " << nd << "-D image (one slice); a volume needs at least two.");
    return false;
  }
  for (unsigned a = 3; a < nd; ++a)
  {
    if (io->GetDimensions(a) > 1)
    {
      vtkErrorMacro(<< path << ": a " << nd << "-D image series (" << io->GetDimensions(a)
                    << " volumes); give one 3-D volume.");
      return false;
    }
  }
  if (io->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro(<< path << ": " << io->GetNumberOfComponents()
                  << " components per voxel; expected a scalar image.");
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    d.Dims[a] = static_cast<int>(io->GetDimensions(a));
    d.Spacing[a] = io->GetSpacing(a);
    d.Origin[a] = io->GetOrigin(a);
    const auto axis = io->GetDirection(a);
    for (int r = 0; r < 3; ++r)
    {
      d.Direction[3 * r + a] = axis[r];
    }
  }
  d.ScalarType = ToVTKType(io->GetComponentType());
  // The voxel type first: ITK throws on the size of an image of unknown voxels.
  if (d.ScalarType == VTK_VOID)
  {
    vtkErrorMacro(<< path << ": unsupported voxel type.");
    return false;
  }
  if (d.Format == std::string("NIfTI") && !IsCompleteNifti(path, io->GetImageSizeInBytes()))
  {
    vtkErrorMacro(<< path << ": truncated NIfTI file (the voxel data is incomplete).");
    return false;
  }
  if (d.Format == std::string("NRRD") || d.Format == std::string("MetaImage"))
  {
    const std::string problem = HeaderClaimsProblem(path, d.Format, io->GetImageSizeInBytes());
    if (!problem.empty())
    {
      vtkErrorMacro(<< path << ": " << problem << ".");
      return false;
    }
  }
  if (d.Dims[2] < 2)
  {
    vtkErrorMacro(<< path << ": the volume has one slice; a volume needs at least two.");
    return false;
  }
  return true;
}

int vtkRAMedicalImageReader::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  Internals& d = *this->Impl;
  d = Internals();
  const std::string& path = this->FileName;
  std::error_code ec;
  if (path.empty())
  {
    vtkErrorMacro("No input file name given.");
    return 0;
  }
  if (!fs::exists(path, ec))
  {
    vtkErrorMacro(<< path << ": no such file or folder.");
    return 0;
  }

  if (!(fs::is_directory(path, ec) ? this->ReadSeriesInformation() : this->ReadVolumeInformation()))
  {
    return 0;
  }

  const std::string spacingProblem = SpacingProblem(d.Spacing);
  if (!spacingProblem.empty())
  {
    vtkErrorMacro(<< path << ": " << spacingProblem << ".");
    return 0;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (d.Dims[a] < 1)
    {
      vtkErrorMacro(<< path << ": the image has no voxels.");
      return 0;
    }
  }
  if (d.ScalarType == VTK_VOID)
  {
    vtkErrorMacro(<< path << ": unsupported voxel type.");
    return 0;
  }

  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6] = { 0, d.Dims[0] - 1, 0, d.Dims[1] - 1, 0, d.Dims[2] - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), d.Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), d.Origin, 3);
  outInfo->Set(vtkDataObject::DIRECTION(), d.Direction, 9);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, d.ScalarType, 1);
  return 1;
}

int vtkRAMedicalImageReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  Internals& d = *this->Impl;
  if (d.ScalarType == VTK_VOID)
  {
    return 0; // RequestInformation already reported why.
  }
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->SetExtent(0, d.Dims[0] - 1, 0, d.Dims[1] - 1, 0, d.Dims[2] - 1);
  output->SetSpacing(d.Spacing);
  output->SetOrigin(d.Origin);
  output->SetDirectionMatrix(d.Direction);
  output->AllocateScalars(d.ScalarType, 1);
  vtkDataArray* scalars = output->GetPointData()->GetScalars();
  scalars->SetName("Values");
  char* dst = static_cast<char*>(scalars->GetVoidPointer(0));
  const size_t sliceVoxels = static_cast<size_t>(d.Dims[0]) * d.Dims[1];
  const size_t sliceBytes = sliceVoxels * scalars->GetDataTypeSize();

  if (d.Kind == "volume")
  {
    itk::ImageIORegion region(d.VolumeIO->GetNumberOfDimensions());
    for (unsigned a = 0; a < d.VolumeIO->GetNumberOfDimensions(); ++a)
    {
      region.SetIndex(a, 0);
      region.SetSize(a, d.VolumeIO->GetDimensions(a));
    }
    d.VolumeIO->SetIORegion(region);
    try
    {
      d.VolumeIO->Read(dst);
    }
    catch (const itk::ExceptionObject& e)
    {
      vtkErrorMacro(<< this->FileName << ": truncated or corrupt " << d.Format << " voxel data ("
                    << FirstLine(e.GetDescription()) << ").");
      output->Initialize();
      return 0;
    }
    this->UpdateProgress(1.0);
    return 1;
  }

  const DicomSeries& series = d.Series[d.Selected];
  std::vector<char> buffer;
  for (size_t k = 0; k < series.Slices.size(); ++k)
  {
    const std::string& file = series.Slices[k].File;
    itk::GDCMImageIO::Pointer io = itk::GDCMImageIO::New();
    io->SetFileName(file);
    try
    {
      io->ReadImageInformation();
      if (static_cast<int>(io->GetDimensions(0)) != d.Dims[0] ||
        static_cast<int>(io->GetDimensions(1)) != d.Dims[1] || io->GetNumberOfComponents() != 1)
      {
        vtkErrorMacro(<< file << ": slice is " << io->GetDimensions(0) << " x "
                      << io->GetDimensions(1) << ", the series is " << d.Dims[0] << " x "
                      << d.Dims[1] << ".");
        output->Initialize();
        return 0;
      }
      const int type = ToVTKType(io->GetComponentType());
      char* sliceDst = dst + k * sliceBytes;
      if (type == d.ScalarType)
      {
        io->Read(sliceDst);
      }
      else
      {
        // Per-slice rescale values can change the decoded type; convert to the series' type.
        buffer.resize(io->GetImageSizeInBytes());
        io->Read(buffer.data());
        CopyAnyToAny(type, buffer.data(), d.ScalarType, sliceDst, sliceVoxels);
      }
    }
    catch (const itk::ExceptionObject& e)
    {
      vtkErrorMacro(<< file << ": unreadable DICOM slice (" << FirstLine(e.GetDescription())
                    << ").");
      output->Initialize();
      return 0;
    }
    this->UpdateProgress(static_cast<double>(k + 1) / series.Slices.size());
  }
  return 1;
}

void vtkRAMedicalImageReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "SeriesInstanceUID: "
     << (this->SeriesInstanceUID.empty() ? "(largest)" : this->SeriesInstanceUID) << "\n";
  os << indent << "InputKind: " << this->Impl->Kind << "\n";
  os << indent << "NumberOfSeries: " << this->Impl->Series.size() << "\n";
}
