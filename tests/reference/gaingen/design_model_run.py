#!/usr/bin/python3
"""Reference for gaingen's design-model nominal run (gaingen/design/include/srpctl/gaingen/design_model_run.hpp),
checked by tests/host/gaingen/design_model_run_test.cpp.

An independent implementation of the same discrete loop in Python floats (IEEE double, each sum in index order,
as the header states), on loops designed here with scipy (zero-order hold by expm of the augmented matrix,
dlqr and the current-form steady-state Kalman filter from scipy.linalg.solve_discrete_are):

  explicit_example          missions/explicit-example.toml as shipped (its values copied below)
  explicit_example_limited  the same with actuators.max_acceleration = 0.8, actuators.max_norm = 0.7
  planar_norm_limited       a planar double integrator with two inputs, per-axis limits 1e-3 and 2e-3 m/s^2
                            and a norm limit of 1e-3 m/s^2 (both limits active), disturbance states, Kalman

Run with Debian's python (numpy, scipy): /usr/bin/python3 tests/reference/gaingen/design_model_run.py
It writes design_model_run.inc (for the test: every matrix and the expected maxima, exact as hex floats) and
design_model_run.txt (what it printed) next to itself.
"""
import math
import os

import numpy as np
import scipy.linalg


def zoh(A, B, G, T):
    n, m, q = A.shape[0], B.shape[1], G.shape[1]
    M = np.zeros((n + m + q, n + m + q))
    M[:n, :n] = A
    M[:n, n:n + m] = B
    M[:n, n + m:] = G
    E = scipy.linalg.expm(M * T)
    return E[:n, :n], E[:n, n:n + m], E[:n, n + m:]


def dlqr(Ad, Bd, Q, R):
    P = scipy.linalg.solve_discrete_are(Ad, Bd, Q, R)
    return np.linalg.solve(R + Bd.T @ P @ Bd, Bd.T @ P @ Ad)


def design(A, B, C, G, T, Q, R, Wn, Rn, Dn):
    """The loop gaingen designs (design.hpp): ZOH, dlqr, disturbance-augmented current-form Kalman filter."""
    Ad, Bd, Gd = zoh(A, B, G, T)
    K = dlqr(Ad, Bd, Q, R)
    n, m, p, q = A.shape[0], B.shape[1], C.shape[0], G.shape[1]
    nz = n + q
    phi = np.eye(nz)
    phi[:n, :n] = Ad
    phi[:n, n:] = Gd
    cz = np.zeros((p, nz))
    cz[:, :n] = C
    W = np.zeros((nz, nz))
    W[:n, :n] = Gd @ Wn @ Gd.T
    W[n:, n:] = Dn
    P = scipy.linalg.solve_discrete_are(phi.T, cz.T, W, Rn)
    L = P @ cz.T @ np.linalg.inv(cz @ P @ cz.T + Rn)
    gamma = np.zeros((nz, m))
    gamma[:n] = Bd
    Kaug = np.hstack([K, np.linalg.pinv(Bd) @ Gd])
    init = np.zeros((nz, p))
    init[:n] = np.linalg.pinv(C)
    return dict(Ad=Ad, Bd=Bd, Gd=Gd, C=C, phi=phi, gamma=gamma, cz=cz, L=L, K=Kaug, init=init)


def matvec(M, v, start=None):
    out = []
    for r in range(M.shape[0]):
        s = 0.0 if start is None else start[r]
        for c in range(M.shape[1]):
            s += float(M[r, c]) * v[c]
        out.append(s)
    return out


def simulate(loop, x0, d, u_max, max_norm, T, N):
    """The header's loop, written out: Python floats, each sum in index order, one rounding per operation."""
    n, m, p, nz = loop["Ad"].shape[0], loop["Bd"].shape[1], loop["C"].shape[0], loop["phi"].shape[0]
    peaks = {k: [(0.0, 0)] * size for k, size in (("estimate", n), ("output", p), ("command", m), ("disturbance", nz - n))}

    def track(key, values, k):
        for i, v in enumerate(values):
            if abs(v) > peaks[key][i][0]:
                peaks[key][i] = (abs(v), k)

    x = [float(v) for v in x0]
    gd_d = matvec(loop["Gd"], d)
    u = [0.0] * m
    z = None
    for k in range(N + 1):
        y = matvec(loop["C"], x)
        if k == 0:
            z = matvec(loop["init"], y)
        else:
            zbar = matvec(loop["gamma"], u, matvec(loop["phi"], z))
            e = []
            for i in range(p):
                s = y[i]
                for c in range(nz):
                    s -= float(loop["cz"][i, c]) * zbar[c]
                e.append(s)
            z = matvec(loop["L"], e, zbar)
        u = [-v for v in matvec(loop["K"], z)]
        if u_max is not None:
            u = [min(max(u[j], -u_max[j]), u_max[j]) for j in range(m)]
        if max_norm is not None:
            n2 = 0.0
            for j in range(m):
                n2 += u[j] * u[j]
            norm = math.sqrt(n2)
            if norm > max_norm:
                f = max_norm / norm
                u = [v * f for v in u]
        track("estimate", z[:n], k)
        track("output", y, k)
        track("command", u, k)
        track("disturbance", z[n:], k)
        nxt = matvec(loop["Bd"], u, matvec(loop["Ad"], x))
        x = [nxt[r] + gd_d[r] for r in range(n)]
    return peaks


