#!/usr/bin/python3
"""Reference values for srpctl::placement::place (tests/host/placement).

Runs scipy.signal.place_poles (method 'YT', and 'KNV0' where the poles are real) on
  - scipy's own test systems (scipy/signal/tests/test_ltisys.py, TestPlacePoles), among them the
    KNV example 1 of Kautsky, Nichols & Van Dooren (1985);
  - 100 random multi-input systems from a fixed seed (n = 4..8, m = 2..3, stable poles, some complex pairs);
  - single-input systems, whose gain is unique and is therefore compared entry by entry;
  - the paper's observer design: the pair (Ad^T, C^T), Ad = expm(A*T) of the 'paper' model.
For each it records scipy's eigenvector-matrix condition number kappa_2(X), X with unit columns.

Usage: /usr/bin/python3 place_reference.py > place_reference.inc
"""
import sys

import numpy as np
import scipy
import scipy.linalg
import scipy.signal

SEED = 20261213


def kappa(X):
    Xn = X / np.linalg.norm(X, axis=0)
    return float(np.linalg.cond(Xn, 2))


def lit(x):
    return repr(float(x))


def vec(values):
    return "{" + ", ".join(lit(v) for v in values) + "}"


def pole_error(A, B, K, poles):
    """max_j |eig_j − p_j| / |p_j| of A − B K, each pole against its nearest eigenvalue (numpy eigvals)."""
    computed = np.linalg.eigvals(A - B @ K)
    return float(max(np.min(np.abs(computed - p)) / abs(p) for p in poles))


def case(name, A, B, poles):
    """Arrays named after the case, and the row of the case table that points to them."""
    A = np.asarray(A, dtype=float)
    B = np.asarray(B, dtype=float)
    poles = np.asarray(poles, dtype=complex)
    yt = scipy.signal.place_poles(A, B, poles, method="YT")
    k_knv = -1.0
    if np.all(poles.imag == 0):
        k_knv = kappa(scipy.signal.place_poles(A, B, poles.real, method="KNV0").X)
    n, m = B.shape
    arrays = ["constexpr double %s_%s[] = %s;" % (name, label, vec(values))
              for label, values in (("A", A.ravel()), ("B", B.ravel()), ("re", poles.real), ("im", poles.imag))]
    gain = "nullptr"
    if m == 1:
        arrays.append("constexpr double %s_K[] = %s;" % (name, vec(yt.gain_matrix.ravel())))
        gain = name + "_K"
    row = ('  {"%s", %d, %d, %s_A, %s_B, %s_re, %s_im, %s, %s, %s, %s},'
           % (name, n, m, name, name, name, name, lit(kappa(yt.X)), lit(k_knv),
              lit(pole_error(A, B, yt.gain_matrix, poles)), gain))
    return "\n".join(arrays), row


def scipy_test_cases():
    out = []
    A = np.array([1.380, -0.2077, 6.715, -5.676, -0.5814, -4.290, 0, 0.6750, 1.067, 4.273, -6.654,
                  5.893, 0.0480, 4.273, 1.343, -2.104]).reshape(4, 4)
    B = np.array([0, 5.679, 1.136, 1.136, 0, 0, -3.146, 0]).reshape(4, 2)
    out.append(case("knv_example_1", A, B, [-0.2, -0.5, -5.0566, -8.6659]))
    out.append(case("knv_example_1_repeated", A, B, [2, 2, 3, 3]))
    B4 = np.array([0, 5.679, 1.136, 1.136, 0, 0, -3.146, 0, 1, 2, 3, 4, 5, 6, 7, 8]).reshape(4, 4)
    out.append(case("tricky_square_B_real", A, B4, [-0.2, -0.5, -5.0566, -8.6659]))
    out.append(case("tricky_square_B_complex", A, B4, [-2 + 1j, -2 - 1j, -3, -2]))
    car_A = np.array([[0, 7, 0, 0], [0, 0, 0, 7 / 3.], [0, 0, 0, 0], [0, 0, 0, 0]])
    car_B = np.array([[0, 0], [0, 0], [1, 0], [0, 1]])
    out.append(case("car_complex", car_A, car_B, [-3, -1, -2 - 1j, -2 + 1j]))
    A6 = np.array([-2148, -2902, -2267, -598, -1722, -1829, -165, -283, -2546, -167, -754, -2285,
                   -543, -1700, -584, -2978, -925, -1300, -1583, -984, -386, -2650, -764, -897,
                   -517, -1598, 2, -1709, -291, -338, -153, -1804, -1106, -1168, -867,
                   -2297]).reshape(6, 6).astype(float)
    B6 = np.array([-108, -374, -524, -1285, -1232, -161, -1204, -672, -637, -15, -483, -23, -931,
                   -780, -1245, -1129, -1290, -1502, -952, -1374, -62, -964, -930, -939, -792,
                   -756, -1437, -491, -1543, -686]).reshape(6, 5).astype(float)
    out.append(case("monte_carlo_6x5_complex", A6, B6,
                    [-25 - 29j, -25 + 29j, 31 - 42j, 31 + 42j, 33 - 41j, 33 + 41j]))
    big_A = np.ones((11, 11)) - np.eye(11)
    big_B = np.ones((11, 10)) - np.diag([1] * 10, 1)[:, 1:]
    big_A[:6, :6] = A6
    big_B[:6, :5] = B6
    out.append(case("big_11x10_mixed", big_A, big_B,
                    [-10, -20, -30, 40, 50, 60, 70, -20 - 5j, -20 + 5j, 5 + 3j, 5 - 3j]))
    out.append(case("big_10x9_real", big_A[:-1, :-1], big_B[:-1, :-1],
                    [-10, -20, -30, -40, -50, -60, -70, -80, -90, -100]))
    out.append(case("big_10x9_complex", big_A[:-1, :-1], big_B[:-1, :-1],
                    [-10 + 10j, -20 + 20j, -30 + 30j, -40 + 40j, -50 + 50j,
                     -10 - 10j, -20 - 20j, -30 - 30j, -40 - 40j, -50 - 50j]))
    A5 = np.array([0, 7, 0, 0, 0, 0, 0, 7 / 3., 0, 0, 0, 0, 0, 0, 0, 0,
                   0, 0, 0, 5, 0, 0, 0, 0, 9]).reshape(5, 5)
    B5 = np.array([0, 0, 0, 0, 1, 0, 0, 1, 2, 3]).reshape(5, 2)
    out.append(case("five_one_real", A5, B5, [-2, -3 + 1j, -3 - 1j, -1 + 1j, -1 - 1j]))
    out.append(case("five_three_real", A5, B5, [-2, -3, -4, -1 + 1j, -1 - 1j]))
    return out


