#!/usr/bin/env python3
"""Writes the bad v7.3 (HDF5) state-space MAT-files of state_space_bad_input_test.cc, laid out as
MATLAB writes v7.3 files (512-byte user block with the MAT header, MATLAB_class attributes as
NUL-terminated strings, cells as datasets of object references into #refs#). Run from the
repository root (Debian python3-h5py):
    /usr/bin/python3 tests/validation/bad_input/state_space/make_bad_v73_files.py
cyclic_cell_v73.mat: variable A is a 1 x 1 cell whose element is A itself (matio 1.5.23 follows
  the reference forever: SIGSEGV);
struct_A_v73.mat: variable A is a struct (an HDF5 group with a field 'value').
"""
import os
import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
HEADER = (b"MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: Sun Dec 20 03:00:00 2026 "
          b"HDF5 schema 1.00 .").ljust(116) + b"\0" * 8 + b"\x00\x02IM"


def matlab_class(obj, name):
    t = h5py.h5t.C_S1.copy()
    t.set_size(len(name))
    t.set_strpad(h5py.h5t.STR_NULLTERM)
    a = h5py.h5a.create(obj.id, b"MATLAB_class", t, h5py.h5s.create(h5py.h5s.SCALAR))
    a.write(np.array(name, dtype="S%d" % len(name)), mtype=t)


def write(path, fill):
    with h5py.File(path, "w", userblock_size=512) as f:
        fill(f)
        b = f.create_dataset("B", data=np.array([[0.0, 1.0]]))  # HDF5 stores MATLAB's 2 x 1 transposed
        matlab_class(b, b"double")
    with open(path, "r+b") as fh:
        fh.write(HEADER.ljust(512, b"\0"))


def cyclic(f):
    d = f.create_dataset("A", (1, 1), dtype=h5py.special_dtype(ref=h5py.Reference))
    matlab_class(d, b"cell")
    d[0, 0] = d.ref


def struct(f):
    g = f.create_group("A")
    matlab_class(g, b"struct")
    v = g.create_dataset("value", data=np.array([[0.0, -4.0], [1.0, -0.4]]))
    matlab_class(v, b"double")


write(os.path.join(HERE, "cyclic_cell_v73.mat"), cyclic)
write(os.path.join(HERE, "struct_A_v73.mat"), struct)
print("done")
