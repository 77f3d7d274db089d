#!/usr/bin/python3
"""mknifti.py: NIfTI test files and what nibabel says about them, for tests/test_nifti.c.

  mknifti.py make DIR     writes the files into DIR and DIR/manifest.txt, one line a file:
      ok NAME VOLUME NCOMP NX NY NZ UNIT A0 .. A11 WX WY WZ
          nibabel's affine (A, row-major 3x4, in the file's units; UNIT converts them to
          millimetres), the world position of voxel (1, 2, 3) by nibabel's apply_affine
          (in the file's units), and NAME.f64: the voxels of volume VOLUME as nibabel reads
          them (float64, x fastest, components side by side);
      err NAME VOLUME STATUS TEXT   the reader must fail with STATUS and a message
          holding TEXT.
  mknifti.py check FILE A0 .. A11 VALUES.f64
      exits 0 when nibabel reads FILE with that affine (to 1e-6) and those float32 values.

Headers are made with nibabel's header classes and the voxels written after them by hand,
so the scaling, byte order and codes are exactly those asked for. Runs with Debian 12's
/usr/bin/python3 and python3-nibabel.
"""
import gzip
import os
import struct
import sys

import numpy as np
import nibabel as nib
from nibabel.affines import apply_affine

OUT = None
MANIFEST = []


def rotation(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    x, y, z = axis
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                     [y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s],
                     [z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)]])


def affine(linear, offset):
    a = np.eye(4)
    a[:3, :3] = linear
    a[:3, 3] = offset
    return a


def write(name, data, dtype, version=1, endian='<', sform=None, qform=None, zooms=None,
          slope=None, inter=None, units='mm', rgb=False):
    """Writes data (x, y, z[, t]) as a single-file NIfTI; returns the path."""
    hdr = (nib.Nifti1Header if version == 1 else nib.Nifti2Header)(endianness=endian)
    hdr.set_data_shape(data.shape[:-1] if rgb else data.shape)
    hdr.set_data_dtype(dtype)
    if zooms is not None:
        hdr.set_zooms(zooms)
    if qform is not None:
        hdr.set_qform(qform, code=1)
    if sform is not None:
        hdr.set_sform(sform, code=2)
    if slope is not None:
        hdr['scl_slope'] = slope
        hdr['scl_inter'] = inter
    hdr.set_xyzt_units(units)
    offset = 352 if version == 1 else 544
    hdr['vox_offset'] = offset
    path = os.path.join(OUT, name)
    if rgb:
        raw = np.ascontiguousarray(np.transpose(data, (3, 0, 1, 2)).ravel(order='F'), np.uint8)
        body = raw.tobytes()
    else:
        body = np.asarray(data).astype(hdr.get_data_dtype()).tobytes(order='F')
    f = gzip.open(path, 'wb') if name.endswith('.gz') else open(path, 'wb')
    with f:
        hdr.write_to(f)
        f.write(b'\0' * (offset - f.tell()))
        f.write(body)
    return path


def expect(name, volume=0, unit=1.0):
    """Adds an 'ok' line from what nibabel reads back."""
    img = nib.load(os.path.join(OUT, name))
    arr = np.asanyarray(img.dataobj)
    if arr.dtype.names:  # RGB24: a structured array
        arr = np.stack([arr[n] for n in arr.dtype.names], axis=-1).astype(np.float64)
        ncomp = 3
        vals = np.transpose(arr, (3, 0, 1, 2)).ravel(order='F')
    else:
        ncomp = 1
        if arr.ndim > 3:
            arr = arr.reshape(arr.shape[:3] + (-1,), order='F')[..., volume]
        vals = np.asarray(arr, np.float64).ravel(order='F')
    vals.astype('<f8').tofile(os.path.join(OUT, name + '.f64'))
    shape = img.shape[:3] + (1,) * (3 - len(img.shape[:3]))
    a = img.affine[:3, :].ravel()
    w = apply_affine(img.affine, [1, 2, 3])
    MANIFEST.append('ok %s %d %d %d %d %d %.17g %s %s' % (
        name, volume, ncomp, shape[0], shape[1], shape[2], unit,
        ' '.join('%.17g' % x for x in a), ' '.join('%.17g' % x for x in w)))


def expect_error(name, status, text, volume=0):
    MANIFEST.append('err %s %d %s %s' % (name, volume, status, text))