def random_poles(rng, n):
    pairs = int(rng.integers(0, n // 2 + 1))
    poles = []
    for _ in range(pairs):
        re = -rng.uniform(0.2, 5.0)
        im = rng.uniform(0.1, 5.0)
        poles += [complex(re, im), complex(re, -im)]
    poles += [complex(-rng.uniform(0.1, 10.0), 0.0) for _ in range(n - 2 * pairs)]
    return [poles[i] for i in rng.permutation(n)]


def random_cases(rng, count):
    out = []
    for k in range(count):
        n = int(rng.integers(4, 9))
        m = int(rng.integers(2, 4))
        A = rng.standard_normal((n, n))
        B = rng.standard_normal((n, m))
        out.append(case("random_%03d" % k, A, B, random_poles(rng, n)))
    return out


def single_input_cases(rng, count):
    out = []
    for k in range(count):
        n = int(rng.integers(2, 6))
        A = rng.standard_normal((n, n))
        B = rng.standard_normal((n, 1))
        out.append(case("single_input_%d" % k, A, B, random_poles(rng, n)))
    return out


def paper_observer_case():
    mu = 3.986004418e14
    r0 = float(np.hypot(4292.8714e3, 8924.1676e3))
    w2 = mu / r0 ** 3
    A = np.zeros((4, 4))
    A[0, 2] = A[1, 3] = 1.0
    A[2, 0] = A[3, 1] = w2
    C = np.hstack((np.eye(2), np.zeros((2, 2))))
    T = 0.1
    Ad = scipy.linalg.expm(A * T)
    z = np.exp(np.array([-2.0, -2.1, -2.2, -2.3]) * T)
    return case("paper_observer", Ad.T, C.T, z)


def main():
    rng = np.random.default_rng(SEED)
    cases = (scipy_test_cases() + [paper_observer_case()] + single_input_cases(rng, 6)
             + random_cases(rng, 100))
    print("// Generated by tests/reference/placement/place_reference.py (scipy %s, numpy %s, seed %d)."
          % (scipy.__version__, np.__version__, SEED))
    print("// Do not edit: regenerate with /usr/bin/python3 place_reference.py > place_reference.inc")
    print("// Matrices row-major. kappa_*: scipy place_poles kappa_2(X), X with unit columns (kappa_knv0 < 0:")
    print("// KNV0 does not apply, complex poles). scipy_pole_error: max relative pole error of scipy's own")
    print("// gain (numpy eigvals). K: scipy's gain, single input only (unique), else nullptr.")
    print("struct PlaceReferenceCase {")
    for member in ("const char* name", "int n", "int m", "const double* A", "const double* B",
                   "const double* poles_re", "const double* poles_im", "double kappa_yt",
                   "double kappa_knv0", "double scipy_pole_error", "const double* gain"):
        print("  %s;" % member)
    print("};")
    for arrays, _ in cases:
        print(arrays)
    print("constexpr PlaceReferenceCase kPlaceReferenceCases[] = {")
    for _, row in cases:
        print(row)
    print("};")


if __name__ == "__main__":
    sys.exit(main())
