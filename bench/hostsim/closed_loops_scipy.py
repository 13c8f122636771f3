#!/usr/bin/python3
"""The paper mission's closed loops in scipy, for the whole-process comparison with `hostsim run`
(bench/hostsim/run_bench.py). Same experiment: the linear paper model integrated sample to sample by
solve_ivp RK45 (Dormand-Prince 5(4), as ode45) at the mission's tolerances with the command held; the
discrete designs computed here independently (ZOH by expm, dlqr by solve_discrete_are, the current-form
observer with gaingen's L, given in PARAMS (multi-input placement is not unique)); methods open-loop, lqr, observer, observer-lqr,
observer-lqr-dob. Prints the metrics (paper eqs. 23-25) as JSON.
Usage: closed_loops_scipy.py PARAMS.json"""
import json
import sys

import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import expm, solve_discrete_are

p = json.load(open(sys.argv[1]))
A, B, C, G = (np.array(p[k], dtype=float) for k in ("A", "B", "C", "G"))
Q, R = np.diag(p["Q"]), np.diag(p["R"])
T, N = p["sample_time"], p["samples"]
x0, w = np.array(p["x0"]), np.array(p["w"])
poles = np.array(p["observer_poles"])
n, m, q, ny = A.shape[0], B.shape[1], G.shape[1], C.shape[0]

M = np.zeros((n + m + q, n + m + q))
M[:n, :n], M[:n, n:n + m], M[:n, n + m:] = A, B, G
E = expm(M * T)
Ad, Bd, Gd = E[:n, :n], E[:n, n:n + m], E[:n, n + m:]
P = solve_discrete_are(Ad, Bd, Q, R)
K = np.linalg.solve(R + Bd.T @ P @ Bd, Bd.T @ P @ Ad)


def observer(phi, cz, z_poles, L):
    # gaingen's L must place the observer poles on this model too: a check on both.
    L = np.array(L)
    got = np.sort_complex(np.linalg.eigvals(phi - L @ cz @ phi))
    assert np.allclose(got, np.sort_complex(z_poles.astype(complex)), atol=1e-9), got
    return L


plain = dict(phi=Ad, gamma=Bd, c=C, L=observer(Ad, C, np.exp(poles[:n] * T), p["L_plain"]), k=K, init=np.linalg.pinv(C))
phi = np.block([[Ad, Gd], [np.zeros((q, n)), np.eye(q)]])
cz = np.hstack([C, np.zeros((ny, q))])
init = np.vstack([np.linalg.pinv(C), np.zeros((q, ny))])
dob = dict(phi=phi, gamma=np.vstack([Bd, np.zeros((q, m))]), c=cz, L=observer(phi, cz, np.exp(poles[:n + q] * T), p["L_dob"]),
           k=np.hstack([K, np.linalg.pinv(Bd) @ Gd]), init=init)


def fly(method):
    x, z, u_prev = x0.copy(), None, np.zeros(m)
    err, energy = [], 0.0
    for k in range(N + 1):
        t = k * T
        if method == "open-loop":
            u = np.zeros(m)
        elif method == "lqr":
            u = -K @ x
        else:
            tab = dob if method == "observer-lqr-dob" else plain
            y = C @ x
            if z is None:
                z = tab["init"] @ y
            else:
                zbar = tab["phi"] @ z + tab["gamma"] @ u_prev
                z = zbar + tab["L"] @ (y - tab["c"] @ zbar)
            u = np.zeros(m) if method == "observer" else -tab["k"] @ z
        err.append(np.linalg.norm(C @ x))
        if k == N:
            break
        energy += float(u @ u) * T
        forcing = B @ u + G @ w
        sol = solve_ivp(lambda _t, xx: A @ xx + forcing, (t, t + T), x, method="RK45", rtol=p["rtol"], atol=p["atol"])
        x, u_prev = sol.y[:, -1], u
    err = np.array(err)
    tail = err[len(err) - max(1, len(err) // 10):]
    rms = np.sqrt(np.sum(0.5 * T * (err[1:] ** 2 + err[:-1] ** 2)) / (N * T))
    return {"terminal_error_m": err[-1], "rms_error_m": rms, "control_energy": energy, "steady_state_error_m": tail.max()}


print(json.dumps({method: fly(method) for method in p["methods"]}, indent=2))
