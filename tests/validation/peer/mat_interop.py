#!/usr/bin/env python3
"""MAT-file interoperability check (SciPy side), run from the repository root after
tests/validation/peer/make_flexdyn_mat_files.sh (Debian: python3-scipy, python3-hdf5storage):
    /usr/bin/python3 tests/validation/peer/mat_interop.py
1. loads what FlexDyn wrote and writes what it sees to scipy/*_as_read.txt:
   flexdyn_two_mass.mat and flexdyn_results.mat with scipy.io.loadmat (Level 5 compressed),
   flexdyn_two_mass_v73.mat with hdf5storage.loadmat (v7.3 / HDF5; SciPy cannot read v7.3);
2. writes the files the MatInterop tests read: scipy_written.mat (savemat, uncompressed) and
   scipy_written_compressed.mat (do_compression=True) with the small system (names as a list ->
   char matrix and as an object array -> cell); scipy_peer_system_compressed.mat with the
   lightly damped 4-state system of mat_interop.m (C as int32, D as float32) and its eigenvalues
   by numpy.linalg.eigvals in scipy/peer_system_eig.txt (%.17g); hdf5storage_peer_system_v73.mat,
   the same system as a MATLAB v7.3 file (hdf5storage, matlab_compatible), names as cells, its
   MATLAB_class attributes rewritten as MATLAB writes them (see the function below).
"""
import os
import numpy as np
from scipy import io

HERE = os.path.dirname(os.path.abspath(__file__))


def names(v):
    """Char matrix (array of str) or cell (object array of arrays) -> list of str."""
    v = np.asarray(v)
    if v.dtype == object:
        return [str(np.asarray(e).ravel()[0]) if np.asarray(e).size else "" for e in v.ravel(order="F")]
    return [str(s).rstrip() for s in v.ravel()]


def show_state_space(S, path):
    with open(path, "w") as f:
        f.write("A " + repr(np.asarray(S["A"]).tolist()) + "\n")
        f.write("B " + repr(np.asarray(S["B"]).tolist()) + "\n")
        f.write("C shape %d %d\n" % np.asarray(S["C"]).shape)
        f.write("D shape %d %d\n" % np.asarray(S["D"]).shape)
        for key in ("state_names", "input_names", "output_names"):
            f.write(key + " " + ",".join(names(S[key])) + "\n")
        f.write("dtype A " + str(np.asarray(S["A"]).dtype) + "\n")


show_state_space(io.loadmat(os.path.join(HERE, "flexdyn_two_mass.mat")),
                 os.path.join(HERE, "scipy", "flexdyn_two_mass_as_read.txt"))
import hdf5storage  # noqa: E402  (only needed here)
show_state_space(hdf5storage.loadmat(os.path.join(HERE, "flexdyn_two_mass_v73.mat")),
                 os.path.join(HERE, "scipy", "flexdyn_two_mass_v73_as_read.txt"))

R = io.loadmat(os.path.join(HERE, "flexdyn_results.mat"))
with open(os.path.join(HERE, "scipy", "flexdyn_results_as_read.txt"), "w") as f:
    f.write("results shape %d %d dtype %s\n" % (R["results"].shape + (R["results"].dtype,)))
    f.write("columns shape %d %d dtype %s\n" % (R["columns"].shape + (R["columns"].dtype,)))
    f.write("columns " + ",".join(str(c[0]) for c in R["columns"][0]) + "\n")
    f.write("column_names " + ",".join(s.rstrip() for s in R["column_names"]) + "\n")
    f.write("last row " + repr(R["results"][-1].tolist()) + "\n")

small = {
    "A": np.array([[-1.0, 2.0], [0.0, -3.0]]), "B": np.array([[1.0], [0.5]]),
    "C": np.array([[1.0, 1.0]]), "D": np.zeros((1, 1)),
    "state_names": ["first", "second"],
    "input_names": np.array(["u"], dtype=object),
    "output_names": ["sum"]}
io.savemat(os.path.join(HERE, "scipy_written.mat"), small, do_compression=False)
io.savemat(os.path.join(HERE, "scipy_written_compressed.mat"), small, do_compression=True)

# the system of mat_interop.m
M = np.diag([2.0, 1.0])
K = np.array([[40.0, -10.0], [-10.0, 10.0]])
Cd = 0.02 * K
A = np.block([[np.zeros((2, 2)), np.eye(2)],
              [-np.linalg.solve(M, K), -np.linalg.solve(M, Cd)]])
B = np.array([[0.0], [0.0], [0.5], [0.0]])
peer = {"A": A, "B": B, "C": np.array([[1, 0, 0, 0], [0, 1, 0, 0]], dtype=np.int32),
        "D": np.zeros((2, 1), dtype=np.float32),
        "state_names": ["x1", "x2", "x1_dot", "x2_dot"],
        "input_names": np.array(["F1"], dtype=object),
        "output_names": np.array(["x1", "x2"], dtype=object)}
io.savemat(os.path.join(HERE, "scipy_peer_system_compressed.mat"), peer, do_compression=True)
with open(os.path.join(HERE, "scipy", "peer_system_eig.txt"), "w") as f:
    for lam in np.linalg.eigvals(A):
        f.write("%.17g %.17g\n" % (lam.real, lam.imag))

def cell(words):
    c = np.empty((1, len(words)), dtype=object)
    for i, w in enumerate(words):
        c[0, i] = np.str_(w)
    return c


hdf5storage.savemat(os.path.join(HERE, "hdf5storage_peer_system_v73.mat"), {
    "A": A, "B": B, "C": peer["C"].astype(np.float64), "D": np.zeros((2, 1)),
    "state_names": cell(["x1", "x2", "x1_dot", "x2_dot"]),
    "input_names": cell(["F1"]),
    "output_names": cell(["x1", "x2"])}, format="7.3", matlab_compatible=True,
    store_python_metadata=False)


def matlab_class_attributes_as_matlab_writes_them(path):
    """hdf5storage 0.1.19 stores the MATLAB_class attributes as NULLPAD strings; MATLAB (and
    matio) write NULLTERM ones, and matio 1.5.23 does not recognize the class otherwise."""
    import h5py
    with h5py.File(path, "r+") as f:
        def fix(name, obj):
            if "MATLAB_class" in obj.attrs:
                value = bytes(obj.attrs["MATLAB_class"])
                del obj.attrs["MATLAB_class"]
                t = h5py.h5t.C_S1.copy()
                t.set_size(len(value))
                t.set_strpad(h5py.h5t.STR_NULLTERM)
                space = h5py.h5s.create(h5py.h5s.SCALAR)
                a = h5py.h5a.create(obj.id, b"MATLAB_class", t, space)
                a.write(np.array(value, dtype="S%d" % len(value)), mtype=t)
        f.visititems(fix)


matlab_class_attributes_as_matlab_writes_them(os.path.join(HERE, "hdf5storage_peer_system_v73.mat"))
print("done")
