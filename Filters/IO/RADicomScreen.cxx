#include "RADicomScreen.h"

#include <array>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#include <zlib.h>

namespace ra
{
namespace
{
/// DICOM PS3.5 §7.1.2: the value representations whose length takes four bytes after two reserved.
bool HasLongLength(const char vr[2])
{
  static const char* const Long[] = {
    "OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"
  };
  for (const char* v : Long)
  {
    if (vr[0] == v[0] && vr[1] == v[1])
    {
      return true;
    }
  }
  return false;
}

/// DICOM PS3.5 §6.2: every value representation. Two capitals that are none of these are a
/// broken header, which GDCM's compatibility readers meet with a failed assertion.
bool IsKnownVR(const char vr[2])
{
  static const char* const Known[] = { "AE",
    "AS",
    "AT",
    "CS",
    "DA",
    "DS",
    "DT",
    "FD",
    "FL",
    "IS",
    "LO",
    "LT",
    "OB",
    "OD",
    "OF",
    "OL",
    "OV",
    "OW",
    "PN",
    "SH",
    "SL",
    "SQ",
    "SS",
    "ST",
    "SV",
    "TM",
    "UC",
    "UI",
    "UL",
    "UN",
    "UR",
    "US",
    "UT",
    "UV" };
  for (const char* v : Known)
  {
    if (vr[0] == v[0] && vr[1] == v[1])
    {
      return true;
    }
  }
  return false;
}

constexpr uint32_t Undefined = 0xffffffffu;
constexpr uint16_t ItemGroup = 0xfffe;
constexpr uint16_t Item = 0xe000, ItemEnd = 0xe00d, SequenceEnd = 0xe0dd;
constexpr size_t PreambleBytes = 128;
/// A tag and a short length: the least a data element takes.
constexpr uint64_t MinimumElementBytes = 8;
const char* const DeflatedSyntax = "1.2.840.10008.1.2.1.99";
/// The most a deflated data set may inflate to: a thousand CT slices' worth, far above any
/// single file, and a bound on what a deflate bomb costs.
constexpr uint64_t MaximumInflatedBytes = uint64_t{ 512 } << 20;
const char* const ImplicitSyntax = "1.2.840.10008.1.2";
const char* const BigEndianSyntax = "1.2.840.10008.1.2.2";

struct Encoding
{
  bool Explicit = true;
  bool BigEndian = false;
};

struct Element
{
  uint16_t Group = 0, Number = 0;
  char VR[2] = { 0, 0 }; ///< zeros where the encoding (or the element) has none
  uint32_t Length = 0;
  uint64_t Value = 0; ///< offset of the value

  bool Is(uint16_t group, uint16_t number) const { return Group == group && Number == number; }
  bool IsSequence() const { return VR[0] == 'S' && VR[1] == 'Q'; }
  /// An undefined length, where the standard allows one: sequences, unknown (UN) values,
  /// encapsulated pixel data, and any element of an implicit encoding.
  bool MayBeUndefined() const
  {
    return VR[0] == 0 || IsSequence() || (VR[0] == 'U' && VR[1] == 'N') ||
      (VR[0] == 'O' && (VR[1] == 'B' || VR[1] == 'W'));
  }
};

std::string TagName(uint16_t group, uint16_t number)
{
  std::ostringstream s;
  s << '(' << std::hex << std::uppercase << std::setfill('0') << std::setw(4) << group << ','
    << std::setw(4) << number << ')';
  return s.str();
}

/// Reads element headers and skips their values: the file's bytes are never held whole.
class Walker
{
public:
  Walker(std::istream& in, uint64_t size)
    : In(in)
    , Size(size)
  {
  }

  std::string Problem;

  /// The file meta elements (group 0002, always explicit little endian) from \a start; leaves the
  /// transfer syntax in \a syntax and returns where the data set begins.
  bool Meta(uint64_t start, std::string& syntax, uint64_t& dataSet)
  {
    uint64_t at = start;
    const Encoding meta;
    Element e;
    while (at + 8 <= Size && this->Peek(at, meta, e) && e.Group == 0x0002)
    {
      if (!this->Header(at, meta, e) || !this->Fits(e, Size))
      {
        return false;
      }
      if (e.Is(0x0002, 0x0000) && e.Length == 4)
      {
        // The group length GDCM reads the meta group by: it must end inside the file.
        std::array<uint8_t, 4> v{};
        In.seekg(static_cast<std::streamoff>(e.Value));
        In.read(reinterpret_cast<char*>(v.data()), 4);
        In.clear();
        const uint64_t group = U32(v.data(), false);
        if (e.Value + 4 + group > Size)
        {
          Problem = "the file meta group claims " + std::to_string(group) + " bytes, but " +
            std::to_string(Size - e.Value - 4) + " remain";
          return false;
        }
      }
      if (e.Is(0x0002, 0x0010) && e.Length < 128)
      {
        syntax.assign(e.Length, '\0');
        In.seekg(static_cast<std::streamoff>(e.Value));
        In.read(&syntax[0], e.Length);
        syntax.erase(syntax.find_last_not_of(std::string(" \0", 2)) + 1);
      }
      at = e.Value + e.Length;
    }
    dataSet = at;
    return Problem.empty();
  }

