#!/usr/bin/python3
"""Reference values for the orbital-element mission keys (scenario.meco_elements, guidance.target_elements),
checked by tests/host/mission/orbital_elements_test.cpp; computed independently of
gaingen/mission/src/orbital_elements.cpp (numpy, rotation matrices multiplied out rather than written
out, numpy's sin and cos in radians rather than the exact degree reduction).

Run with Debian's python: /usr/bin/python3 tests/reference/mission/orbital_elements.py
It writes orbital_elements.inc (for the test) and orbital_elements.txt (what it printed) next to itself.

  1. Vallado, Fundamentals of Astrodynamics and Applications (4th ed.), example 2-6 (COE2RV): the book's
     elements, with a = p / (1 - e^2) from its semi-latus rectum, converted at full precision, and how far the
     book's printed vector (3 decimals in km, 6 in km/s) is from that.
  2. The shipped missions' Cartesian states as elements (Vallado's RV2COE, algorithm 9), so that a test can
     replace a Cartesian key by its elements and require the same Mission:
       - missions/paper.toml's MECO state (planar; its angular momentum is along -z, so i = 180, raan = 0 and
         argp the periapsis angle measured clockwise from +x, the direction of motion);
       - missions/leo-cubesat.toml's target: the circular orbit through it whose node is the MECO direction +x
         (a = |r|, e = 0, argp = 0, nu = the argument of latitude);
       - missions/srp-drift-24h.toml's target: the circular 500 km orbit n * 1800 s after the MECO point
         (a = 6878137 m, e = i = raan = argp = 0, nu = n * 1800 s).
     Each set is converted back by COE2RV here and the round trip's error printed.
"""
import math
import os

import numpy as np

MU = 3.986004418e14  # m^3/s^2, [mission] mu of every shipped mission


def rot1(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])


def rot3(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])


def coe2rv(mu, a, e, i_deg, raan_deg, argp_deg, nu_deg):
    """Vallado algorithm 10: r, v = R3(-raan) R1(-i) R3(-argp) [r, v]_PQW (rotations as Vallado defines them)."""
    i, raan, argp, nu = (math.radians(x) for x in (i_deg, raan_deg, argp_deg, nu_deg))
    p = a * (1.0 - e * e)
    r_pqw = p / (1.0 + e * math.cos(nu)) * np.array([math.cos(nu), math.sin(nu), 0.0])
    v_pqw = math.sqrt(mu / p) * np.array([-math.sin(nu), e + math.cos(nu), 0.0])
    rotation = rot3(-raan) @ rot1(-i) @ rot3(-argp)
    return rotation @ r_pqw, rotation @ v_pqw


def rv2coe(mu, r, v):
    """Vallado algorithm 9, ellipses; angles in degrees in [0, 360). Equatorial orbits get raan = 0 and argp the
    periapsis angle from +x measured in the direction of motion; circular ones argp = 0 and nu the argument of
    latitude (or the true longitude, measured the same way, when also equatorial)."""
    r = np.asarray(r, float)
    v = np.asarray(v, float)
    rn, vn = np.linalg.norm(r), np.linalg.norm(v)
    h = np.cross(r, v)
    hn = np.linalg.norm(h)
    node = np.cross([0.0, 0.0, 1.0], h)
    ecc = ((vn * vn - mu / rn) * r - np.dot(r, v) * v) / mu
    e = float(np.linalg.norm(ecc))
    a = 1.0 / (2.0 / rn - vn * vn / mu)
    i = math.degrees(math.acos(max(-1.0, min(1.0, h[2] / hn))))
    retrograde = h[2] < 0
    equatorial = np.linalg.norm(node) <= 1e-12 * hn
    circular = e <= 1e-12

    def angle(x, y):  # from direction x to direction y, counted in the direction of motion
        c = np.dot(x, y) / (np.linalg.norm(x) * np.linalg.norm(y))
        s = np.dot(np.cross(x, y), h) / (np.linalg.norm(x) * np.linalg.norm(y) * hn)
        return math.degrees(math.atan2(s, c)) % 360.0

    x_axis = np.array([1.0, 0.0, 0.0])
    if equatorial:
        raan = 0.0
        first = x_axis  # with raan = 0 the "node" is +x
    else:
        raan = math.degrees(math.atan2(node[1], node[0])) % 360.0
        first = node
    if circular:
        argp = 0.0
        nu = angle(first, r)
    else:
        argp = angle(first, ecc)
        nu = angle(ecc, r)
    if equatorial:
        i = 180.0 if retrograde else 0.0
    return a, e, i, raan, argp, nu


