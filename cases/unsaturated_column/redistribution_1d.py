#!/usr/bin/env python3
"""The closed column of redistribution.yaml as an independent 1D Richards solve: cell-centred
finite volumes, stiff implicit time integration (scipy's BDF) of C(psi) dpsi/dt = d/dz (k dH/dz),
H = psi + z, no flux at the base or the top. Linear retention S = 1 - a h (h = -psi, a = 0.981
1/m), k_r = 1, n = 0.3, k = 1e-2 m/s; where saturated the storage S_s (1/m) is that of the
layered run's pore water, n gamma_w / (rho_w c0^2) with c0 = 40 m/s, 1.84e-3 1/m.

  /usr/bin/python3 cases/unsaturated_column/redistribution_1d.py [--cells 500]

prints the pressure head (m) at heights 0.05 .. 0.45 m at 0.5, 1, 2 and 3 s."""
import argparse

import numpy as np
from scipy.integrate import solve_ivp

POROSITY, K, SLOPE, HEIGHT, PSI0 = 0.3, 1e-2, 0.981, 0.5, -0.2
STORAGE = POROSITY * 9810.0 / (1000.0 * 40.0**2)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cells", type=int, default=500)
    n = ap.parse_args().cells
    dz = HEIGHT / n
    z = (np.arange(n) + 0.5) * dz

    def rate(_, psi):
        q = np.zeros(n + 1)  # upward flux at the faces; closed at both ends
        hd = psi + z
        q[1:n] = -K * (hd[1:] - hd[:-1]) / dz
        capacity = np.where(psi < 0.0, POROSITY * SLOPE, STORAGE)
        return -(q[1:] - q[:-1]) / dz / capacity

    times = [0.5, 1.0, 2.0, 3.0]
    sol = solve_ivp(rate, (0.0, times[-1]), np.full(n, PSI0), method="BDF", t_eval=times,
                    rtol=1e-8, atol=1e-10)
    heights = [0.05, 0.15, 0.25, 0.35, 0.45]
    print("t (s)  " + "  ".join(f"z={h:.2f}" for h in heights))
    for k, t in enumerate(sol.t):
        print(f"{t:5.2f}  " + "  ".join(f"{np.interp(h, z, sol.y[:, k]):7.4f}" for h in heights))


if __name__ == "__main__":
    main()