  /// The elements from \a at to \a end. Inside an item of undefined length (\a delimited) the
  /// walk ends after its delimiter, which must come before \a end.
  bool DataSet(uint64_t at,
    uint64_t end,
    const Encoding& encoding,
    int depth,
    bool delimited,
    uint64_t* after = nullptr)
  {
    if (depth > MaximumDicomNesting)
    {
      Problem = "sequences nest more than " + std::to_string(MaximumDicomNesting) + " deep";
      return false;
    }
    Element e;
    while (at < end)
    {
      if (end - at < 8)
      {
        // Up to three stray bytes after the last element: readers ignore them. From a whole tag
        // on, GDCM reads an element and asserts on the missing rest.
        if (end - at >= 4)
        {
          Problem = "the file ends inside a data element's header";
          return false;
        }
        at = end;
        break;
      }
      if (!this->Header(at, encoding, e))
      {
        return false;
      }
      // The meta group's elements all come first (Meta reads them); GDCM asserts on one met
      // among the data set's.
      if (depth == 0 && e.Group == 0x0002)
      {
        Problem = "file meta element " + TagName(e.Group, e.Number) +
          " stands among the data set's elements";
        return false;
      }
      if (e.Group == ItemGroup && e.Number == ItemEnd)
      {
        if (delimited)
        {
          if (after)
          {
            *after = e.Value;
          }
          return true;
        }
        at = e.Value;
        continue;
      }
      if (e.Length == Undefined)
      {
        if (!e.MayBeUndefined())
        {
          Problem = "data element " + TagName(e.Group, e.Number) + " of VR " +
            std::string(e.VR, 2) + " has an undefined length";
          return false;
        }
        // PS3.5 §6.2.2: a UN value of undefined length is encoded implicit little endian.
        const Encoding inner =
          e.VR[0] == 'U' && e.VR[1] == 'N' ? Encoding{ false, false } : encoding;
        const bool fragments = !e.IsSequence() && e.VR[0] == 'O';
        if (!this->Items(e, e.Value, end, true, inner, depth, fragments, at))
        {
          return false;
        }
        continue;
      }
      if (!this->Fits(e, end))
      {
        return false;
      }
      const uint64_t valueEnd = e.Value + e.Length;
      if (e.IsSequence() && !this->Items(e, e.Value, valueEnd, false, encoding, depth, false, at))
      {
        return false;
      }
      at = valueEnd;
    }
    if (delimited)
    {
      Problem = "the file ends inside a sequence item (no item delimiter)";
      return false;
    }
    if (after)
    {
      *after = at;
    }
    return true;
  }

private:
  std::istream& In;
  const uint64_t Size;

  uint16_t U16(const uint8_t* p, bool big) const
  {
    return big ? static_cast<uint16_t>(p[0] << 8 | p[1]) : static_cast<uint16_t>(p[1] << 8 | p[0]);
  }
  uint32_t U32(const uint8_t* p, bool big) const
  {
    return big ? (uint32_t{ p[0] } << 24 | uint32_t{ p[1] } << 16 | uint32_t{ p[2] } << 8 | p[3])
               : (uint32_t{ p[3] } << 24 | uint32_t{ p[2] } << 16 | uint32_t{ p[1] } << 8 | p[0]);
  }

  /// The tag at \a at, without judging it.
  bool Peek(uint64_t at, const Encoding& encoding, Element& e)
  {
    std::array<uint8_t, 4> b{};
    In.seekg(static_cast<std::streamoff>(at));
    if (!In.read(reinterpret_cast<char*>(b.data()), 4))
    {
      In.clear();
      return false;
    }
    e.Group = U16(&b[0], encoding.BigEndian);
    e.Number = U16(&b[2], encoding.BigEndian);
    return true;
  }

