#include "vtkRAScenePageWriter.h"

#include "vtkBase64Utilities.h"
#include "vtkObjectFactory.h"
#include "vtkRAAtomicFile.h"
#include "vtkRAScenePageTemplate.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkRAScenePageWriter);

namespace
{
/// glTF binary's magic number, "glTF" read as a little-endian 32-bit word.
constexpr unsigned char GLBMagic[4] = { 'g', 'l', 'T', 'F' };
/// Base64 text is written in lines of this many characters: editors and diff tools stay usable.
constexpr std::size_t Base64LineLength = 76;

void WriteBase64(std::ostream& out, const std::vector<unsigned char>& bytes)
{
  std::vector<unsigned char> text(4 * (bytes.size() / 3 + 1));
  const unsigned long length =
    vtkBase64Utilities::Encode(bytes.data(), static_cast<unsigned long>(bytes.size()), text.data());
  for (unsigned long at = 0; at < length; at += Base64LineLength)
  {
    out.write(reinterpret_cast<const char*>(text.data() + at),
      static_cast<std::streamsize>(std::min<unsigned long>(Base64LineLength, length - at)));
    out << '\n';
  }
}

std::string ReplaceAll(std::string text, const std::string& from, const std::string& to)
{
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
  {
    text.replace(at, from.size(), to);
  }
  return text;
}
} // namespace

vtkRAScenePageWriter::vtkRAScenePageWriter()
{
  this->SetTitle("RapidAnatomy scene");
}

vtkRAScenePageWriter::~vtkRAScenePageWriter()
{
  this->SetSceneFileName(nullptr);
  this->SetFileName(nullptr);
  this->SetTitle(nullptr);
}

std::string vtkRAScenePageWriter::EscapeHTML(const std::string& text)
{
  std::string out;
  out.reserve(text.size());
  for (char c : text)
  {
    switch (c)
    {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

bool vtkRAScenePageWriter::Write()
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "no page file name set.");
    return false;
  }
  const std::string page = this->FileName;
  if (!this->SceneFileName || !*this->SceneFileName)
  {
    vtkErrorMacro(<< page << ": no scene (.glb) set for the page.");
    return false;
  }
  const std::string scenePath = this->SceneFileName;
  std::ifstream in(scenePath, std::ios::binary);
  if (!in)
  {
    vtkErrorMacro(<< scenePath << ": cannot read the scene for " << page << ".");
    return false;
  }
  const std::vector<unsigned char> glb(
    (std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (glb.size() < 12 || !std::equal(GLBMagic, GLBMagic + 4, glb.begin()))
  {
    vtkErrorMacro(<< scenePath << ": not a glTF binary (.glb) file.");
    return false;
  }

  vtkRAAtomicFile file(page);
  const std::string problem = file.CheckWritable();
  if (!problem.empty())
  {
    vtkErrorMacro(<< page << ": " << problem);
    return false;
  }
  {
    std::ofstream out(file.GetTemporaryPath(), std::ios::binary);
    out << ReplaceAll(RAScenePageHead, "@RA_TITLE@", EscapeHTML(this->Title ? this->Title : ""));
    WriteBase64(out, glb);
    out << RAScenePageMiddle << RAScenePageScript << RAScenePageTail;
    if (!out.flush())
    {
      vtkErrorMacro(<< page << ": cannot write the page (disk full?).");
      return false;
    }
  }
  std::string error;
  if (!file.Commit(error))
  {
    vtkErrorMacro(<< page << ": " << error);
    return false;
  }
  return true;
}

void vtkRAScenePageWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SceneFileName: " << (this->SceneFileName ? this->SceneFileName : "(none)")
     << "\n";
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Title: " << (this->Title ? this->Title : "(none)") << "\n";
}
