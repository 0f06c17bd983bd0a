"""Hostile image files for the reader tests, made in folder argument 1: NaN, infinite, absurd
spacings (with and without an orientation), headers claiming far more voxels than the file holds,
a missing data file, garbage compressed data, an unknown voxel type, a 4-D series, random bytes."""
import gzip
import os
import random
import struct
import sys

out = sys.argv[1]
rng = random.Random(7)  # the same bytes every run
os.makedirs(out, exist_ok=True)


def nifti(name, dims, pixdim, datatype=2, bitpix=8, data=None, gz=False, qform=0):
    h = bytearray(348)
    struct.pack_into('<i', h, 0, 348)
    d = [len(dims)] + list(dims) + [1] * (7 - len(dims))
    struct.pack_into('<8h', h, 40, *d)
    struct.pack_into('<h', h, 70, datatype)
    struct.pack_into('<h', h, 72, bitpix)
    pd = [1.0] + list(pixdim) + [1.0] * (7 - len(pixdim))
    struct.pack_into('<8f', h, 76, *pd)
    struct.pack_into('<f', h, 108, 352.0)
    struct.pack_into('<h', h, 252, qform)  # qform_code
    struct.pack_into('<h', h, 254, 0)  # sform_code
    h[344:348] = b'n+1\0'
    n = 1
    for x in dims: n *= x
    body = bytes(h) + b'\0' * 4 + (data if data is not None else b'\0' * (n * bitpix // 8))
    path = os.path.join(out, name)
    if gz:
        with gzip.open(path, 'wb') as f: f.write(body)
    else:
        open(path, 'wb').write(body)


nifti('nan-spacing.nii', (8, 8, 4), (float('nan'), 1.0, 1.0))
nifti('inf-spacing.nii', (8, 8, 4), (1.0, float('inf'), 1.0))
nifti('huge-spacing.nii', (8, 8, 4), (1e30, 1.0, 1.0))
nifti('tiny-spacing.nii', (8, 8, 4), (1.0, 1.0, 1e-9))
nifti('huge-dims.nii', (30000, 30000, 30000), (1.0, 1.0, 1.0), data=b'\0' * 1000)
nifti('four-d.nii', (8, 8, 4, 3), (1.0, 1.0, 1.0, 1.0))
nifti('bad-type.nii', (8, 8, 4), (1.0, 1.0, 1.0), datatype=1234, bitpix=8)
open(os.path.join(out, 'huge.mhd'), 'w').write('ObjectType = Image\nNDims = 3\nDimSize = 100000 100000 100000\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nElementDataFile = huge.raw\n')
open(os.path.join(out, 'huge.raw'), 'wb').write(b'\0' * 100)
open(os.path.join(out, 'missing-data.mhd'), 'w').write('ObjectType = Image\nNDims = 3\nDimSize = 8 8 4\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nElementDataFile = not-there.raw\n')
open(os.path.join(out, 'huge.nrrd'), 'wb').write(b'NRRD0004\ntype: uchar\ndimension: 3\nsizes: 100000 100000 100000\nspacings: 1 1 1\nencoding: raw\n\n' + b'\0' * 100)
open(os.path.join(out, 'garbage-gzip.nrrd'), 'wb').write(b'NRRD0004\ntype: uchar\ndimension: 3\nsizes: 8 8 4\nspacings: 1 1 1\nencoding: gzip\n\n' + bytes(rng.getrandbits(8) for _ in range(200)))
open(os.path.join(out, 'nan-spacing.nrrd'), 'wb').write(b'NRRD0004\ntype: uchar\ndimension: 3\nsizes: 8 8 4\nspacings: nan 1 1\nencoding: raw\n\n' + b'\0' * 256)
open(os.path.join(out, 'huge-spacing.mhd'), 'w').write('ObjectType = Image\nNDims = 3\nDimSize = 8 8 4\nElementSpacing = 1e30 1 1\nElementType = MET_UCHAR\nElementDataFile = ok.raw\n')
open(os.path.join(out, 'ok.raw'), 'wb').write(b'\0' * 256)
# A MetaImage header with a control character (fuzzing made such headers, and ones with bytes
# outside ASCII or very long lines, that ITK's MetaIO reads and writes past its buffers on).
open(os.path.join(out, 'control-char.mha'), 'wb').write(b'\x03ObjectType = Image\nNDims = 3\nDimSize = 8 8 4\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n' + bytes(256))
# A numbered MetaImage file pattern whose step is 0 (ITK's MetaIO divides by it).
open(os.path.join(out, 'pattern.mhd'), 'w').write('ObjectType = Image\nNDims = 3\nDimSize = 8 8 4\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nElementDataFile = slice%03d.raw 1 4 0\n')
open(os.path.join(out, 'random.nii.gz'), 'wb').write(bytes(rng.getrandbits(8) for _ in range(4000)))
nifti('nan-spacing-qform.nii', (8, 8, 4), (float('nan'), 1.0, 1.0), qform=1)
nifti('inf-spacing-qform.nii.gz', (8, 8, 4), (1.0, float('inf'), 1.0), qform=1, gz=True)
