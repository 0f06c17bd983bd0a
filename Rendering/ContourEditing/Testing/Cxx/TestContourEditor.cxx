// The contour editor driven by a recorded interaction played back (vtkInteractorEventRecorder),
// as VTK's own widget tests are; it renders, so it runs under Xvfb (see CMakeLists.txt).
#include "vtkContourRepresentation.h"
#include "vtkContourWidget.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInteractorEventRecorder.h"
#include "vtkInteractorStyleImage.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRAAbdominalPhantomSource.h"
#include "vtkRAContourEditor.h"
#include "vtkRAMixtureOfGaussiansSegmentation.h"
#include "vtkRAOrganPreset.h"
#include "vtkRAPropagationLearningSegmentation.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace
{
int SliceCount(vtkImageData* labels, int label, int k)
{
  int dims[3];
  labels->GetDimensions(dims);
  vtkDataArray* v = labels->GetPointData()->GetScalars();
  int count = 0;
  for (vtkIdType n = 0; n < static_cast<vtkIdType>(dims[0]) * dims[1]; ++n)
  {
    count += v->GetTuple1(n + static_cast<vtkIdType>(k) * dims[0] * dims[1]) == label;
  }
  return count;
}

std::string Event(const char* name, int x, int y, const char* key = "0", int code = 0)
{
  std::ostringstream s;
  // Stream version 1.1: EventName X Y modifiers keycode repeatCount keySym.
  s << name << " " << x << " " << y << " 0 " << code << " " << (code ? 1 : 0) << " " << key << "\n";
  return s.str();
}
}

TEST(ContourEditor, DraggedNodeGrowsItsSliceAndRestartsPropagation)
{
  vtkNew<vtkRAAbdominalPhantomSource> phantom;
  phantom->SetDimensions(128, 128);
  phantom->SetPixelSpacing(3.0);
  phantom->SetSliceSpacing(3.0);
  phantom->SetNumberOfSlices(40);
  phantom->Update();
  vtkImageData* ct = vtkImageData::SafeDownCast(phantom->GetOutputDataObject(0));
  vtkImageData* labels = vtkImageData::SafeDownCast(phantom->GetOutputDataObject(1));
  const int label = vtkRAAbdominalPhantomSource::Gallbladder;

  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 400);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkNew<vtkInteractorStyleImage> style;
  interactor->SetInteractorStyle(style);
  vtkNew<vtkRAContourEditor> editor;
  editor->SetImage(ct);
  editor->SetLabels(labels);
  editor->SetLabel(label);
  ASSERT_TRUE(editor->Initialize(interactor));
  interactor->Initialize();
  window->Render();
  const int k = editor->GetSlice();
  ASSERT_GE(editor->GetNumberOfContourWidgets(), 1);
  EXPECT_EQ(editor->GetNumberOfEditedSlices(), 0);

  // Drag the first node of the first contour 25 pixels outward, then go one slice up.
  auto* rep =
    vtkContourRepresentation::SafeDownCast(editor->GetContourWidget(0)->GetRepresentation());
  const int nodes = rep->GetNumberOfNodes();
  ASSERT_GE(nodes, 3);
  double centre[2] = { 0, 0 }, node[2];
  for (int n = 0; n < nodes; ++n)
  {
    double p[2];
    rep->GetNthNodeDisplayPosition(n, p);
    centre[0] += p[0] / nodes;
    centre[1] += p[1] / nodes;
  }
  rep->GetNthNodeDisplayPosition(0, node);
  const double dx = node[0] - centre[0], dy = node[1] - centre[1];
  const double length = std::hypot(dx, dy);
  ASSERT_GT(length, 1.0);
  const int x0 = static_cast<int>(std::lround(node[0])),
            y0 = static_cast<int>(std::lround(node[1]));
  std::string events = "# StreamVersion 1.1\n";
  events += Event("MouseMoveEvent", x0, y0);
  events += Event("LeftButtonPressEvent", x0, y0);
  int x = x0, y = y0;
  for (int step = 1; step <= 5; ++step)
  {
    x = static_cast<int>(std::lround(node[0] + 5 * step * dx / length));
    y = static_cast<int>(std::lround(node[1] + 5 * step * dy / length));
    events += Event("MouseMoveEvent", x, y);
  }
  events += Event("LeftButtonReleaseEvent", x, y);
  events += Event("KeyPressEvent", x, y, "Up", 0);
  events += Event("KeyReleaseEvent", x, y, "Up", 0);

  vtkNew<vtkInteractorEventRecorder> recorder;
  recorder->SetInteractor(interactor);
  recorder->ReadFromInputStringOn();
  recorder->SetInputString(events.c_str());
  recorder->Play();
  recorder->Off();

  EXPECT_EQ(editor->GetSlice(), k + 1);
  ASSERT_EQ(editor->GetNumberOfEditedSlices(), 1);
  vtkSmartPointer<vtkImageData> corrected = editor->GetCorrectedLabels();
  const int before = SliceCount(labels, label, k), after = SliceCount(corrected, label, k);
  std::cout << "slice " << k << ": " << before << " voxels before, " << after
            << " after the drag\n";
  EXPECT_GT(after, before);
  EXPECT_EQ(SliceCount(corrected, label, k + 1), SliceCount(labels, label, k + 1));

  // The edits restart propagation: their slice is taken as drawn.
  vtkSmartPointer<vtkPolyData> edits = editor->GetEditedContours();
  ASSERT_GT(edits->GetNumberOfLines(), 0);
  vtkNew<vtkRAOrganPreset> preset;
  preset->Load("gallbladder");
  double seed[3];
  vtkRAAbdominalPhantomSource::GetOrganSeedPoint(label, seed);
  vtkNew<vtkRAMixtureOfGaussiansSegmentation> start;
  start->SetInputData(ct);
  start->SetPreset(preset);
  start->SetSeedPoint(seed);
  vtkNew<vtkRAPropagationLearningSegmentation> propagation;
  propagation->SetInputData(ct);
  propagation->SetInitialSegmentationConnection(start->GetOutputPort());
  propagation->SetEditedContoursData(edits);
  propagation->SetPreset(preset);
  propagation->SetSeedPoint(seed);
  propagation->Update();
  EXPECT_EQ(propagation->GetEditedSlices(), 1);
  EXPECT_EQ(SliceCount(propagation->GetOutput(), 1, k), after);
}
