#include "vtkRAAbdominalPhantomSource.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace
{
using Vec3 = std::array<double, 3>;

// Implicit shapes return an approximate signed distance in mm (negative inside). Only its sign
// and its value within a voxel or two of the surface matter (occupancy ramps over one voxel).

double Ellipsoid(const Vec3& p, const Vec3& c, const Vec3& r, double tiltX = 0.0)
{
  double q[3] = { p[0] - c[0], p[1] - c[1], p[2] - c[2] };
  if (tiltX != 0.0)
  {
    const double cs = std::cos(tiltX), sn = std::sin(tiltX);
    const double y = cs * q[1] - sn * q[2], z = sn * q[1] + cs * q[2];
    q[1] = y;
    q[2] = z;
  }
  const double s = std::sqrt(
    q[0] * q[0] / (r[0] * r[0]) + q[1] * q[1] / (r[1] * r[1]) + q[2] * q[2] / (r[2] * r[2]));
  return (s - 1.0) * std::min(r[0], std::min(r[1], r[2]));
}

/// Elliptic cylinder along z.
double CylinderZ(const Vec3& p, double cx, double cy, double rx, double ry)
{
  const double dx = (p[0] - cx) / rx, dy = (p[1] - cy) / ry;
  return (std::sqrt(dx * dx + dy * dy) - 1.0) * std::min(rx, ry);
}

/// Polynomial smooth minimum: joins two lobes without a crease.
double SmoothUnion(double a, double b, double k)
{
  const double h = std::max(k - std::fabs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

double Subtract(double a, double b, double margin)
{
  return std::max(a, -(b - margin));
}

enum Part
{
  Body,
  Wall,
  Cavity,
  LungsPart,
  RightKidneyPart,
  LeftKidneyPart,
  SpleenPart,
  LiverPart,
  LiverVessels,
  GallbladderPart,
  AortaPart,
  Disc,
  SpinePart,
  NumberOfParts
};

/// Signed distances of every part at p (patient LPS mm: +x left, +y posterior, +z superior).
void Evaluate(const Vec3& p, double f[NumberOfParts])
{
  f[Body] = CylinderZ(p, 0, 5, 165, 120);
  f[Wall] = CylinderZ(p, 0, 5, 150, 105);
  f[Cavity] = CylinderZ(p, 0, 8, 140, 95);

  const double rightKidney = Ellipsoid(p, { -72, 52, -72 }, { 27, 32, 55 }, 0.12);
  const double leftKidney = Ellipsoid(p, { 72, 48, -62 }, { 26, 31, 53 }, -0.12);
  const double spleen = Ellipsoid(p, { 92, 38, 30 }, { 30, 48, 55 });
  const double gallbladder = Ellipsoid(p, { -42, -52, -48 }, { 17, 19, 36 }, 0.45);
  double liver = SmoothUnion(
    Ellipsoid(p, { -68, 0, 8 }, { 70, 75, 70 }), Ellipsoid(p, { 18, -42, 38 }, { 62, 34, 34 }), 20);
  liver = Subtract(liver, gallbladder, 3.0);
  liver = Subtract(liver, rightKidney, 3.0);
  liver = std::max(liver, f[Cavity]);
  const double aorta = CylinderZ(p, 22, 32, 12, 12);

  // Vertebrae 27 mm tall separated by 6 mm discs; bone (body and arch) rings the spinal canal.
  const double vertebralBody = CylinderZ(p, 0, 72, 22, 19);
  const double canal = CylinderZ(p, 0, 104, 9, 9);
  const double arch = std::max(CylinderZ(p, 0, 104, 16, 16), -canal);
  const double period = 33.0;
  const double zz = p[2] + 4.0 - period * std::floor((p[2] + 4.0) / period) - period * 0.5;
  const double inVertebra = std::fabs(zz) - 13.5;
  const double spineColumn = std::min(vertebralBody, arch);
  f[SpinePart] = std::max(spineColumn, inVertebra);
  f[Disc] = std::max(vertebralBody, -inVertebra);

  double lungs = std::min(
    Ellipsoid(p, { -78, 15, 135 }, { 62, 82, 95 }), Ellipsoid(p, { 80, 15, 130 }, { 58, 80, 90 }));
  lungs = Subtract(lungs, liver, 2.0);
  lungs = Subtract(lungs, spleen, 2.0);
  lungs = Subtract(lungs, std::min(aorta, spineColumn), 3.0);
  f[LungsPart] = std::max(lungs, f[Cavity]);

  f[RightKidneyPart] = rightKidney;
  f[LeftKidneyPart] = leftKidney;
  f[SpleenPart] = Subtract(spleen, leftKidney, 2.0);
  f[LiverPart] = liver;
  // Contrast-filled hepatic veins: brighter tubes inside the liver, labelled liver as
  // segmentations do, so the organ is not one flat intensity.
  f[LiverVessels] =
    std::max(std::min(CylinderZ(p, -62, 8, 6, 6), CylinderZ(p, -20, -10, 5, 5)), liver);
  f[GallbladderPart] = gallbladder;
  f[AortaPart] = aorta;
}

struct Layer
{
  Part Shape;
  double HU;
  int Label;
};

// Painted in order; a later layer covers an earlier one by its occupancy.
const Layer Layers[] = {
  { Body, -100, 0 },
  { Wall, 45, 0 },
  { Cavity, -70, 0 },
  { LungsPart, -850, vtkRAAbdominalPhantomSource::Lungs },
  { RightKidneyPart, 165, vtkRAAbdominalPhantomSource::RightKidney },
  { LeftKidneyPart, 165, vtkRAAbdominalPhantomSource::LeftKidney },
  { SpleenPart, 112, vtkRAAbdominalPhantomSource::Spleen },
  { LiverPart, 104, vtkRAAbdominalPhantomSource::Liver },
  { LiverVessels, 165, vtkRAAbdominalPhantomSource::Liver },
  { GallbladderPart, 12, vtkRAAbdominalPhantomSource::Gallbladder },
  { AortaPart, 190, vtkRAAbdominalPhantomSource::Aorta },
  { Disc, 85, 0 },
  { SpinePart, 420, vtkRAAbdominalPhantomSource::Spine },
};
} // namespace

vtkStandardNewMacro(vtkRAAbdominalPhantomSource);

vtkRAAbdominalPhantomSource::vtkRAAbdominalPhantomSource()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

const char* vtkRAAbdominalPhantomSource::GetLabelName(int label)
{
  static const char* const names[NumberOfLabels] = { "background",
    "liver",
    "gallbladder",
    "right kidney",
    "left kidney",
    "spleen",
    "spine",
    "aorta",
    "lungs" };
  return label >= 0 && label < NumberOfLabels ? names[label] : nullptr;
}

bool vtkRAAbdominalPhantomSource::GetOrganSeedPoint(int label, double seed[3])
{
  // Deep inside each shape of Evaluate(), away from the vessels, the gallbladder and the kidneys.
  static const double seeds[NumberOfLabels][3] = { { 0, 0, 0 },
    { -85, -15, 10 },
    { -42, -52, -48 },
    { -72, 52, -72 },
    { 72, 48, -62 },
    { 92, 38, 30 },
    { 0, 0, 0 },
    { 0, 0, 0 },
    { 0, 0, 0 } };
  const bool known = label == Liver || label == Gallbladder || label == RightKidney ||
    label == LeftKidney || label == Spleen;
  if (known)
  {
    std::copy(seeds[label], seeds[label] + 3, seed);
  }
  return known;
}

int vtkRAAbdominalPhantomSource::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  const int extent[6] = {
    0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0, this->NumberOfSlices - 1
  };
  const double spacing[3] = { this->PixelSpacing, this->PixelSpacing, this->SliceSpacing };
  const double origin[3] = { -0.5 * (this->Dimensions[0] - 1) * spacing[0],
    -0.5 * (this->Dimensions[1] - 1) * spacing[1],
    -0.5 * (this->NumberOfSlices - 1) * spacing[2] };
  const double direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  for (int port = 0; port < 2; ++port)
  {
    vtkInformation* info = outputVector->GetInformationObject(port);
    info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    info->Set(vtkDataObject::SPACING(), spacing, 3);
    info->Set(vtkDataObject::ORIGIN(), origin, 3);
    info->Set(vtkDataObject::DIRECTION(), direction, 9);
    vtkDataObject::SetPointDataActiveScalarInfo(info, port == 0 ? VTK_SHORT : VTK_UNSIGNED_CHAR, 1);
  }
  return 1;
}

int vtkRAAbdominalPhantomSource::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  if (this->Dimensions[0] < 2 || this->Dimensions[1] < 2)
  {
    vtkErrorMacro("Dimensions " << this->Dimensions[0] << " x " << this->Dimensions[1]
                                << " are too small; give at least 2 x 2 pixels.");
    return 0;
  }
  vtkImageData* ct = vtkImageData::GetData(outputVector, 0);
  vtkImageData* labels = vtkImageData::GetData(outputVector, 1);
  const int nx = this->Dimensions[0], ny = this->Dimensions[1], nz = this->NumberOfSlices;
  const double spacing[3] = { this->PixelSpacing, this->PixelSpacing, this->SliceSpacing };
  const double origin[3] = {
    -0.5 * (nx - 1) * spacing[0], -0.5 * (ny - 1) * spacing[1], -0.5 * (nz - 1) * spacing[2]
  };
  for (vtkImageData* image : { ct, labels })
  {
    image->SetExtent(0, nx - 1, 0, ny - 1, 0, nz - 1);
    image->SetSpacing(spacing);
    image->SetOrigin(origin);
  }
  ct->AllocateScalars(VTK_SHORT, 1);
  labels->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  ct->GetPointData()->GetScalars()->SetName("HU");
  labels->GetPointData()->GetScalars()->SetName("Labels");
  short* hu = static_cast<short*>(ct->GetScalarPointer());
  unsigned char* lab = static_cast<unsigned char*>(labels->GetScalarPointer());
  std::vector<float> value(static_cast<size_t>(nx) * ny * nz);

  const double nearSurface = 2.0 * std::max(spacing[0], spacing[2]);
  const double step = 0.25 * std::min(spacing[0], spacing[2]);
  vtkSMPTools::For(0,
    nz,
    [&](vtkIdType k0, vtkIdType k1)
    {
      double f[NumberOfParts], g[3][NumberOfParts];
      for (vtkIdType k = k0; k < k1; ++k)
      {
        for (int j = 0; j < ny; ++j)
        {
          for (int i = 0; i < nx; ++i)
          {
            const Vec3 p{
              origin[0] + i * spacing[0], origin[1] + j * spacing[1], origin[2] + k * spacing[2]
            };
            Evaluate(p, f);
            bool near = false;
            for (double v : f)
            {
              near = near || std::fabs(v) < nearSurface;
            }
            if (near)
            {
              for (int a = 0; a < 3; ++a)
              {
                Vec3 q = p;
                q[a] += step;
                Evaluate(q, g[a]);
              }
            }
            double v = -1000.0;
            int label = 0;
            for (const Layer& layer : Layers)
            {
              const double d = f[layer.Shape];
              // Partial volume: the voxel's extent across the surface is its size along the
              // surface normal, which differs in-plane and across slices.
              double h = spacing[0];
              if (near)
              {
                double len2 = 0.0, proj2 = 0.0;
                for (int a = 0; a < 3; ++a)
                {
                  const double ga = (g[a][layer.Shape] - d) / step;
                  len2 += ga * ga;
                  proj2 += ga * ga * spacing[a] * spacing[a];
                }
                h = len2 > 1e-12 ? std::sqrt(proj2 / len2) : spacing[0];
              }
              const double occupancy = std::min(1.0, std::max(0.0, 0.5 - d / h));
              v += occupancy * (layer.HU - v);
              if (occupancy > 0.5 && layer.Label)
              {
                label = layer.Label;
              }
              else if (occupancy > 0.5 && label && layer.Label == 0)
              {
                label = 0; // a later unlabelled layer (a disc) covers it
              }
            }
            const size_t idx = (static_cast<size_t>(k) * ny + j) * nx + i;
            value[idx] = static_cast<float>(v);
            lab[idx] = static_cast<unsigned char>(label);
          }
        }
      }
    });
  this->UpdateProgress(0.8);

  // Noise drawn in one fixed order, so the volume depends on the seed alone.
  std::mt19937 random(this->Seed);
  std::normal_distribution<float> noise(0.0f, static_cast<float>(this->NoiseStandardDeviation));
  const bool noisy = this->NoiseStandardDeviation > 0.0;
  for (size_t n = 0; n < value.size(); ++n)
  {
    const float v = value[n] + (noisy ? noise(random) : 0.0f);
    hu[n] = static_cast<short>(std::lround(std::min(3071.0f, std::max(-1024.0f, v))));
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRAAbdominalPhantomSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: " << this->Dimensions[0] << " x " << this->Dimensions[1] << "\n";
  os << indent << "NumberOfSlices: " << this->NumberOfSlices << "\n";
  os << indent << "PixelSpacing: " << this->PixelSpacing << "\n";
  os << indent << "SliceSpacing: " << this->SliceSpacing << "\n";
  os << indent << "NoiseStandardDeviation: " << this->NoiseStandardDeviation << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
}
