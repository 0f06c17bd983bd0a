/**
 * \class vtkRAScenePageWriter
 * \brief Writes a scene's page: one HTML file that shows a glTF scene in any browser, offline,
 * and in a headset through WebXR.
 *
 * The page holds the viewer (three.js and the project's own script, bundled at build time and
 * compiled into this library) and the .glb itself, base64-encoded: a page opened from file://
 * may not read files beside it, so embedding is what lets one file open from a disk, a USB
 * stick or any static server alike. The viewer lists the organs by the names in the nodes'
 * extras (vtkRAModelExporter writes them), shows and hides, fades, isolates and clips them,
 * names the organ clicked with its volume and size, measures distances, and in VR lays the
 * patient on a table at life size. The title is HTML-escaped; organ names reach the page only
 * as text. The page is written under a temporary name and renamed when complete.
 */
#ifndef vtkRAScenePageWriter_h
#define vtkRAScenePageWriter_h

#include "RapidAnatomyRenderingWebViewerModule.h"
#include "vtkObject.h"

#include <string>

class RAPIDANATOMYRENDERINGWEBVIEWER_EXPORT vtkRAScenePageWriter : public vtkObject
{
public:
  static vtkRAScenePageWriter* New();
  vtkTypeMacro(vtkRAScenePageWriter, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The glTF binary (.glb) the page shows.
  vtkSetFilePathMacro(SceneFileName);
  vtkGetFilePathMacro(SceneFileName);

  /// The page to write (.html).
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);

  /// The page's title and heading, any UTF-8 text (default "RapidAnatomy scene").
  vtkSetStringMacro(Title);
  vtkGetStringMacro(Title);

  /// Writes the page. Returns false, with an error naming the file, on failure.
  bool Write();

  /// \a text with &, <, >, " and ' as HTML character references.
  static std::string EscapeHTML(const std::string& text);

protected:
  vtkRAScenePageWriter();
  ~vtkRAScenePageWriter() override;

private:
  vtkRAScenePageWriter(const vtkRAScenePageWriter&) = delete;
  void operator=(const vtkRAScenePageWriter&) = delete;

  char* SceneFileName = nullptr;
  char* FileName = nullptr;
  char* Title = nullptr;
};

#endif
