#!/usr/bin/python3
"""Reference peer of bench_calibration_fit: the same Olsen9 fit (docs/spec.md §3) with
scipy.optimize.least_squares(method='lm') and an analytic Jacobian, started like auvmag from
the algebraic ellipsoid fit, on the samples the benchmark wrote (CSV: mag_x,mag_y,mag_z,f_ref
in nT). Prints one JSON line: the fit time (start plus least_squares, not the CSV read), the
parameters and the evaluation counts."""
import json
import sys
import time

import numpy as np
from scipy.optimize import least_squares


def residuals_and_jacobian(p, h, f_ref, want_jac):
    S1, S2, S3 = p[0], p[1], p[2]
    s1, c1 = np.sin(p[3]), np.cos(p[3])
    s2, c2 = np.sin(p[4]), np.cos(p[4])
    s3, c3 = np.sin(p[5]), np.cos(p[5])
    r3 = np.sqrt(1.0 - s2 * s2 - s3 * s3)
    L00, L10, L11, L20, L21, L22 = S1, -S2 * s1, S2 * c1, S3 * s2, S3 * s3, S3 * r3
    y0, y1, y2 = h[:, 0] - p[6], h[:, 1] - p[7], h[:, 2] - p[8]
    x0 = y0 / L00
    x1 = (y1 - L10 * x0) / L11
    x2 = (y2 - L20 * x0 - L21 * x1) / L22
    F = np.sqrt(x0 * x0 + x1 * x1 + x2 * x2)
    r = f_ref - F
    if not want_jac:
        return r
    g2 = x2 / F / L22
    g1 = (x1 / F - L21 * g2) / L11
    g0 = (x0 / F - L10 * g1 - L20 * g2) / L00
    J = np.empty((h.shape[0], 9))
    J[:, 0] = g0 * x0
    J[:, 1] = g1 * (-s1 * x0 + c1 * x1)
    J[:, 2] = g2 * (s2 * x0 + s3 * x1 + r3 * x2)
    J[:, 3] = g1 * S2 * (-c1 * x0 - s1 * x1)
    J[:, 4] = g2 * S3 * (c2 * x0 - s2 * c2 / r3 * x2)
    J[:, 5] = g2 * S3 * (c3 * x1 - s3 * c3 / r3 * x2)
    J[:, 6] = g0
    J[:, 7] = g1
    J[:, 8] = g2
    return J


def olsen_from_affine(M, o):
    """Olsen9 parameters of H_mes = M H + o (as Olsen9::fromAffine): M = L Q, L lower."""
    q, r = np.linalg.qr(M.T)
    L = r.T
    L = L * np.sign(np.diag(L))[np.newaxis, :]
    S = np.linalg.norm(L, axis=1)
    P = L / S[:, np.newaxis]
    return np.array([S[0], S[1], S[2], np.arcsin(-P[1, 0]), np.arcsin(P[2, 0]),
                     np.arcsin(P[2, 1]), o[0], o[1], o[2]])


def algebraic_start(h, f_ref):
    """The quadric through the measured vectors (least singular vector), scaled by F."""
    m = h.mean(axis=0)
    k = np.sqrt(((h - m) ** 2).sum(axis=1).mean())
    x, y, z = ((h - m) / k).T
    D = np.column_stack([x * x, y * y, z * z, 2 * x * y, 2 * x * z, 2 * y * z,
                         -2 * x, -2 * y, -2 * z, np.ones_like(x)])
    w, v = np.linalg.eigh(D.T @ D)
    q = v[:, 0]
    A = np.array([[q[0], q[3], q[4]], [q[3], q[1], q[5]], [q[4], q[5], q[2]]])
    o_scaled = np.linalg.solve(A, q[6:9])
    kappa = o_scaled @ A @ o_scaled - q[9]
    A_nT = A * (np.mean(f_ref ** 2) / (kappa * k * k))
    R = np.linalg.cholesky(A_nT).T
    return olsen_from_affine(np.linalg.inv(R), m + k * o_scaled)


def main():
    t_start = time.perf_counter()
    data = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1)
    h, f_ref = data[:, 0:3].copy(), data[:, 3].copy()
    t0 = time.perf_counter()
    x0 = algebraic_start(h, f_ref)
    fit = least_squares(lambda p: residuals_and_jacobian(p, h, f_ref, False), x0,
                        jac=lambda p: residuals_and_jacobian(p, h, f_ref, True),
                        method="lm", xtol=1e-14, ftol=1e-14, gtol=1e-15)
    t1 = time.perf_counter()
    rms = float(np.sqrt(np.mean(fit.fun ** 2)))
    print(json.dumps({"fit_s": t1 - t0, "script_s": t1 - t_start, "params": fit.x.tolist(),
                      "nfev": int(fit.nfev), "njev": int(fit.njev or 0), "rms_nT": rms,
                      "status": int(fit.status)}))


if __name__ == "__main__":
    main()
