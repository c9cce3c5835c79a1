#!/usr/bin/env python3
"""Writes corpus/mat/variable_named_twice_sparse_indices_as_doubles_asks_1gb.mat (752 bytes).

A v5 .mat naming "track" twice: first a struct whose one field is a sparse array with its
indices typed as doubles (matio then reads 16 bytes for 8 and takes the next tag from the data,
where one declares 1 GB), then a complete struct of t, x, y. The reader checked the second and
matio read the first, by name. Usage: make_named_twice.py OUT.mat
"""
import struct, sys
def tag(t, n): return struct.pack('<II', t, n)
def pad(b): return b + b'\0' * ((8 - len(b) % 8) % 8)
def element(t, payload): return tag(t, len(payload)) + pad(payload)
miINT8, miINT32, miUINT32, miDOUBLE, miMATRIX = 1, 5, 6, 9, 14
def header(cls, dims, name, nzmax=0):
    out = tag(miUINT32, 8) + struct.pack('<II', cls, nzmax)
    out += element(miINT32, struct.pack('<%di' % len(dims), *dims))
    out += element(miINT8, name)
    return out
def doubles(name, values):
    body = header(6, [len(values), 1], name) + element(miDOUBLE, struct.pack('<%dd' % len(values), *values))
    return element(miMATRIX, body)
def damaged_sparse(name):
    body = header(5, [3, 1], name, nzmax=3)
    # ir: 8 bytes typed as doubles, which matio reads as 2 indices of 8 bytes each, so it takes
    # the jc tag from jc's data, where a tag declaring 1 GB lies
    body += element(miDOUBLE, struct.pack('<2i', 0, 1))
    body += element(miINT32, struct.pack('<II', miINT32, 0x3FF80000))
    body += element(miDOUBLE, struct.pack('<3d', 1, 2, 3))
    return element(miMATRIX, body)
def struct_of(name, fields):
    width = 32
    body = header(2, [1, 1], name)
    body += struct.pack('<HHI', miINT32, 4, width)
    names = b''.join(n.ljust(width, b'\0') for n, _ in fields)
    body += element(miINT8, names)
    for _, f in fields: body += f
    return element(miMATRIX, body)
text = b'MATLAB 5.0 MAT-file, SharkSim test: a variable named twice'.ljust(116, b' ')
out = text + b'\0' * 8 + struct.pack('<H', 0x0100) + b'IM'
out += struct_of(b'track', [(b'lon', damaged_sparse(b''))])
out += struct_of(b'track', [(b't', doubles(b'', [0, 1, 2])), (b'x', doubles(b'', [0, 1, 2])),
                            (b'y', doubles(b'', [0, 1, 2]))])
open(sys.argv[1], 'wb').write(out)
