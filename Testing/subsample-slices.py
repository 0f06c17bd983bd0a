#!/usr/bin/env python3
"""Writes every STEP-th slice of a label map as a MetaImage (the slice spacing STEP times the
input's): the same organs as a scanner with thicker slices would give them, for tests at slice
spacings the data folder does not have.

Usage: subsample-slices.py INPUT OUTPUT.mha STEP
"""
import os
import sys

from vtkmodules.vtkImagingCore import vtkExtractVOI
from vtkmodules.vtkIOImage import vtkMetaImageReader, vtkMetaImageWriter


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    source, target, step = sys.argv[1], sys.argv[2], int(sys.argv[3])
    reader = vtkMetaImageReader()
    reader.SetFileName(source)
    reader.Update()
    if reader.GetErrorCode() or reader.GetOutput().GetNumberOfPoints() == 0:
        sys.exit(f"{source}: not a MetaImage this script can read")
    every = vtkExtractVOI()
    every.SetInputConnection(reader.GetOutputPort())
    every.SetVOI(reader.GetOutput().GetExtent())
    every.SetSampleRate(1, 1, step)
    writer = vtkMetaImageWriter()
    writer.SetInputConnection(every.GetOutputPort())
    # Written beside the target and renamed: a test that reads it never sees half a file.
    partial = target[: -len(".mha")] + ".part.mha"
    writer.SetFileName(partial)
    writer.SetCompression(True)
    writer.Write()
    if writer.GetErrorCode():
        sys.exit(f"{target}: could not be written")
    os.replace(partial, target)


if __name__ == "__main__":
    main()