def ramp(shape, lo, hi, dtype):
    n = int(np.prod(shape))
    return np.linspace(lo, hi, n).round().astype(dtype).reshape(shape, order='F') \
        if np.dtype(dtype).kind in 'iu' else \
        np.linspace(lo, hi, n).astype(dtype).reshape(shape, order='F')


def make(out):
    global OUT
    OUT = out
    os.makedirs(out, exist_ok=True)
    rng = np.random.default_rng(14)
    s = (4, 3, 5)
    flipped = affine(np.diag([-2.0, 3.0, -1.5]), [10.0, -4.0, 7.5])
    oblique = affine(rotation([1, 2, 3], 0.7) @ np.diag([0.8, 1.1, 2.5]), [-20.5, 3.25, 11.0])
    qonly = affine(rotation([0, 1, 1], -1.1) @ np.diag([1.25, 0.5, 2.0]), [5.0, 6.0, -7.0])
    qflip = affine(rotation([2, -1, 0.5], 2.2) @ np.diag([1.0, 1.0, -3.0]), [0.5, 0.25, 0.0])

    # Data types, both versions, both byte orders, .nii and .nii.gz, and the affines.
    write('u8_flipped.nii', ramp(s, 0, 255, np.uint8), np.uint8, sform=flipped)
    expect('u8_flipped.nii')
    write('i16_scaled_oblique.nii.gz', ramp(s, -32768, 32767, np.int16), np.int16,
          sform=oblique, qform=flipped, slope=0.5, inter=-3.0)
    expect('i16_scaled_oblique.nii.gz')
    f = rng.normal(0, 100, s).astype(np.float32)
    f[1, 1, 1] = np.nan  # read as 0
    write('f32_be_qform.nii', f, np.float32, endian='>', qform=qonly)
    expect('f32_be_qform.nii')
    write('f32_qfac.nii.gz', f, np.float32, qform=qflip)
    expect('f32_qfac.nii.gz')
    # Neither form: NIfTI's method 1 (voxel sizes, no offset). nibabel's img.affine is its
    # own centred, x-flipped guess here, so the line gives method 1 directly.
    d = rng.normal(0, 1e6, s)
    write('f64_neither.nii', d, np.float64, zooms=(1.5, 2.0, 2.5))
    expect('f64_neither.nii')
    fields = ['ok', 'f64_neither.nii', '0', '1', '4', '3', '5', '1',
              '1.5', '0', '0', '0', '0', '2', '0', '0', '0', '0', '2.5', '0', '1.5', '4', '7.5']
    MANIFEST[-1] = ' '.join(fields)
    write('i32_metres.nii', ramp(s, -2**31, 2**31 - 1, np.int32), np.int32, sform=oblique,
          units='meter')
    expect('i32_metres.nii', unit=1000.0)
    write('u16_be_micron.nii.gz', ramp(s, 0, 65535, np.uint16), np.uint16, endian='>',
          sform=flipped, units='micron')
    expect('u16_be_micron.nii.gz', unit=0.001)
    write('i8.nii', ramp(s, -128, 127, np.int8), np.int8, sform=flipped, slope=0.25, inter=1.0)
    expect('i8.nii')
    write('u32.nii.gz', ramp(s, 0, 2**32 - 1, np.uint32), np.uint32, sform=oblique)
    expect('u32.nii.gz')
    write('slope0.nii', ramp(s, 0, 255, np.uint8), np.uint8, sform=flipped, slope=0.0,
          inter=5.0)
    expect('slope0.nii')
    write('slopenan.nii', ramp(s, 0, 255, np.uint8), np.uint8, sform=flipped,
          slope=float('nan'), inter=5.0)
    expect('slopenan.nii')
    # NIfTI-2.
    write('n2_f32.nii', f, np.float32, version=2, sform=oblique)
    expect('n2_f32.nii')
    write('n2_i16_be_scaled.nii.gz', ramp(s, -32768, 32767, np.int16), np.int16, version=2,
          endian='>', sform=flipped, slope=-0.125, inter=100.0)
    expect('n2_i16_be_scaled.nii.gz')
    write('n2_i64.nii', ramp(s, -2**40, 2**40, np.int64), np.int64, version=2, qform=qonly)
    expect('n2_i64.nii')
    write('n2_u64_be.nii', ramp(s, 0, 2**50, np.uint64), np.uint64, version=2, endian='>',
          sform=flipped)
    expect('n2_u64_be.nii')
    # 4-D: volume 1 of 3, then out of range.
    t = rng.normal(0, 1, (4, 3, 2, 3)).astype(np.float32)
    write('f32_4d.nii.gz', t, np.float32, sform=flipped)
    expect('f32_4d.nii.gz', volume=1)
    expect_error('f32_4d.nii.gz', 'INVALID', 'has 3 volumes', volume=3)
    # RGB24 (three components).
    rgb = rng.integers(0, 256, (4, 3, 5, 3)).astype(np.uint8)
    write('rgb24.nii', rgb, np.dtype([('R', 'u1'), ('G', 'u1'), ('B', 'u1')]), sform=flipped,
          rgb=True)
    expect('rgb24.nii')
    # Errors.
    write('complex.nii', np.zeros(s, np.complex64), np.complex64, sform=flipped)
    expect_error('complex.nii', 'FORMAT', 'COMPLEX64')
    whole = open(os.path.join(out, 'u8_flipped.nii'), 'rb').read()
    open(os.path.join(out, 'truncated.nii'), 'wb').write(whole[:-7])
    expect_error('truncated.nii', 'FORMAT', 'truncated')
    open(os.path.join(out, 'header_only.nii'), 'wb').write(whole[:348])
    expect_error('header_only.nii', 'FORMAT', 'truncated')
    gz = open(os.path.join(out, 'f32_4d.nii.gz'), 'rb').read()
    open(os.path.join(out, 'truncated.nii.gz'), 'wb').write(gz[:len(gz) * 2 // 3])
    expect_error('truncated.nii.gz', 'FORMAT', 'truncated')
    open(os.path.join(out, 'truncated_tail.nii.gz'), 'wb').write(gz[:-4])
    expect_error('truncated_tail.nii.gz', 'FORMAT', 'truncated')
    gz = open(os.path.join(out, 'i16_scaled_oblique.nii.gz'), 'rb').read()
    open(os.path.join(out, 'gz_header_cut.nii.gz'), 'wb').write(gz[:30])
    expect_error('gz_header_cut.nii.gz', 'FORMAT', 'gz_header_cut.nii.gz')
    open(os.path.join(out, 'text.nii'), 'w').write('this is not a NIfTI file\n' * 40)
    expect_error('text.nii', 'FORMAT', 'not a NIfTI file')
    open(os.path.join(out, 'empty.nii'), 'wb').close()
    expect_error('empty.nii', 'FORMAT', 'not a NIfTI file')
    zero = bytearray(whole)
    struct.pack_into('<h', zero, 40 + 2 * 2, 0)  # dim[2] = 0
    open(os.path.join(out, 'zero_dim.nii'), 'wb').write(bytes(zero))
    expect_error('zero_dim.nii', 'FORMAT', 'dimension 2 has size 0')
    analyze = bytearray(whole)
    analyze[344:348] = b'\0\0\0\0'
    open(os.path.join(out, 'analyze.nii'), 'wb').write(bytes(analyze))
    expect_error('analyze.nii', 'FORMAT', 'ANALYZE')
    expect_error('missing.nii', 'IO', 'cannot open')
    with open(os.path.join(out, 'manifest.txt'), 'w') as m:
        m.write('\n'.join(MANIFEST) + '\n')


def check(path, numbers, values):
    img = nib.load(path)
    want = np.array([float(x) for x in numbers]).reshape(3, 4)
    got = img.affine[:3, :]
    vals = np.fromfile(values, '<f8')
    data = np.asarray(img.get_fdata(), np.float64).ravel(order='F')
    ok = np.allclose(got, want, rtol=1e-6, atol=1e-6) and data.shape == vals.shape and \
        np.array_equal(data, vals.astype(np.float32).astype(np.float64))
    if img.header['qform_code'] > 0:  # the qform must say the same as the sform
        ok = ok and np.allclose(img.get_qform()[:3, :], want, rtol=1e-6, atol=1e-6)
    if not ok:
        print('# nibabel affine %s, qform %s, data %s' % (
            got.tolist(), img.get_qform().tolist(), data[:6].tolist()))
    return 0 if ok else 1


if __name__ == '__main__':
    if len(sys.argv) == 3 and sys.argv[1] == 'make':
        make(sys.argv[2])
    elif len(sys.argv) == 16 and sys.argv[1] == 'check':
        sys.exit(check(sys.argv[2], sys.argv[3:15], sys.argv[15]))
    else:
        sys.exit(__doc__)
