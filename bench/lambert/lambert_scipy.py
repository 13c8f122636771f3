#!/usr/bin/python3
"""A universal-variable Lambert solver in scipy (Bate, Mueller & White 1971 §5.3; Curtis, Orbital Mechanics
for Engineering Students, Algorithm 5.2): F(z) = (y(z)/C(z))^(3/2) S(z) + A sqrt(y(z)) - sqrt(mu) tof = 0
solved for z with scipy.optimize.brentq, single revolution, prograde. The comparison point for
srpctl::astro::solve_lambert (Izzo 2015) in `make bench`: prints microseconds per solve on Vallado's
example 7-5 and on 256 random single-revolution 3D problems (km, s, mu = 398600.4418 km^3/s^2; problems
without a solution in the bracket are skipped and counted)."""
import math
import sys
import time

import numpy as np
from scipy.optimize import brentq

MU = 398600.4418


def stumpff_c(z):
    if z > 1e-8:
        return (1.0 - math.cos(math.sqrt(z))) / z
    if z < -1e-8:
        return (math.cosh(math.sqrt(-z)) - 1.0) / (-z)
    return 0.5 - z / 24.0


def stumpff_s(z):
    if z > 1e-8:
        s = math.sqrt(z)
        return (s - math.sin(s)) / s ** 3
    if z < -1e-8:
        s = math.sqrt(-z)
        return (math.sinh(s) - s) / s ** 3
    return 1.0 / 6.0 - z / 120.0


def lambert(r1, r2, tof, mu=MU):
    n1, n2 = np.linalg.norm(r1), np.linalg.norm(r2)
    cross = np.cross(r1, r2)
    dtheta = math.acos(max(-1.0, min(1.0, float(np.dot(r1, r2)) / (n1 * n2))))
    if cross[2] < 0:
        dtheta = 2 * math.pi - dtheta
    A = math.sin(dtheta) * math.sqrt(n1 * n2 / (1 - math.cos(dtheta)))

    def y(z):
        return n1 + n2 + A * (z * stumpff_s(z) - 1) / math.sqrt(stumpff_c(z))

    def F(z):
        yz = y(z)
        if yz < 0:
            return -math.sqrt(mu) * tof  # below the parabolic bound: keep the sign for the bracket
        return (yz / stumpff_c(z)) ** 1.5 * stumpff_s(z) + A * math.sqrt(yz) - math.sqrt(mu) * tof

    z = brentq(F, -4.0 * math.pi ** 2 * 4, 4.0 * math.pi ** 2 * 0.999999, xtol=1e-14, rtol=1e-15)
    yz = y(z)
    f = 1 - yz / n1
    g = A * math.sqrt(yz / mu)
    gdot = 1 - yz / n2
    v1 = (r2 - f * r1) / g
    v2 = (gdot * r2 - r1) / g
    return v1, v2


def per_solve_us(problems, repeats):
    t0 = time.perf_counter()
    count = 0
    for _ in range(repeats):
        for r1, r2, tof in problems:
            lambert(r1, r2, tof)
            count += 1
    return (time.perf_counter() - t0) / count * 1e6


def main():
    r1 = np.array([15945.34, 0.0, 0.0])
    r2 = np.array([12214.83899, 10249.46731, 0.0])
    v1, v2 = lambert(r1, r2, 4560.0)
    expected = np.array([2.058913354, 2.915964352, 0.0])
    if np.linalg.norm(v1 - expected) > 1e-6 * np.linalg.norm(expected):
        print(f"lambert_scipy: Vallado 7-5 gives {v1}, expected {expected}", file=sys.stderr)
        return 1
    rng = np.random.default_rng(42)
    problems, skipped = [], 0
    while len(problems) < 256:
        a, b = rng.uniform(-1, 1, 3), rng.uniform(-1, 1, 3)
        if np.linalg.norm(a) < 0.1 or np.linalg.norm(b) < 0.1:
            continue
        a, b, tof = a * 20000, b * 20000, rng.uniform(600, 20000)
        try:
            lambert(a, b, tof)
        except ValueError:
            skipped += 1
            continue
        problems.append((a, b, tof))
    single = per_solve_us([(r1, r2, 4560.0)], 3000)
    random = per_solve_us(problems, 10)
    print(f"scipy universal variables (brentq): Vallado 7-5 {single:.1f} us/solve, "
          f"256 random single-revolution {random:.1f} us/solve ({skipped} random problems outside the bracket skipped)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