cases = []

# missions/explicit-example.toml (copied): a damped oscillator, Kalman observer with a disturbance state.
A = np.array([[0.0, 1.0], [-1.0, -0.2]])
B = np.array([[0.0], [1.0]])
C = np.array([[1.0, 0.0]])
loop = design(A, B, C, B, 0.05, np.diag([1.0, 0.1]), np.diag([0.1]), np.array([[1.0e-4]]), np.array([[1.0e-2]]),
              np.array([[1.0e-6]]))
N = round(30.0 / 0.05)
cases.append(("explicit_example", loop, [1.0, 0.0], [0.01], None, None, 0.05, N))
cases.append(("explicit_example_limited", loop, [1.0, 0.0], [0.01], [0.8], 0.7, 0.05, N))

# A planar double integrator, position measured, both limits active.
A = np.zeros((4, 4))
A[0, 2] = A[1, 3] = 1.0
B = np.vstack([np.zeros((2, 2)), np.eye(2)])
C = np.hstack([np.eye(2), np.zeros((2, 2))])
loop = design(A, B, C, B, 1.0, np.diag([1e-2, 1e-2, 1e2, 1e2]), np.diag([1e6, 1e6]), np.diag([1e-10, 1e-10]),
              np.diag([4.0, 4.0]), np.diag([1e-12, 1e-12]))
cases.append(("planar_norm_limited", loop, [50.0, -30.0, 0.2, -0.1], [1.0e-6, -5.0e-7], [1.0e-3, 2.0e-3], 1.0e-3,
              1.0, 600))


def hexlist(values):
    return "{" + ", ".join(float(v).hex() for v in values) + "}"


lines = []
inc = ["// Generated by tests/reference/gaingen/design_model_run.py; do not edit.",
       "// {name, n, m, p, q, nz, Ad, Bd, Gd, C, phi, gamma, cz, L, K, init (row-major), x0, d, has_u_max, u_max,",
       "//  has_max_norm, max_norm, T, N, estimate, output, command, disturbance (value, sample) pairs}"]
inc.append("const ReferenceLoop kReferenceLoops[] = {")
for name, lp, x0, d, u_max, max_norm, T, N in cases:
    peaks = simulate(lp, x0, d, u_max, max_norm, T, N)
    n, m, p, q, nz = lp["Ad"].shape[0], lp["Bd"].shape[1], lp["C"].shape[0], lp["Gd"].shape[1], lp["phi"].shape[0]
    mats = ", ".join(hexlist(lp[k].ravel()) for k in ("Ad", "Bd", "Gd", "C", "phi", "gamma", "cz", "L", "K", "init"))
    pk = ", ".join("{" + ", ".join(f"{{{v.hex()}, {s}}}" for v, s in peaks[k]) + "}"
                   for k in ("estimate", "output", "command", "disturbance"))
    inc.append(f"    {{\"{name}\", {n}, {m}, {p}, {q}, {nz}, {mats}, {hexlist(x0)}, {hexlist(d)}, "
               f"{'true' if u_max else 'false'}, {hexlist(u_max or [])}, {'true' if max_norm else 'false'}, "
               f"{float(max_norm or 0.0).hex()}, {float(T).hex()}, {N}, {pk}}},")
    lines.append(f"{name}: {N + 1} samples of {T} s")
    lines.append(f"  K = {lp['K'].tolist()}")
    lines.append(f"  L = {lp['L'].tolist()}")
    for k in ("estimate", "output", "command", "disturbance"):
        lines.append(f"  max |{k}| = " + ", ".join(f"{v:.17g} (k = {s})" for v, s in peaks[k]))
inc.append("};")

here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "design_model_run.inc"), "w") as out:
    out.write("\n".join(inc) + "\n")
with open(os.path.join(here, "design_model_run.txt"), "w") as out:
    out.write("# Printed by tests/reference/gaingen/design_model_run.py\n" + "\n".join(lines) + "\n")
print("\n".join(lines))
