/**
 * \class vtkRAContourEditor
 * \brief Interactive contour editing on the CT, slice by slice (paper §3: "the quality of the
 * output can be further enhanced by using an interactive contour editing tool").
 *
 * Shows one axial slice of the image (Window/Level) with the contours of one label of a label
 * map overlaid as vtkContourWidgets (one per loop). The user drags nodes, adds one by clicking on
 * the contour, deletes the active one with Delete or BackSpace, draws a new contour on a slice
 * without one (click nodes, click the first to close), and moves through slices with Up/Down
 * (or Page Up/Page Down); 's' saves (a SaveEvent for the application to handle).
 *
 * Every slice whose contours were changed is "edited". GetEditedContours() returns those slices'
 * contours in patient LPS mm, with the cell data SliceIndex and the field data SliceNormal that
 * vtkRALabelMapToContours writes, ready for vtkRAPropagationLearningSegmentation's edited input;
 * slices whose every contour was deleted are listed in the field data "ClearedSlices";
 * GetCorrectedLabels() returns the label map with those slices rewritten
 * (vtkRAContoursToLabelMap).
 *
 * The scene is drawn in the image's own axis-aligned frame (its direction matrix undone), so
 * oblique and flipped acquisitions are edited as they were scanned; contours go back to LPS on
 * output.
 */
#ifndef vtkRAContourEditor_h
#define vtkRAContourEditor_h

#include "RapidAnatomyRenderingContourEditingModule.h"
#include "vtkCommand.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <memory>

class vtkContourWidget;
class vtkImageData;
class vtkPolyData;
class vtkRenderWindowInteractor;
class vtkRenderer;

class RAPIDANATOMYRENDERINGCONTOUREDITING_EXPORT vtkRAContourEditor : public vtkObject
{
public:
  static vtkRAContourEditor* New();
  vtkTypeMacro(vtkRAContourEditor, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Invoked when the user asks to save ('s').
  enum
  {
    SaveEvent = vtkCommand::UserEvent + 1
  };

  ///@{
  /// The image shown (a CT in HU) and the label map edited (same grid).
  void SetImage(vtkImageData* image);
  void SetLabels(vtkImageData* labels);
  ///@}

  ///@{
  /// The label whose contours are edited. Default 1.
  vtkSetMacro(Label, int);
  vtkGetMacro(Label, int);
  ///@}

  ///@{
  /// Window and level of the image, HU. Defaults 400 and 40 (soft tissue).
  vtkSetMacro(ColorWindow, double);
  vtkGetMacro(ColorWindow, double);
  vtkSetMacro(ColorLevel, double);
  vtkGetMacro(ColorLevel, double);
  ///@}

  /// Builds the scene in \a interactor's render window, on \a slice (-1: the slice with the most
  /// of the label). Returns false, with an error, when the inputs do not fit together.
  bool Initialize(vtkRenderWindowInteractor* interactor, int slice = -1);

  /// Shows slice \a k (clamped to the image), keeping the edits of the slice left.
  void ShowSlice(int k);
  int GetSlice() const;

  /// The contour widgets of the slice shown (for scripted interaction and tests).
  int GetNumberOfContourWidgets() const;
  vtkContourWidget* GetContourWidget(int i) const;

  /// The slices edited so far (the one shown included).
  int GetNumberOfEditedSlices();

  /// Edited slices' contours, LPS mm (empty when nothing was edited).
  vtkSmartPointer<vtkPolyData> GetEditedContours();

  /// The label map with the edited slices rewritten from their contours.
  vtkSmartPointer<vtkImageData> GetCorrectedLabels();

  vtkRenderer* GetRenderer() const;

protected:
  vtkRAContourEditor();
  ~vtkRAContourEditor() override;

  int Label = 1;
  double ColorWindow = 400;
  double ColorLevel = 40;

private:
  vtkRAContourEditor(const vtkRAContourEditor&) = delete;
  void operator=(const vtkRAContourEditor&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