def relative(x, y):
    return float(np.linalg.norm(np.asarray(x) - np.asarray(y)) / np.linalg.norm(y))


lines = []
values = {}

# 1. Vallado example 2-6 (km, km/s, km^3/s^2).
MU_KM = 398600.4418
P_KM, E_VALLADO = 11067.790, 0.83285
A_KM = P_KM / (1.0 - E_VALLADO * E_VALLADO)
r_book = np.array([6525.368, 6861.532, 6449.119])
v_book = np.array([4.902279, 5.533140, -1.975710])
r_full, v_full = coe2rv(MU_KM, A_KM, E_VALLADO, 87.87, 227.89, 53.38, 92.335)
lines.append(f"Vallado 2-6: a = p / (1 - e^2) = {A_KM:.17g} km")
lines.append(f"Vallado 2-6: r = {r_full.tolist()} km, book - r = {(r_book - r_full).tolist()} km")
lines.append(f"Vallado 2-6: v = {v_full.tolist()} km/s, book - v = {(v_book - v_full).tolist()} km/s")
lines.append(f"Vallado 2-6: max |book - r| = {np.abs(r_book - r_full).max():.3g} km (printed to 0.5e-3), "
             f"max |book - v| = {np.abs(v_book - v_full).max():.3g} km/s (printed to 0.5e-6)")
for k in range(3):
    values[f"kValladoR{'xyz'[k]}_km"] = r_full[k]
    values[f"kValladoV{'xyz'[k]}_km_s"] = v_full[k]

# 2a. paper.toml's MECO state, planar, in 3D with z = 0.
r_paper = np.array([4292.87e3, 8924.17e3, 0.0])
v_paper = np.array([7800.0, 0.0, 0.0])
sets = {"Paper": rv2coe(MU, r_paper, v_paper)}
checks = {"Paper": (r_paper, v_paper)}

# 2b. leo-cubesat.toml's target, on the circular orbit whose node is +x.
r_leo = np.array([-2813918.0, 3899126.0, 4919472.0])
u_leo = math.degrees(math.acos(r_leo[0] / np.linalg.norm(r_leo)))  # y, z > 0: the upper half of the plane
sets["LeoTarget"] = (float(np.linalg.norm(r_leo)), 0.0, math.degrees(math.atan2(r_leo[2], r_leo[1])), 0.0, 0.0, u_leo)
checks["LeoTarget"] = (r_leo, None)

# 2c. srp-drift-24h.toml's target: the mission's own recipe (its comment), n * tof along the circular orbit.
a_drift = 6878137.0
nu_drift = math.degrees(math.sqrt(MU / a_drift ** 3) * 1800.0)
sets["DriftTarget"] = (a_drift, 0.0, 0.0, 0.0, 0.0, nu_drift)
checks["DriftTarget"] = (np.array([-2813509.0941928364, 6276379.144671169, 0.0]), None)

for name, elements in sets.items():
    r, v = coe2rv(MU, *elements)
    r_want, v_want = checks[name]
    text = f"{name}: a = {elements[0]:.17g} m, e = {elements[1]:.17g}, i = {elements[2]:.17g}, raan = " \
           f"{elements[3]:.17g}, argp = {elements[4]:.17g}, nu = {elements[5]:.17g} deg; back to r: {relative(r, r_want):.3g}"
    if v_want is not None:
        text += f", v: {relative(v, v_want):.3g} relative"
    lines.append(text)
    for key, value in zip(("A_m", "E", "I_deg", "Raan_deg", "Argp_deg", "Nu_deg"), elements):
        values[f"k{name}{key}"] = float(value)

here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "orbital_elements.inc"), "w") as out:
    out.write("// Generated by tests/reference/mission/orbital_elements.py (/usr/bin/python3, numpy %s); do not edit.\n"
              % np.__version__)
    for name, value in values.items():
        out.write(f"constexpr double {name} = {float(value).hex()};  // {value:.17g}\n")
with open(os.path.join(here, "orbital_elements.txt"), "w") as out:
    out.write("# Printed by tests/reference/mission/orbital_elements.py\n" + "\n".join(lines) + "\n")
print("\n".join(lines))
