"""Hostile image files for the reader tests, made in folder argument 1: NaN, infinite, absurd
spacings (with and without an orientation), headers claiming far more voxels than the file holds,
a missing data file, garbage compressed data, an unknown voxel type, a 4-D series, random bytes."""
import gzip
import os
import random
import struct
import zlib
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


# DICOM: elements whose stated length the file cannot hold (GDCM allocates the stated length
# before reading, and aborts on an assertion after), and sequences nested past any real object.
LONG_VR = {b'OB', b'OD', b'OF', b'OL', b'OV', b'OW', b'SQ', b'SV', b'UC', b'UN', b'UR', b'UT', b'UV'}


def element(group, number, vr, value, length=None):
    if isinstance(value, str): value = value.encode()
    if len(value) % 2: value += b'\0' if vr in (b'UI', b'OB') else b' '
    n = len(value) if length is None else length
    if vr in LONG_VR: return struct.pack('<HH2sHI', group, number, vr, 0, n) + value
    return struct.pack('<HH2sH', group, number, vr, n) + value


def us(v): return struct.pack('<H', v)


def ct_slice(z, extra=b'', pixel_length=None, deflated=None):
    """A CT slice; `deflated`: None, or a function of the data set's bytes giving what the file
    holds after its meta group under the deflated transfer syntax."""
    syntax = '1.2.840.10008.1.2.1' if deflated is None else '1.2.840.10008.1.2.1.99'
    meta = (element(2, 1, b'OB', b'\0\1') + element(2, 2, b'UI', '1.2.840.10008.5.1.4.1.1.2')
            + element(2, 3, b'UI', '1.2.3.4.%d' % z) + element(2, 0x10, b'UI', syntax))
    data = (element(8, 0x16, b'UI', '1.2.840.10008.5.1.4.1.1.2') + element(8, 0x18, b'UI', '1.2.3.4.%d' % z)
            + element(8, 0x60, b'CS', 'CT') + element(0x20, 0xd, b'UI', '1.2.3') + element(0x20, 0xe, b'UI', '1.2.3.4')
            + element(0x20, 0x32, b'DS', '0\\0\\%d' % z) + element(0x20, 0x37, b'DS', '1\\0\\0\\0\\1\\0')
            + element(0x28, 2, b'US', us(1)) + element(0x28, 4, b'CS', 'MONOCHROME2')
            + element(0x28, 0x10, b'US', us(8)) + element(0x28, 0x11, b'US', us(8)) + element(0x28, 0x30, b'DS', '1\\1')
            + element(0x28, 0x100, b'US', us(16)) + element(0x28, 0x101, b'US', us(16))
            + element(0x28, 0x102, b'US', us(15)) + element(0x28, 0x103, b'US', us(1))
            + extra + element(0x7fe0, 0x10, b'OW', b'\0' * 128, pixel_length))
    if deflated is not None: data = deflated(data)
    return b'\0' * 128 + b'DICM' + element(2, 0, b'UL', struct.pack('<I', len(meta))) + meta + data


def deflate(data):
    packer = zlib.compressobj(9, zlib.DEFLATED, -15)
    return packer.compress(data) + packer.flush()


def ct_series(name, **last):
    """Three 8 x 8 slices; the last one made with `last`."""
    folder = os.path.join(out, name)
    os.makedirs(folder, exist_ok=True)
    for z in range(3):
        open(os.path.join(folder, 'slice%d' % z), 'wb').write(ct_slice(z, **(last if z == 2 else {})))


def nested(depth):
    """A sequence of undefined length holding one item that holds the next, `depth` deep."""
    body = b''
    for _ in range(depth):
        item = struct.pack('<HHI', 0xfffe, 0xe000, 0xffffffff) + body + struct.pack('<HHI', 0xfffe, 0xe00d, 0)
        body = (struct.pack('<HH2sHI', 0x0040, 0x0275, b'SQ', 0, 0xffffffff) + item
                + struct.pack('<HHI', 0xfffe, 0xe0dd, 0))
    return body


ct_series('dicom-ok')
ct_series('dicom-huge-element', extra=element(0x29, 0x1010, b'OB', b'\0' * 8, 0xB0000000))
ct_series('dicom-huge-pixels', pixel_length=0xFFFFFFF0)
ct_series('dicom-deep-sequences', extra=nested(40))
ct_series('dicom-undefined-text', extra=element(0x8, 0x2111, b'UT', b'', 0xffffffff))
open(os.path.join(out, 'dicom-truncated.dcm'), 'wb').write(ct_slice(0)[:-40])
# A series folder holding a text file beside its slices: the text is left out, not refused.
ct_series('dicom-with-readme')
open(os.path.join(out, 'dicom-with-readme', 'README.txt'), 'w').write('Exported by a viewer.\n')
# A file that ends with its meta group (GDCM asserts on one).
meta_only = element(2, 0x10, b'UI', '1.2.840.10008.1.2.1')
open(os.path.join(out, 'dicom-meta-only.dcm'), 'wb').write(
    b'\0' * 128 + b'DICM' + element(2, 0, b'UL', struct.pack('<I', len(meta_only))) + meta_only)
# A whole tag after the last element, and a mark with half an element after it (GDCM asserts
# on both; up to three stray bytes it ignores).
open(os.path.join(out, 'dicom-stray-tag.dcm'), 'wb').write(ct_slice(0) + struct.pack('<HH', 0x18, 0x1100))
ct_series('dicom-stray-bytes')
open(os.path.join(out, 'dicom-stray-bytes', 'slice2'), 'ab').write(b'\0\0\0')
open(os.path.join(out, 'dicom-mark-only.dcm'), 'wb').write(b'\0' * 128 + b'DICM' + struct.pack('<HH', 2, 0x10))
# A file meta element among the data set's (GDCM asserts on one).
open(os.path.join(out, 'dicom-meta-in-data-set.dcm'), 'wb').write(
    element(8, 0xe000, b'UI', '1.2.840.10008.1.2') + element(2, 0x12, b'UI', '1.3.6.1.4.1.22213'))
# The deflated transfer syntax: a series that inflates to good slices, and one whose data set
# is not a deflate stream (GDCM then allocated without bound).
ct_series('dicom-deflated', deflated=deflate)
ct_series('dicom-deflated-garbage', deflated=lambda data: b'DICM' + b'\xff' * 64)
# NDims in an exponent (MetaIO then loops for minutes).
open(os.path.join(out, 'exponent-ndims.mha'), 'w').write('NDims = 3e30\nDimSize = 8 8 4\nElementType = MET_UCHAR\nElementDataFile = ok.raw\n')
# A MetaImage header giving NDims twice (fuzzing found MetaIO then allocate without bound).
open(os.path.join(out, 'second-ndims.mha'), 'w').write('NDims = 1\nDimSizge\nNDims = 3\nDimSize = 8 8 4\nElementType = MET_UCHAR\nElementDataFile = ok.raw\n')
