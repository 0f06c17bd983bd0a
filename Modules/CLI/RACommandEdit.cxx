// rapid-anatomy edit: interactive contour editing on the CT (paper §3), writing the edited
// contours (for `segment --edits`) and the corrected label map.
#include "RACommand.h"

#include "vtkCallbackCommand.h"
#include "vtkImageData.h"
#include "vtkInteractorEventRecorder.h"
#include "vtkInteractorStyleImage.h"
#include "vtkPolyData.h"
#include "vtkRAContourEditor.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace ra
{
namespace
{
struct EditOptions
{
  std::string CT, Labels, Contours, CorrectedLabels, Playback, Record;
  int Label = 1;
  int Slice = -1;
  std::vector<int> Size{ 900, 900 };
};

struct Session
{
  EditOptions Options;
  vtkRAContourEditor* Editor = nullptr;
  int Saves = 0;
};

void Save(Session& session)
{
  vtkSmartPointer<vtkPolyData> contours = session.Editor->GetEditedContours();
  WriteMesh(contours, session.Options.Contours);
  WriteImage(session.Editor->GetCorrectedLabels(), session.Options.CorrectedLabels);
  ++session.Saves;
  std::cerr << "rapid-anatomy: saved " << session.Editor->GetNumberOfEditedSlices()
            << " edited slice(s) to " << session.Options.Contours << " and "
            << session.Options.CorrectedLabels << std::endl;
}

void OnSave(vtkObject*, unsigned long, void* clientData, void*)
{
  Save(*static_cast<Session*>(clientData));
}
}

void AddEditCommand(CLI::App& app)
{
  auto* cmd = app.add_subcommand("edit",
    "Edit an organ's contours on the CT slice by slice: drag nodes, click on a contour to add "
    "one, Delete to remove one, Up/Down to change slice, 's' to save, 'q' to quit (saves)");
  auto o = std::make_shared<EditOptions>();
  cmd->add_option("--ct", o->CT, "CT image shown under the contours")->required();
  cmd->add_option("--labels", o->Labels, "Label map whose contours are edited")->required();
  cmd->add_option("--label", o->Label, "Label to edit (default 1)");
  cmd->add_option("--slice", o->Slice, "Slice to start on (default: the label's largest)");
  cmd->add_option("--contours", o->Contours, "Edited contours to write (.vtp)")->required();
  cmd
    ->add_option("--corrected-labels",
      o->CorrectedLabels,
      "Corrected label map to write (.nii.gz, .nrrd, .mha)")
    ->required();
  cmd->add_option("--playback",
    o->Playback,
    "Play a recorded interaction (vtkInteractorEventRecorder format) instead of waiting for "
    "the user, then save and exit");
  cmd->add_option("--record", o->Record, "Record the interaction to this file");
  cmd->add_option("--size", o->Size, "Window size W H")->expected(2);
  cmd->callback(
    [o]()
    {
      CheckOutputFile(o->Contours);
      CheckOutputFile(o->CorrectedLabels);
      if (!o->Playback.empty() && !std::ifstream(o->Playback))
      {
        throw CommandError(o->Playback + ": cannot read the recorded interaction");
      }
      const char* display = std::getenv("DISPLAY");
      if (!display || !*display)
      {
        throw CommandError("no X display to edit on: run it in a desktop session, or under "
                           "xvfb-run with --playback for a scripted edit");
      }
      vtkSmartPointer<vtkImageData> ct = ReadImage(o->CT);
      vtkSmartPointer<vtkImageData> labels = ReadImage(o->Labels);

      vtkNew<vtkRenderWindow> window;
      window->SetSize(o->Size[0], o->Size[1]);
      window->SetWindowName("rapid-anatomy edit");
      vtkNew<vtkRenderWindowInteractor> interactor;
      interactor->SetRenderWindow(window);
      vtkNew<vtkInteractorStyleImage> style;
      interactor->SetInteractorStyle(style);
      vtkNew<vtkRAContourEditor> editor;
      editor->SetImage(ct);
      editor->SetLabels(labels);
      editor->SetLabel(o->Label);
      Session session{ *o, editor };
      vtkNew<vtkCallbackCommand> onSave;
      onSave->SetCallback(&OnSave);
      onSave->SetClientData(&session);
      editor->AddObserver(vtkRAContourEditor::SaveEvent, onSave);
      // The editor's own error becomes the one-line message.
      std::string problem;
      vtkNew<vtkCallbackCommand> onError;
      onError->SetCallback(
        [](vtkObject*, unsigned long, void* clientData, void* callData) {
          *static_cast<std::string*>(clientData) =
            callData ? static_cast<const char*>(callData) : "";
        });
      onError->SetClientData(&problem);
      editor->AddObserver(vtkCommand::ErrorEvent, onError);
      if (!editor->Initialize(interactor, o->Slice))
      {
        throw CommandError(o->Labels + ": " + VtkErrorText(problem.c_str()));
      }
      interactor->Initialize();
      window->Render();

      vtkNew<vtkInteractorEventRecorder> recorder;
      recorder->SetInteractor(interactor);
      if (!o->Record.empty())
      {
        recorder->SetFileName(o->Record.c_str());
        recorder->On();
        recorder->Record();
      }
      if (!o->Playback.empty())
      {
        recorder->SetFileName(o->Playback.c_str());
        recorder->Play();
      }
      else
      {
        interactor->Start();
      }
      recorder->Stop();
      recorder->Off();
      Save(session);
      nlohmann::json summary = { { "edited_slices", editor->GetNumberOfEditedSlices() },
        { "slice", editor->GetSlice() },
        { "contours", o->Contours },
        { "corrected_labels", o->CorrectedLabels } };
      std::cout << summary.dump(2) << std::endl;
    });
}
}
