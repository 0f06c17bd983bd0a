// vtkRAMeshWriter: every format is written, STL and PLY in binary, atomically, and from several
// threads at once (a scene writes its organs side by side).
#include "RATestSupport.h"

#include "vtkRAMeshWriter.h"

#include "vtkCellArray.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataReader.h"

#include <fstream>
#include <thread>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> Tetrahedron()
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  points->InsertNextPoint(0, 0, 1);
  vtkNew<vtkCellArray> faces;
  const vtkIdType f[4][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 0, 3, 2 } };
  for (const auto& t : f)
  {
    faces->InsertNextCell(3, t);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(faces);
  return mesh;
}

std::string Head(const std::string& path, size_t n)
{
  std::ifstream in(path, std::ios::binary);
  std::string s(n, '\0');
  in.read(&s[0], n);
  return s;
}
} // namespace

TEST(MeshWriter, WritesEveryFormat)
{
  const std::string dir = ratest::ScratchDir("mesh-writer");
  auto mesh = Tetrahedron();
  for (const char* ext : { ".vtp", ".stl", ".ply", ".obj" })
  {
    vtkNew<vtkRAMeshWriter> writer;
    writer->SetFileName((dir + "/tet" + ext).c_str());
    writer->SetInputData(mesh);
    EXPECT_EQ(writer->Write(), 1) << ext;
    EXPECT_EQ(writer->GetErrorCode(), 0u) << ext;
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((dir + "/tet.vtp").c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPolys(), 4);
  // Binary STL: 80-byte header, a count, 50 bytes per triangle.
  EXPECT_EQ(std::filesystem::file_size(dir + "/tet.stl"), 84u + 4u * 50u);
  EXPECT_NE(Head(dir + "/tet.ply", 40).find("format binary"), std::string::npos);
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
  {
    EXPECT_NE(e.path().filename().string()[0], '.') << "temporary file left: " << e.path();
    ++files;
  }
  EXPECT_EQ(files, 4u);
}

TEST(MeshWriter, RefusesUnknownExtensionAndMissingFolder)
{
  const std::string dir = ratest::ScratchDir("mesh-writer-fail");
  auto mesh = Tetrahedron();
  for (const std::string path : { dir + "/tet.xyz", dir + "/no/such/folder/tet.vtp" })
  {
    vtkNew<vtkRAMeshWriter> writer;
    vtkNew<ratest::MessageLog> log;
    log->Watch(writer);
    writer->SetFileName(path.c_str());
    writer->SetInputData(mesh);
    writer->Write();
    ASSERT_FALSE(log->Errors.empty()) << path;
    EXPECT_NE(writer->GetErrorCode(), 0u);
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(MeshWriter, WritesPLYFromSeveralThreadsAtOnce)
{
  // VTK's PLY code keeps one process-wide heap that each file's close frees: unguarded, two
  // threads writing PLY files free it twice.
  const std::string dir = ratest::ScratchDir("mesh-writer-threads");
  auto mesh = Tetrahedron();
  constexpr int Threads = 4, FilesEach = 200;
  std::vector<int> written(Threads, 0);
  std::vector<std::thread> threads;
  for (int k = 0; k < Threads; ++k)
  {
    threads.emplace_back(
      [&, k]()
      {
        for (int i = 0; i < FilesEach; ++i)
        {
          vtkNew<vtkRAMeshWriter> writer;
          writer->SetFileName(
            (dir + "/t" + std::to_string(k) + "-" + std::to_string(i) + ".ply").c_str());
          writer->SetInputData(mesh);
          written[k] += writer->Write();
        }
      });
  }
  for (std::thread& t : threads)
  {
    t.join();
  }
  for (int k = 0; k < Threads; ++k)
  {
    EXPECT_EQ(written[k], FilesEach) << "thread " << k;
  }
}