  /// The element header at \a at: tag, VR where the encoding writes one, length.
  bool Header(uint64_t at, const Encoding& encoding, Element& e)
  {
    std::array<uint8_t, 12> b{};
    const uint64_t avail = std::min<uint64_t>(12, Size - std::min(at, Size));
    In.seekg(static_cast<std::streamoff>(at));
    In.read(reinterpret_cast<char*>(b.data()), static_cast<std::streamsize>(avail));
    In.clear();
    if (avail < 8)
    {
      Problem = "the file ends inside a data element's header";
      return false;
    }
    // Group 0002 is little endian in every encoding.
    const bool big = encoding.BigEndian && U16(&b[0], false) != 0x0002;
    e.Group = U16(&b[0], big);
    e.Number = U16(&b[2], big);
    e.VR[0] = e.VR[1] = 0;
    const bool hasVR =
      encoding.Explicit && e.Group != ItemGroup && std::isupper(b[4]) && std::isupper(b[5]);
    if (!hasVR && e.Group == 0x0002)
    {
      // PS3.10 §7.1: the file meta elements are explicit little endian, always (GDCM asserts).
      Problem = "file meta element " + TagName(e.Group, e.Number) + " has no value representation";
      return false;
    }
    if (!hasVR)
    {
      // Implicit, item tags, or an implicit element inside an explicit data set (some writers
      // mix them; GDCM reads such files, so the walk follows them the same way).
      e.Length = U32(&b[4], big);
      e.Value = at + 8;
      return true;
    }
    e.VR[0] = static_cast<char>(b[4]);
    e.VR[1] = static_cast<char>(b[5]);
    if (!IsKnownVR(e.VR))
    {
      Problem = "data element " + TagName(e.Group, e.Number) + " has no value representation '" +
        std::string(e.VR, 2) + "'";
      return false;
    }
    if (HasLongLength(e.VR))
    {
      if (avail < 12)
      {
        Problem = "the file ends inside the header of data element " + TagName(e.Group, e.Number);
        return false;
      }
      e.Length = U32(&b[8], big);
      e.Value = at + 12;
    }
    else
    {
      e.Length = U16(&b[6], big);
      e.Value = at + 8;
    }
    return true;
  }

  bool Fits(const Element& e, uint64_t end)
  {
    const uint64_t left = end > e.Value ? end - e.Value : 0;
    if (e.Length <= left)
    {
      return true;
    }
    std::ostringstream s;
    s << "data element " << TagName(e.Group, e.Number) << " claims " << e.Length << " bytes, but "
      << left << " remain";
    Problem = s.str();
    return false;
  }

