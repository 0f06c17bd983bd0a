// The scene page writer: a page with the scene embedded and the title escaped, and for bad
// input an error naming the file with nothing written.
#include "RATestSupport.h"

#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkRAScenePageWriter.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace
{
/// The smallest valid glTF binary: the 12-byte header and a JSON chunk naming the version.
std::string SmallestGLB()
{
  std::string json = R"({"asset":{"version":"2.0"}})";
  json.resize((json.size() + 3) / 4 * 4, ' ');
  auto word = [](std::uint32_t v) {
    return std::string{ char(v), char(v >> 8), char(v >> 16), char(v >> 24) };
  };
  return "glTF" + word(2) + word(12 + 8 + static_cast<std::uint32_t>(json.size())) +
    word(static_cast<std::uint32_t>(json.size())) + "JSON" + json;
}

void WriteFile(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string ReadFile(const std::string& path)
{
  std::ostringstream text;
  text << std::ifstream(path, std::ios::binary).rdbuf();
  return text.str();
}

/// Writes a page and returns the errors reported (empty when it was written).
std::string WritePage(const std::string& glb, const std::string& html, const char* title)
{
  vtkNew<vtkRAScenePageWriter> writer;
  vtkNew<ratest::MessageLog> log;
  writer->AddObserver(vtkCommand::ErrorEvent, log);
  writer->SetSceneFileName(glb.c_str());
  writer->SetFileName(html.c_str());
  writer->SetTitle(title);
  const bool ok = writer->Write();
  EXPECT_EQ(ok, log->Errors.empty());
  return log->AllErrors();
}
} // namespace

TEST(ScenePageWriter, EmbedsTheSceneAndEscapesTheTitle)
{
  const std::string dir = ratest::ScratchDir("ScenePageWriter");
  WriteFile(dir + "/scene.glb", SmallestGLB());
  ASSERT_EQ(WritePage(dir + "/scene.glb", dir + "/index.html", "<b>liver</b> & \"gall\""), "");
  const std::string page = ReadFile(dir + "/index.html");
  EXPECT_NE(
    page.find("<title>&lt;b&gt;liver&lt;/b&gt; &amp; &quot;gall&quot;</title>"), std::string::npos);
  EXPECT_EQ(page.find("<b>liver"), std::string::npos);
  EXPECT_EQ(page.find("@RA_"), std::string::npos) << "a placeholder was left in the page";
  // "glTF" + version 2 in base64, the start of the embedded scene.
  EXPECT_NE(page.find(">Z2xURgIAAAA"), std::string::npos);
  // The data element and the viewer's script, nothing fetched from elsewhere.
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);
  EXPECT_NE(page.find("id=\"ra-scene-data\""), std::string::npos);
  EXPECT_GT(page.size(), 100000u) << "the viewer's bundled script is missing";
}

TEST(ScenePageWriter, EscapeHTML)
{
  EXPECT_EQ(vtkRAScenePageWriter::EscapeHTML("a<b>&'\"é"), "a&lt;b&gt;&amp;&#39;&quot;é");
}

TEST(ScenePageWriter, BadInputNamesTheFileAndWritesNothing)
{
  const std::string dir = ratest::ScratchDir("ScenePageWriterBad");
  WriteFile(dir + "/text.glb", "this is not a glTF binary file at all");
  WriteFile(dir + "/good.glb", SmallestGLB());
  const struct
  {
    std::string Glb, Html, Message;
  } cases[] = {
    { dir + "/missing.glb", dir + "/a.html", "missing.glb: cannot read the scene" },
    { dir + "/text.glb", dir + "/b.html", "text.glb: not a glTF binary (.glb) file" },
    { dir + "/good.glb", dir + "/no/such/folder/c.html", "c.html" },
  };
  for (const auto& c : cases)
  {
    const std::string errors = WritePage(c.Glb, c.Html, "scene");
    EXPECT_NE(errors.find(c.Message), std::string::npos) << errors;
    EXPECT_FALSE(std::filesystem::exists(c.Html));
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir))
  {
    EXPECT_EQ(entry.path().extension(), ".glb") << "left behind: " << entry.path();
  }
}
