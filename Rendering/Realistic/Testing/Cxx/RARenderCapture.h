// Rendering tests' shared step: one off-screen frame of a renderer, read back as an image.
#ifndef RARenderCapture_h
#define RARenderCapture_h

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"

namespace ratest
{
/// Renders \a renderer off screen at \a width x \a height (no multisampling, so the pixels are
/// reproducible) and returns the RGB frame.
inline vtkSmartPointer<vtkImageData> Capture(vtkRenderer* renderer, int width, int height)
{
  vtkNew<vtkRenderWindow> window;
  window->OffScreenRenderingOn();
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  window->RemoveRenderer(renderer);
  return image;
}
}

#endif
