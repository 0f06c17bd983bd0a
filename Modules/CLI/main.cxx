// rapid-anatomy: patient-specific anatomical models from CT, on the command line.
#include "RACommand.h"

#include "vtkRAAtomicFile.h"

#include "vtkLogger.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"

#include <CLI/CLI.hpp>

#include <csignal>
#include <iostream>

#include <unistd.h>

namespace
{
/// Messages from VTK objects nobody observes (executives, internal filters) reach stderr in the
/// tool's own one-line form; the executive's echo of a failed request is dropped because the
/// failing algorithm has already said why.
class QuietOutputWindow : public vtkOutputWindow
{
public:
  static QuietOutputWindow* New();
  vtkTypeMacro(QuietOutputWindow, vtkOutputWindow);

  void DisplayText(const char* text) override
  {
    std::string s = text ? text : "";
    if (s.find("returned failure for request") != std::string::npos)
    {
      return;
    }
    const auto marker = s.find("): ");
    if (marker != std::string::npos)
    {
      s = s.substr(marker + 3);
    }
    while (!s.empty() && s.back() == '\n')
    {
      s.pop_back();
    }
    std::cerr << "rapid-anatomy: vtk: " << s << "\n";
  }
  // VTK 9 sends these through its colourful logger by default; keep them one line each.
  void DisplayErrorText(const char* text) override { this->DisplayText(text); }
  void DisplayWarningText(const char* text) override { this->DisplayText(text); }
  void DisplayGenericWarningText(const char* text) override { this->DisplayText(text); }
  void DisplayDebugText(const char*) override {}
};
vtkStandardNewMacro(QuietOutputWindow);

/// Ctrl-C or SIGTERM: the temporary files of the writes under way go, so only complete files are
/// left, and the tool says so (only async-signal-safe calls here).
extern "C" void Interrupted(int signal)
{
  vtkRAAtomicFile::RemoveTemporaryFiles();
  const char message[] = "rapid-anatomy: interrupted; no file was left half-written\n";
  const ssize_t written = ::write(STDERR_FILENO, message, sizeof(message) - 1);
  (void)written;
  ::_exit(128 + signal);
}
}

int main(int argc, char** argv)
{
  // All VTK messages go through QuietOutputWindow; the logger would print them a second time.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<QuietOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
  std::signal(SIGINT, Interrupted);
  std::signal(SIGTERM, Interrupted);

  CLI::App app(
    "RapidAnatomy: CT scans and contours to watertight, VR-ready organ models", "rapid-anatomy");
  app.set_version_flag("--version", RAPIDANATOMY_VERSION);
  app.require_subcommand(1);
  ra::AddInfoCommand(app);
  ra::AddSegmentCommand(app);
  ra::AddEditCommand(app);
  ra::AddViewCommand(app);
  ra::AddReportCommand(app);
  ra::AddContoursCommand(app);
  ra::AddPhantomCommand(app);
  ra::AddSurfaceCommand(app);
  ra::AddBuildCommand(app);
  ra::AddSimplifyCommand(app);
  ra::AddRemeshCommand(app);
  ra::AddSceneCommand(app);
  ra::AddDemoCommand(app);
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    if (e.get_exit_code() == 0)
    {
      return app.exit(e); // --help, --version
    }
    std::cerr << "rapid-anatomy: error: " << e.what() << " (see 'rapid-anatomy --help')\n";
    return 2;
  }
  catch (const ra::PartialResult& e)
  {
    std::cerr << "rapid-anatomy: " << e.what() << "\n";
    return ra::PartialResult::ExitStatus;
  }
  catch (const std::exception& e)
  {
    std::cerr << "rapid-anatomy: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
