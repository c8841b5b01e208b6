#!/usr/bin/env python3
"""mat5_read.py FILE.mat -- a MATLAB Level 5 MAT-file read without libmatio.

A second reader for test_formats: written from the format's published
description (MathWorks, "MAT-File Format", Level 5), with Python's
standard library only, so that a file libmatio writes and libmatio reads
back is also checked by code that shares nothing with it.

Reads the 128-byte header (text, subsystem offset, version 0x0100, the
endian indicator "IM" or "MI"), then each top-level data element: an
miMATRIX (type 14) of class mxDOUBLE_CLASS (6), real, with its
dimensions, its name and its real part (any numeric storage type, small
data elements included); miCOMPRESSED elements (type 15) are inflated
with zlib and read the same way.  Prints one line per variable:

    NAME ROWS COLS v1 v2 ...     (column-major, each as float.hex)

Exit status 1 with a message on anything it does not understand.
"""
import struct
import sys
import zlib

MI_MATRIX, MI_COMPRESSED = 14, 15
MX_DOUBLE = 6
# numeric storage types: struct code of one element
NUMERIC = {1: "b", 2: "B", 3: "h", 4: "H", 5: "i", 6: "I", 7: "f", 9: "d", 12: "q", 13: "Q"}


def fail(message):
    sys.stderr.write("mat5_read: %s\n" % message)
    sys.exit(1)


def elements(data, end):
    """(type, payload) of each data element in data, 8-byte aligned."""
    at = 0
    while at < len(data):
        if len(data) - at < 8:
            fail("a truncated tag at byte %d" % at)
        word, = struct.unpack(end + "I", data[at:at + 4])
        if word >> 16:                        # small data element: 2 + 2 bytes, data in 4
            kind, size = word & 0xFFFF, word >> 16
            yield kind, data[at + 4:at + 4 + size]
            at += 8
            continue
        kind, size = struct.unpack(end + "II", data[at:at + 8])
        payload = data[at + 8:at + 8 + size]
        if len(payload) != size:
            fail("element of type %d at byte %d runs past the end" % (kind, at))
        yield kind, payload
        at += 8 + size
        if kind != MI_COMPRESSED:
            at += -size % 8                   # padded to 8 bytes (compressed: not)


def numbers(kind, payload, end):
    code = NUMERIC.get(kind)
    if not code:
        fail("numbers stored as type %d" % kind)
    n = len(payload) // struct.calcsize(code)
    return [float(v) for v in struct.unpack("%s%d%s" % (end, n, code), payload)]


def matrix(payload, end):
    parts = list(elements(payload, end))
    if len(parts) < 4:
        fail("a matrix of %d parts" % len(parts))
    (k_flags, flags), (k_dims, dims), (k_name, name), (k_real, real) = parts[:4]
    flag_words = struct.unpack(end + "II", flags[:8])
    cls, complex_ = flag_words[0] & 0xFF, flag_words[0] & 0x0800
    if cls != MX_DOUBLE or complex_:
        fail("variable of class %d%s" % (cls, " (complex)" if complex_ else ""))
    shape = struct.unpack("%s%di" % (end, len(dims) // 4), dims)
    if len(shape) != 2:
        fail("a variable of %d dimensions" % len(shape))
    values = numbers(k_real, real, end)
    if len(values) != shape[0] * shape[1]:
        fail("'%s': %d numbers for %d x %d" % (name.decode(), len(values), *shape))
    return name.decode("ascii"), shape, values


def main():
    if len(sys.argv) != 2:
        fail("usage: mat5_read.py FILE.mat")
    with open(sys.argv[1], "rb") as f:
        data = f.read()
    if len(data) < 128:
        fail("shorter than the 128-byte header")
    endian = data[126:128]
    end = "<" if endian == b"IM" else ">" if endian == b"MI" else None
    if not end:
        fail("endian indicator %r" % endian)
    version, = struct.unpack(end + "H", data[124:126])
    if version != 0x0100:
        fail("version 0x%04x" % version)
    if not data[:116].startswith(b"MATLAB 5.0 MAT-file"):
        fail("header text %r" % data[:19])
    for kind, payload in elements(data[128:], end):
        if kind == MI_COMPRESSED:
            inner = list(elements(zlib.decompress(payload), end))
            if len(inner) != 1 or inner[0][0] != MI_MATRIX:
                fail("a compressed element that is not one matrix")
            kind, payload = inner[0]
        if kind != MI_MATRIX:
            fail("top-level element of type %d" % kind)
        name, shape, values = matrix(payload, end)
        print(name, shape[0], shape[1], " ".join(v.hex() for v in values))


main()
