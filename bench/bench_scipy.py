#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The published script's equations through SciPy's solve_ivp RK45 at
rtol = atol = 1e-8 over 0.3 s, timed for `lp bench reduced`.
Prints "BENCH <microseconds per run> <rhs evaluations>"."""
import math
import sys
import time

from scipy.integrate import solve_ivp

Ms, m, mu, g, lam, rr, L, omega, M = 0.0004, 0.0039, 0.257, 9.80665, 0.00059, 0.0003, 0.5, 1.5, 0.030732


def rhs(t, Y):
    th, dth, y, dy = Y
    l = L + y - rr * (3.14159 + th)
    dl = dy - rr * dth
    d2th = (-3 / (2 * l)) * g * math.sin(th) * ((Ms + 2 * m) / (Ms + 3 * m)) - (2 / l) * dth * dl
    E = math.exp(mu * (math.pi + th))
    d2y = (mu * m * g * math.cos(th) * E + mu * m * l * omega ** 2 * E - mu * M * g) / (
        M * mu + lam * rr * E - lam * rr + m * mu * E)
    return [dth, d2th, dy, d2y]


def main():
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 20
    y0 = [1.57079632679, 0.0, 0.0, 0.0]
    sol = solve_ivp(rhs, (0, 0.3), y0, method="RK45", rtol=1e-8, atol=1e-8)
    times = []
    for _ in range(5):
        t0 = time.perf_counter()
        for _ in range(runs):
            solve_ivp(rhs, (0, 0.3), y0, method="RK45", rtol=1e-8, atol=1e-8)
        times.append((time.perf_counter() - t0) / runs * 1e6)
    times.sort()
    print("final heavy_y %.9f" % sol.y[2, -1])
    print("BENCH %.3f %d" % (times[len(times) // 2], sol.nfev))


if __name__ == "__main__":
    main()
