#!/usr/bin/env python3
"""Where a collapse's volume change lies: particles at the surface at the end (kernel sum of the
soil's volumes m / rho_0 W below 0.9) against the interior, from the first and last frames of
<out>/column_collapse.h5 (docs/VALIDATION.md, "Stress regularisation").

usage: volume_split.py OUT DX [RHO0]   (needs numpy, scipy, h5py)
"""
import sys

import h5py
import numpy as np
from scipy.spatial import cKDTree


def cubic_spline(r, h):
    q = r / h
    s = 10.0 / (7.0 * np.pi * h * h)
    return s * np.where(q < 1, 1 - 1.5 * q * q + 0.75 * q**3, np.where(q < 2, 0.25 * (2 - q) ** 3, 0))


def cover(x, m, rho0, h):
    pairs = cKDTree(x).query_ball_point(x, 2 * h)
    return np.array([np.sum(m[p] / rho0 * cubic_spline(np.linalg.norm(x[p] - x[i], axis=1), h))
                     for i, p in enumerate(pairs)])


def main():
    out, dx = sys.argv[1], float(sys.argv[2])
    rho0 = float(sys.argv[3]) if len(sys.argv) > 3 else 2650.0
    frames = h5py.File(out + "/column_collapse.h5")["frames"]
    keys = sorted(frames.keys())
    first, last = frames[keys[0]]["soil"], frames[keys[-1]]["soil"]
    o0, o1 = np.argsort(first["id"][:]), np.argsort(last["id"][:])
    v0 = (first["m"][:] / first["rho"][:])[o0]
    v1 = (last["m"][:] / last["rho"][:])[o1]
    surface = cover(last["x"][:], last["m"][:], rho0, 1.3 * dx)[o1] < 0.9
    total = v0.sum()
    print(f"volume {100 * (v1.sum() / total - 1):+.2f} %; {surface.sum()} of {len(surface)} "
          f"particles at the surface: {100 * (v1[surface].sum() - v0[surface].sum()) / total:+.2f} % "
          f"of the column; the interior {100 * (v1[~surface].sum() - v0[~surface].sum()) / total:+.2f} % "
          f"({100 * (v1[~surface].sum() / v0[~surface].sum() - 1):+.2f} % of its own)")


if __name__ == "__main__":
    main()