  /// The items of sequence (or encapsulated pixel data) \a owner, from \a at: up to \a end, or to
  /// the sequence delimiter when \a undefined. Fragments of pixel data are skipped unread.
  bool Items(const Element& owner,
    uint64_t at,
    uint64_t end,
    bool undefined,
    const Encoding& encoding,
    int depth,
    bool fragments,
    uint64_t& after)
  {
    Element item;
    while (at < end || undefined)
    {
      if (end < at + 8 || !this->Header(at, Encoding{ false, encoding.BigEndian }, item))
      {
        Problem =
          "the sequence of data element " + TagName(owner.Group, owner.Number) + " is cut short";
        return false;
      }
      if (item.Group == ItemGroup && item.Number == SequenceEnd && undefined)
      {
        after = item.Value;
        return true;
      }
      if (item.Group != ItemGroup || item.Number != Item)
      {
        Problem = "the sequence of data element " + TagName(owner.Group, owner.Number) + " holds " +
          TagName(item.Group, item.Number) + " where an item belongs";
        return false;
      }
      if (item.Length == Undefined)
      {
        if (fragments)
        {
          Problem = "a fragment of data element " + TagName(owner.Group, owner.Number) +
            " has an undefined length";
          return false;
        }
        if (!this->DataSet(item.Value, end, encoding, depth + 1, true, &at))
        {
          return false;
        }
        continue;
      }
      if (!this->Fits(item, end))
      {
        return false;
      }
      if (!fragments &&
        !this->DataSet(item.Value, item.Value + item.Length, encoding, depth + 1, false))
      {
        return false;
      }
      at = item.Value + item.Length;
    }
    after = end;
    return true;
  }
};

/// Where the elements start: after the preamble and "DICM", or at 0 for a file without them
/// (GDCM reads any file as a data set from its first byte when "DICM" is not at 128).
uint64_t DicomStart(std::ifstream& in, bool& magic)
{
  std::array<char, PreambleBytes + 4> head{};
  in.read(head.data(), head.size());
  const std::streamsize got = in.gcount();
  in.clear();
  magic = got == static_cast<std::streamsize>(head.size()) &&
    std::string(head.data() + PreambleBytes, 4) == "DICM";
  return magic ? PreambleBytes + 4 : 0;
}
}

namespace
{
/// A deflated data set (PS3.5 A.5: raw deflate after the meta group) screened as the explicit
/// little-endian one it inflates to.
std::string DeflatedDataSetProblem(std::istream& in, uint64_t dataSet, uint64_t size)
{
  std::vector<char> packed(static_cast<size_t>(size - dataSet));
  in.seekg(static_cast<std::streamoff>(dataSet));
  in.read(packed.data(), static_cast<std::streamsize>(packed.size()));
  in.clear();
  z_stream z{};
  if (inflateInit2(&z, -MAX_WBITS) != Z_OK)
  {
    return "";
  }
  std::string data;
  std::array<char, 1 << 16> chunk{};
  z.next_in = reinterpret_cast<Bytef*>(packed.data());
  z.avail_in = static_cast<uInt>(packed.size());
  int status = Z_OK;
  while (status == Z_OK && data.size() <= MaximumInflatedBytes)
  {
    z.next_out = reinterpret_cast<Bytef*>(chunk.data());
    z.avail_out = static_cast<uInt>(chunk.size());
    status = inflate(&z, Z_NO_FLUSH);
    data.append(chunk.data(), chunk.size() - z.avail_out);
  }
  inflateEnd(&z);
  if (data.size() > MaximumInflatedBytes)
  {
    return "the deflated data set inflates to more than " +
      std::to_string(MaximumInflatedBytes >> 20) + " MiB";
  }
  // Z_BUF_ERROR: the stream stops short of its end, and readers take what inflated.
  if (status != Z_STREAM_END && status != Z_BUF_ERROR)
  {
    return "the deflated data set is not a deflate stream";
  }
  std::istringstream inflated(data);
  Walker walk(inflated, data.size());
  walk.DataSet(0, data.size(), Encoding{}, 0, false);
  return walk.Problem;
}
}

bool LooksLikeDicom(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  bool magic = false;
  if (in)
  {
    DicomStart(in, magic);
  }
  return magic;
}

std::string DicomStructureProblem(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const uint64_t size = std::filesystem::file_size(path, ec);
  if (!in || ec)
  {
    return "";
  }
  bool magic = false;
  const uint64_t start = DicomStart(in, magic);
  if (size < start + MinimumElementBytes)
  {
    // GDCM asserts on a marked file with no whole element after its mark.
    return magic ? "the file ends after its DICOM mark, with no data element"
                 : "the file is shorter than one data element";
  }
  Walker walk(in, size);
  std::string syntax;
  uint64_t dataSet = 0;
  if (!walk.Meta(start, syntax, dataSet))
  {
    return walk.Problem;
  }
  if (dataSet + MinimumElementBytes > size)
  {
    // GDCM asserts on a file that ends with its meta group.
    return "the file holds its file meta group only, no data set";
  }
  if (syntax == DeflatedSyntax)
  {
    return DeflatedDataSetProblem(in, dataSet, size);
  }
  Encoding encoding;
  if (!magic)
  {
    // Without the mark, a file is DICOM only if it starts as one does: with its file meta group
    // or with group 0008 (ACR-NEMA style); GDCM's guesses at anything else end in assertions.
    std::array<uint8_t, 2> g{};
    in.seekg(0);
    in.read(reinterpret_cast<char*>(g.data()), g.size());
    in.clear();
    const int group = g[1] << 8 | g[0];
    if (group != 0x0002 && group != 0x0008)
    {
      return "the file starts with neither the DICOM preamble nor a group 0002 or 0008 element";
    }
  }
  if (syntax.empty() && !magic)
  {
    // No meta header: an old file whose first element says whether it writes VRs.
    std::array<char, 6> b{};
    in.seekg(static_cast<std::streamoff>(dataSet));
    in.read(b.data(), b.size());
    in.clear();
    encoding.Explicit = std::isupper(static_cast<unsigned char>(b[4])) &&
      std::isupper(static_cast<unsigned char>(b[5]));
  }
  else
  {
    encoding.Explicit = syntax != ImplicitSyntax;
    encoding.BigEndian = syntax == BigEndianSyntax;
  }
  walk.DataSet(dataSet, size, encoding, 0, false);
  return walk.Problem;
}
}
