"""ctypes access to the RPY kernels the fix uses (lammps_plugins/build/librpykernel.so)."""

import ctypes
from pathlib import Path

import numpy as np

LIB = Path(__file__).resolve().parents[3] / "lammps_plugins" / "build" / "librpykernel.so"
_lib = ctypes.CDLL(str(LIB))
_d = ctypes.POINTER(ctypes.c_double)
_lib.rpy_product.argtypes = [ctypes.c_int, _d, _d, _d, ctypes.c_double, ctypes.c_int, ctypes.c_double,
                             ctypes.c_int, ctypes.c_double, _d]
_lib.rpy_block.argtypes = [ctypes.c_int, _d, _d, ctypes.c_double, ctypes.c_int, ctypes.c_double,
                           ctypes.c_int, ctypes.c_int, _d]
METHODS = {"rows": 0, "tree": 1, "cutoff": 2, "direct": 3}


def _ptr(a):
    return a.ctypes.data_as(_d)


def product(x, a, f, mu=1.0, wall_z=None, method="direct", parameter=0.0):
    x = np.ascontiguousarray(x, float)
    a = np.ascontiguousarray(a, float)
    f = np.ascontiguousarray(f, float)
    if method == "direct" and wall_z is not None:
        method = "rows"    # the symmetric path is free-space only, as in the fix
    v = np.zeros_like(x)
    _lib.rpy_product(len(a), _ptr(x), _ptr(a), _ptr(f), mu, wall_z is not None,
                     0.0 if wall_z is None else wall_z, METHODS[method], parameter, _ptr(v))
    return v


def block(x, a, i, j, mu=1.0, wall_z=None):
    x = np.ascontiguousarray(x, float)
    a = np.ascontiguousarray(a, float)
    out = np.zeros(9)
    _lib.rpy_block(len(a), _ptr(x), _ptr(a), mu, wall_z is not None,
                   0.0 if wall_z is None else wall_z, i, j, _ptr(out))
    return out.reshape(3, 3)


def matrix(x, a, mu=1.0, wall_z=None):
    n = len(a)
    m = np.zeros((3 * n, 3 * n))
    for i in range(n):
        for j in range(n):
            m[3 * i:3 * i + 3, 3 * j:3 * j + 3] = block(x, a, i, j, mu, wall_z)
    return m
