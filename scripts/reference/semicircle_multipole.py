#!/usr/bin/python3
"""Reference added mass and damping of a half-immersed circular cylinder (semicircle, radius R,
deep water) in HEAVE and SWAY by Ursell's multipole expansion.

This is deliberately independent of the package's boundary-element solver and of its C++ Green
function: the body potential is expanded in a wave source (heave) or wave dipole (sway) at the
centre plus wave-free multipoles, and the body condition on r = R is imposed in the continuous
least-squares sense (Gauss-Legendre weighted) on 0 < theta < pi/2.  The wave source and dipole
(principal-value integrals) are evaluated with mpmath at `--dps` digits through the exponential
integral, and that closed form is itself checked against direct mpmath quadrature of the
principal-value integrals.  See docs/validation/SEMICIRCLE_REFERENCE.md for the equations.

Coordinates used in this file (R = 1 throughout; results are non-dimensional):
    x horizontal, y DOWNWARD (depth), fluid in y > 0 outside r = 1,
    polar x = r sin(theta), y = r cos(theta), theta measured from the downward vertical,
    spatial complex variable w = y + i x = r exp(i theta)   (i = SPATIAL imaginary unit),
    free surface y = 0:  K phi + phi_y = 0   (== K phi - phi_z = 0 with z = -y up),
    time factor exp(+j omega t), outgoing waves ~ exp(-j K |x|)   (j = TIME imaginary unit).
The two imaginary units are never mixed: every spatial-complex expression is reduced to a real
basis function first, and only then combined with time-complex coefficients (numpy's 1j = j).

Outputs (per xi = omega^2 R / g):
    C33 = a33/(rho pi R^2/2), N33 = b33/(rho omega pi R^2/2), A3 = far-field wave amp / heave amp,
    C22, N22, A2 likewise for sway (A2 on one side; both sides are equal by symmetry).

Regenerate the table (about 2 minutes; --panel-check adds an optional independent BEM check, +2.5 min):
    /usr/bin/python3 scripts/reference/semicircle_multipole.py \
        --out test/data/semicircle_multipole_reference.csv
"""
import argparse
import math
import os
import sys
import time

import mpmath as mp
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
PKG = os.path.normpath(os.path.join(HERE, "..", ".."))
URSELL_FILE_CANDIDATES = [
    "/work/shared/data/semicircle_heave_ursell_multipole.csv",
    os.path.join(PKG, "test", "data", "semicircle_heave_ursell_multipole.csv"),
]

# --------------------------------------------------------------------------------------------
# Wave source / wave dipole at the origin (on the free surface)
# --------------------------------------------------------------------------------------------
#   F(w) = PV int_0^inf exp(-k w)/(k - K) dk,   w = y + i x,  x >= 0 here.
#   Re F = S(x, y) = PV int_0^inf exp(-k y) cos(k x)/(k - K) dk   (standing-wave source)
#   Closed form (x > 0, principal branch of E1):  F = exp(-K w) [E1(-K w) - i pi]
#   F'(w) = -1/w - K F,   F''(w) = 1/w^2 - K F'.
#   Radial derivative of Re G(w):  d/dr Re G = Re[G'(w) exp(i theta)];  d/dx Re G = Re[i G'(w)].


def source_closed_form(K, w):
    """(F, F', F'') at spatial-complex point w (Re w > 0 or Im w > 0, x = Im w >= 0)."""
    K = mp.mpf(K)
    w = mp.mpc(w)
    Kw = K * w
    if mp.im(w) == 0:
        # x = 0 lies on the cut of E1(-Kw): take the limit x -> 0+ (from Im(-Kw) < 0)
        e1 = mp.conj(mp.e1(mp.conj(-Kw)))
    else:
        e1 = mp.e1(-Kw)
    F = mp.exp(-Kw) * (e1 - mp.mpc(0, 1) * mp.pi)
    F1 = -1 / w - K * F
    F2 = 1 / w ** 2 - K * F1
    return F, F1, F2


def source_pv_quadrature(K, w, n):
    """I_n = PV int_0^inf k^n exp(-k w)/(k - K) dk by direct mpmath quadrature (Re w > 0).

    F = I_0, F' = -I_1, F'' = I_2.  The pole is removed by subtracting f(K) on [0, 2K] (where
    PV int dk/(k-K) = 0); the tail is split into pieces of one oscillation period."""
    K = mp.mpf(K)
    w = mp.mpc(w)

    def f(k):
        return k ** n * mp.exp(-k * w)

    fK = f(K)
    near = mp.quad(lambda k: (f(k) - fK) / (k - K), [0, K, 2 * K])
    y, x = mp.re(w), mp.im(w)
    kmax = 2 * K + (mp.mpf(mp.mp.dps) * mp.log(10) + n * mp.log(1 + 100 / y) + 10) / y
    period = 2 * mp.pi / x if x > 0 else kmax
    step = min(period, (kmax - 2 * K) / 4)
    pts = [2 * K]
    while pts[-1] < kmax:
        pts.append(pts[-1] + step)
    tail = mp.quad(lambda k: f(k) / (k - K), pts) + mp.quad(lambda k: f(k) / (k - K), [pts[-1], mp.inf])
    return near + tail


# --------------------------------------------------------------------------------------------
# Basis functions on r = 1
# --------------------------------------------------------------------------------------------
_cache = {}


def nodes(nq, kind):
    """Quadrature nodes/weights on 0 < theta < pi/2."""
    if kind == "gauss":
        t, wt = np.polynomial.legendre.leggauss(nq)
        return (t + 1) * np.pi / 4, wt * np.pi / 4
    # 'uniform': midpoint rule (plain collocation on equally spaced angles, equal weights)
    th = (np.arange(nq) + 0.5) * (np.pi / 2) / nq
    return th, np.full(nq, (np.pi / 2) / nq)


def source_on_body(xi, nq, kind):
    """Complex-spatial F, F', F'' (as Python complex) at the nodes, cached per (xi, nq, kind)."""
    key = (float(xi), nq, kind)
    if key not in _cache:
        th, _ = nodes(nq, kind)
        vals = np.empty((nq, 3), dtype=complex)
        for i, t in enumerate(th):
            F, F1, F2 = source_closed_form(xi, mp.expj(mp.mpf(float(t))))
            vals[i] = (complex(F), complex(F1), complex(F2))
        _cache[key] = vals
    return _cache[key]


def basis(xi, mode, M, nq, kind):
    """Real basis on r = 1: returns theta, weights, normal velocity n_j, and complex (time)
    matrices V (potential) and D (radial derivative) with columns
        [outgoing wave source/dipole, wave-free multipoles m = 1..M]."""
    K = float(xi)
    th, wq = nodes(nq, kind)
    FF = source_on_body(xi, nq, kind)
    e = np.exp(1j * th)          # spatial exp(i theta) (w on r = 1)
    eK = np.exp(-K * e)          # spatial exp(-K w)
    m = np.arange(1, M + 1)
    if mode == "heave":
        # wave source: S = Re F, regular standing wave C = Re exp(-K w) = exp(-Ky) cos(Kx)
        S, Sr = FF[:, 0].real, (FF[:, 1] * e).real
        C, Cr = eK.real, (-K * eK * e).real
        # Ursell's wave-free multipoles  cos(2m th)/r^2m + K/(2m-1) cos((2m-1) th)/r^(2m-1)
        a, b = 2 * m, 2 * m - 1
        P = np.cos(np.outer(th, a)) + K / b * np.cos(np.outer(th, b))
        Pr = -a * np.cos(np.outer(th, a)) - K * np.cos(np.outer(th, b))
        nj = np.cos(th)
    else:
        # wave dipole = d/dx of the source: S_x = Re[i F'], C_x = Re[-i K exp(-K w)]
        S, Sr = (1j * FF[:, 1]).real, (1j * FF[:, 2] * e).real
        C, Cr = (-1j * K * eK).real, (1j * K * K * eK * e).real
        # antisymmetric wave-free multipoles sin((2m+1)th)/r^(2m+1) + K/(2m) sin(2m th)/r^2m
        a, b = 2 * m + 1, 2 * m
        P = np.sin(np.outer(th, a)) + K / b * np.sin(np.outer(th, b))
        Pr = -a * np.sin(np.outer(th, a)) - K * np.sin(np.outer(th, b))
        nj = np.sin(th)
    # outgoing combination (time factor exp(+j w t)):  S - j pi C  ~  -j pi e^{-Ky} e^{-jK|x|}
    V = np.column_stack([S - 1j * np.pi * C, P])
    D = np.column_stack([Sr - 1j * np.pi * Cr, Pr])
    return th, wq, nj, V, D


def solve(xi, mode, M, nq=None, kind="gauss", want_cond=False):
    """Least-squares multipole solution; returns dict of non-dimensional results."""
    if nq is None:
        nq = 2 * M + 40
    K = float(xi)
    th, wq, nj, V, D = basis(xi, mode, M, nq, kind)
    sw = np.sqrt(wq)
    Aw = D * sw[:, None]
    coef, *_ = np.linalg.lstsq(Aw, nj * sw, rcond=None)
    phi = V @ coef
    resid = math.sqrt(np.sum(wq * np.abs(D @ coef - nj) ** 2) / np.sum(wq * nj ** 2))
    # force integral over the whole wetted half circle (integrand even in theta): P = int phi n_j
    Pint = 2 * np.sum(wq * phi * nj)
    Cjj = -2 * Pint.real / np.pi           # a = -rho Re P, normalised by rho pi/2
    Njj = 2 * Pint.imag / np.pi            # b = rho omega Im P, normalised by rho omega pi/2
    # far field: coefficient c0 of (S - j pi C); source ~ -j pi c0 e^{-jK|x|};
    # dipole ~ -pi K sgn(x) c0 e^{-jK|x|};  wave amp / motion amp = K |phi_far|
    Aj = np.pi * K * abs(coef[0]) * (1.0 if mode == "heave" else K)
    # Kochin function from the body surface (a surface-integral route to the same amplitude):
    # H+ = int_C (n_j - phi d/dn) exp(-K y + j K x) ds, phi ~ j H+ e^{-Ky - jKx} as x -> +inf
    sgn = 1.0 if mode == "heave" else -1.0
    thf = np.concatenate([-th[::-1], th])
    wf = np.concatenate([wq[::-1], wq])
    phif = np.concatenate([sgn * phi[::-1], phi])
    njf = np.concatenate([sgn * nj[::-1], nj])
    psi = np.exp(-K * np.cos(thf) + 1j * K * np.sin(thf))
    dpsi = (-K * np.cos(thf) + 1j * K * np.sin(thf)) * psi
    H = np.sum(wf * (njf * psi - phif * dpsi))
    return dict(C=Cjj, N=Njj, A=Aj, A_kochin=K * abs(H), N_energy=2 * Aj ** 2 / (np.pi * K ** 2),
                resid=resid, cond=np.linalg.cond(Aw) if want_cond else None, coef=coef)


def solve_limit(mode, limit, M, nq=None):
    """xi -> infinity (phi = 0 on y = 0) or xi -> 0 (phi_y = 0 on y = 0) limits of the same
    least-squares multipole scheme (no wave term).  Returns C_jj."""
    if nq is None:
        nq = 2 * M + 40
    th, wq = nodes(nq, "gauss")
    m = np.arange(1, M + 1)
    if mode == "heave":
        n = 2 * m - 1 if limit == "inf" else 2 * m    # xi->0 heave diverges; only inf is used
        P, Pr, nj = np.cos(np.outer(th, n)), -n * np.cos(np.outer(th, n)), np.cos(th)
    else:
        n = 2 * m if limit == "inf" else 2 * m - 1
        P, Pr, nj = np.sin(np.outer(th, n)), -n * np.sin(np.outer(th, n)), np.sin(th)
    sw = np.sqrt(wq)
    c, *_ = np.linalg.lstsq(Pr * sw[:, None], nj * sw, rcond=None)
    return -2 * (2 * np.sum(wq * (P @ c) * nj)) / np.pi


def gauss_legendre_mp(n):
    """Gauss-Legendre nodes/weights on [-1, 1] at the current mpmath precision (Newton on the
    three-term recurrence, started from numpy's nodes)."""
    t0, _ = np.polynomial.legendre.leggauss(n)
    xs, ws = [], []
    for x0 in t0:
        x = mp.mpf(float(x0))
        for _ in range(100):
            p0, p1 = mp.mpf(1), x
            for k in range(2, n + 1):
                p0, p1 = p1, ((2 * k - 1) * x * p1 - (k - 1) * p0) / k
            dp = n * (x * p1 - p0) / (x ** 2 - 1)
            dx = p1 / dp
            x -= dx
            if abs(dx) < mp.mpf(10) ** (-mp.mp.dps + 2):
                break
        xs.append(x)
        ws.append(2 / ((1 - x ** 2) * dp ** 2))
    return xs, ws


def solve_mp(xi, mode, M, nq, dps):
    """Same least-squares problem entirely in mpmath (normal equations at `dps` digits), to check
    that double-precision linear algebra loses nothing.  Returns (C, N, A)."""
    with mp.workdps(dps):
        K = mp.mpf(xi)
        t, wt = gauss_legendre_mp(nq)
        th = [(x + 1) * mp.pi / 4 for x in t]
        wq = [v * mp.pi / 4 for v in wt]
        I = mp.mpc(0, 1)
        rows_V, rows_D, nj = [], [], []
        for tt in th:
            e = mp.expj(tt)
            F, F1, F2 = source_closed_form(K, e)
            eK = mp.exp(-K * e)
            if mode == "heave":
                S, Sr = mp.re(F), mp.re(F1 * e)
                C, Cr = mp.re(eK), mp.re(-K * eK * e)
                pv = [mp.cos(2 * k * tt) + K / (2 * k - 1) * mp.cos((2 * k - 1) * tt) for k in range(1, M + 1)]
                pd = [-2 * k * mp.cos(2 * k * tt) - K * mp.cos((2 * k - 1) * tt) for k in range(1, M + 1)]
                nj.append(mp.cos(tt))
            else:
                S, Sr = mp.re(I * F1), mp.re(I * F2 * e)
                C, Cr = mp.re(-I * K * eK), mp.re(I * K * K * eK * e)
                pv = [mp.sin((2 * k + 1) * tt) + K / (2 * k) * mp.sin(2 * k * tt) for k in range(1, M + 1)]
                pd = [-(2 * k + 1) * mp.sin((2 * k + 1) * tt) - K * mp.sin(2 * k * tt) for k in range(1, M + 1)]
                nj.append(mp.sin(tt))
            # time-complex: here the mpc unit plays the TIME unit j (spatial parts already real)
            rows_V.append([mp.mpc(S, -mp.pi * C)] + pv)
            rows_D.append([mp.mpc(Sr, -mp.pi * Cr)] + pd)
        n = M + 1
        G = mp.matrix(n, n)
        rhs = mp.matrix(n, 1)
        for q in range(nq):
            d = rows_D[q]
            for a in range(n):
                ca = mp.conj(d[a]) * wq[q]
                rhs[a] += ca * nj[q]
                for b in range(n):
                    G[a, b] += ca * d[b]
        c = mp.lu_solve(G, rhs)
        Pint = 2 * mp.fsum(wq[q] * nj[q] * mp.fsum(rows_V[q][a] * c[a] for a in range(n)) for q in range(nq))
        Cjj = -2 * mp.re(Pint) / mp.pi
        Njj = 2 * mp.im(Pint) / mp.pi
        Aj = mp.pi * K * abs(c[0]) * (1 if mode == "heave" else K)
        return float(Cjj), float(Njj), float(Aj)


def panel_method(xi, npan, ngauss=4):
    """OPTIONAL cross-check only (--panel-check): a plain constant-panel Green-identity BEM written
    here from scratch (no lid, so avoid the irregular frequencies).  Returns C33, N33, C22, N22.
        pi phi(P) + int_C phi dG/dn_Q ds = int_C n_j G ds,
        G = ln r - ln r1 - 2 PV int e^{-kY} cos(kX)/(k-K) dk + 2 pi j e^{-KY} cos(KX),
    X = x - x_Q, Y = y + y_Q (y down), the PV integral from source_closed_form."""
    K = float(xi)
    tb = np.linspace(-np.pi / 2, np.pi / 2, npan + 1)
    ends = np.column_stack([np.sin(tb), np.cos(tb)])          # (x, y), y down
    p0, p1 = ends[:-1], ends[1:]
    mid = 0.5 * (p0 + p1)
    h = np.linalg.norm(p1 - p0, axis=1)
    n = mid / np.linalg.norm(mid, axis=1)[:, None]              # into the fluid
    g, gw = np.polynomial.legendre.leggauss(ngauss)
    Gm = np.zeros((npan, npan), complex)
    Dm = np.zeros((npan, npan), complex)
    with mp.workdps(16):
        for jq in range(npan):
            for q in range(ngauss):
                Q = p0[jq] + 0.5 * (g[q] + 1) * (p1[jq] - p0[jq])
                wq = 0.5 * gw[q] * h[jq]
                X, Y = mid[:, 0] - Q[0], mid[:, 1] + Q[1]
                Yr = mid[:, 1] - Q[1]
                r2, r12 = X ** 2 + Yr ** 2, X ** 2 + Y ** 2
                Fc, FY, FX = np.empty(npan), np.empty(npan), np.empty(npan)
                for i in range(npan):
                    F, F1, _ = source_closed_form(K, mp.mpc(Y[i], abs(X[i])))
                    Fc[i], FY[i] = float(mp.re(F)), float(mp.re(F1))
                    FX[i] = math.copysign(1.0, X[i]) * float(-mp.im(F1))
                wave = np.exp(-K * Y)
                G = 0.5 * np.log(r2) - 0.5 * np.log(r12) - 2 * Fc + 2j * np.pi * wave * np.cos(K * X)
                dGx = -X / r2 + X / r12 + 2 * FX + 2j * np.pi * K * wave * np.sin(K * X)      # d/dx_Q
                dGy = -Yr / r2 - Y / r12 - 2 * FY - 2j * np.pi * K * wave * np.cos(K * X)     # d/dy_Q
                dG = dGx * n[jq, 0] + dGy * n[jq, 1]
                own = np.arange(npan) == jq
                # own panel: ln r analytically below, its normal derivative vanishes (flat panel)
                Gm[:, jq] += np.where(own, G - 0.5 * np.log(r2), G) * wq
                Dm[:, jq] += np.where(own, dG - (-X * n[jq, 0] - Yr * n[jq, 1]) / r2, dG) * wq
            Gm[jq, jq] += h[jq] * (math.log(h[jq] / 2) - 1)
    lhs = np.pi * np.eye(npan) + Dm
    out = []
    for nj in (n[:, 1], n[:, 0]):
        phi = np.linalg.solve(lhs, Gm @ nj)
        P = np.sum(phi * nj * h)
        out += [-2 * P.real / np.pi, 2 * P.imag / np.pi]
    return out


# --------------------------------------------------------------------------------------------
# Checks
# --------------------------------------------------------------------------------------------
def check_source_functions():
    print("== Check 1: closed-form wave source vs direct PV quadrature (mpmath, %d digits)" % mp.mp.dps)
    worst = 0.0
    for K in (0.05, 1.0, 3.252, 10.0):
        for th in (0.0, 0.4, 1.0, 1.3, 1.45):
            w = mp.expj(th)
            cf = source_closed_form(K, w)
            qd = (source_pv_quadrature(K, w, 0), -source_pv_quadrature(K, w, 1), source_pv_quadrature(K, w, 2))
            err = max(abs(a - b) / max(1, abs(a)) for a, b in zip(cf, qd))
            worst = max(worst, float(err))
    print("   F, F', F'' at r = 1, K in {0.05,1,3.252,10}, theta in {0,0.4,1,1.3,1.45}: "
          "max rel. difference %.1e" % worst)
    # free-surface condition K phi + phi_y = 0 on y = 0 and outgoing far field, closed form
    fs = 0.0
    ff = 0.0
    for K in (0.3, 1.0, 4.0):
        for x in (1.5, 3.0, 7.0):
            w = mp.mpc(0, x)
            F, F1, F2 = source_closed_form(K, w)
            fs = max(fs, abs(K * mp.re(F) + mp.re(F1)))                 # source
            fs = max(fs, abs(K * mp.re(1j * F1) + mp.re(1j * F2)))      # dipole: d/dy = d/dw
        x = mp.mpf(400)
        F, F1, _ = source_closed_form(K, mp.mpc(0, x))
        src = complex(mp.re(F)) - 1j * math.pi * math.cos(K * x)       # S - j pi C at y = 0
        ff = max(ff, abs(src - (-1j * math.pi * complex(mp.exp(-1j * K * x)))))
    print("   free-surface residual |K phi + phi_y| at y = 0 (source and dipole): %.1e" % float(fs))
    print("   far field at x = 400: |(S - j pi C) - (-j pi e^{-jKx})| = %.1e (outgoing, O(1/(Kx)^2))" % ff)
    return worst


def read_ursell():
    for path in URSELL_FILE_CANDIDATES:
        if os.path.exists(path):
            rows = []
            with open(path) as f:
                for line in f:
                    if line.startswith("#") or line.startswith("omega_star"):
                        continue
                    v = [float(s) for s in line.split(",")]
                    om, KR, a, b, amp = v
                    rows.append((KR, a, b / om, amp))
            return path, rows
    return None, []


def default_xi_list():
    xs = {0.01, 0.02, 1.818, 3.252, 5.0, 10.0}
    xs |= {round(0.05 * k, 10) for k in range(1, 71)}           # 0.05 .. 3.50
    xs |= {round(1.60 + 0.02 * k, 10) for k in range(21)}       # 1.60 .. 2.00
    xs |= {round(3.00 + 0.02 * k, 10) for k in range(26)}       # 3.00 .. 3.50
    return sorted(xs)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--M", type=int, default=320, help="number of wave-free multipoles (default 320)")
    ap.add_argument("--dps", type=int, default=30, help="mpmath digits for the wave source (default 30)")
    ap.add_argument("--out", default=None, help="write the CSV table here (default: stdout only summary)")
    ap.add_argument("--panel-check", action="store_true",
                    help="also run the optional independent constant-panel BEM cross-check (about 3 min)")
    ap.add_argument("--quick", action="store_true", help="skip the slow checks (PV quadrature, mpmath solve)")
    args = ap.parse_args()
    mp.mp.dps = args.dps
    M, Mc = args.M, args.M // 2
    t0 = time.time()
    print("Semicircle multipole reference: M = %d wave-free multipoles (+ wave source/dipole), "
          "Gauss-Legendre least squares on %d angles in (0, pi/2), wave source via mpmath E1 at %d digits"
          % (M, 2 * M + 40, args.dps))

    if not args.quick:
        check_source_functions()

    # ---- convergence with the number of multipoles at a few frequencies
    print("== Check 2: convergence with the number of multipoles M (max rel. change of C, N, A vs M/2)")
    for xi in (0.1, 1.0, 1.818, 3.252, 10.0):
        line = []
        prev = {}
        for MM in (10, 20, 40, 80, 160, 320, 640):
            if MM > M:
                break
            cur = {md: solve(xi, md, MM) for md in ("heave", "sway")}
            if prev:
                ch = max(abs(cur[md][k] - prev[md][k]) / abs(cur[md][k]) for md in cur for k in ("C", "N", "A"))
                line.append("%d:%.1e" % (MM, ch))
            prev = cur
        print("   xi = %-6g " % xi + "  ".join(line))

    # ---- quadrature / collocation independence
    print("== Check 3: collocation independence at M = %d (rel. change of C, N, A)" % Mc)
    for xi in (0.5, 1.818, 3.252):
        out = []
        for md in ("heave", "sway"):
            ref = solve(xi, md, Mc)
            alt1 = solve(xi, md, Mc, nq=3 * Mc + 100)
            alt2 = solve(xi, md, Mc, nq=4 * Mc, kind="uniform")
            d1 = max(abs(alt1[k] - ref[k]) / abs(ref[k]) for k in ("C", "N", "A"))
            d2 = max(abs(alt2[k] - ref[k]) / abs(ref[k]) for k in ("C", "N", "A"))
            out.append("%s: more Gauss nodes %.1e, equispaced collocation %.1e" % (md, d1, d2))
        print("   xi = %-6g %s" % (xi, "; ".join(out)))

    if not args.quick:
        print("== Check 4: whole solve in mpmath (%d digits, normal equations) vs double, M = 20, 80 angles"
              % (2 * args.dps))
        worst = 0.0
        for xi in (0.5, 3.252):
            for md in ("heave", "sway"):
                cm = solve_mp(xi, md, 20, 80, 2 * args.dps)
                cd = solve(xi, md, 20, nq=80)
                worst = max(worst, max(abs(a - cd[k]) / abs(a) for a, k in zip(cm, ("C", "N", "A"))))
        print("   max rel. difference %.1e" % worst)

    # ---- the table
    xis = default_xi_list()
    rows, est = [], {k: 0.0 for k in ("C33", "N33", "A3", "C22", "N22", "A2")}
    energy = 0.0
    kochin = 0.0
    resid = 0.0
    for xi in xis:
        h, s = solve(xi, "heave", M), solve(xi, "sway", M)
        hc, sc = solve(xi, "heave", Mc), solve(xi, "sway", Mc)
        rows.append((xi, h["C"], h["N"], h["A"], s["C"], s["N"], s["A"]))
        for name, r, rc, k in (("C33", h, hc, "C"), ("N33", h, hc, "N"), ("A3", h, hc, "A"),
                               ("C22", s, sc, "C"), ("N22", s, sc, "N"), ("A2", s, sc, "A")):
            est[name] = max(est[name], abs(r[k] - rc[k]) / abs(r[k]))
        for r in (h, s):
            energy = max(energy, abs(r["N"] - r["N_energy"]) / r["N"])
            kochin = max(kochin, abs(r["A"] - r["A_kochin"]) / r["A"])
            resid = max(resid, r["resid"])
    print("== Table: %d frequencies xi = %g .. %g" % (len(xis), xis[0], xis[-1]))
    print("== Check 5: energy balance N_jj = 2 A_j^2 / (pi xi^2): max rel. difference %.1e" % energy)
    print("   far-field amplitude from source coefficient vs Kochin surface integral: max rel. diff %.1e" % kochin)
    print("   max relative L2 residual of the body condition at M = %d: %.1e" % (M, resid))
    print("== Check 6: change M/2 = %d -> M = %d over the table (max rel.): " % (Mc, M)
          + ", ".join("%s %.1e" % (k, v) for k, v in est.items()))

    # ---- Ursell file
    path, urs = read_ursell()
    if urs:
        worst = {(name, lim): (0.0, 0.0) for name in ("C33", "N33", "A3") for lim in (1.0, 9.9)}
        for KR, a, b, amp in urs:
            r = solve(KR, "heave", Mc)
            for name, mine, theirs in (("C33", r["C"], a), ("N33", r["N"], b), ("A3", r["A"], amp)):
                d = abs(mine - theirs) / abs(mine)
                for lim in (1.0, 9.9):
                    if KR <= lim + 1e-9 and d > worst[(name, lim)][0]:
                        worst[(name, lim)] = (d, KR)
        print("== Check 7: heave (M = %d) vs %s (%d rows, xi %.2f..%.2f), max rel. difference:" % (
            Mc, path, len(urs), urs[0][0], urs[-1][0]))
        for lim, txt in ((1.0, "xi <= 1   "), (9.9, "all rows  ")):
            print("   " + txt + ", ".join("%s %.1e (xi=%.2f)" % (k[0], v[0], v[1])
                                       for k, v in worst.items() if k[1] == lim))
    else:
        print("== Check 7: Ursell file not found, skipped")

    # ---- Vugts (1968) curves digitized from his figures (1-3 % read-off accuracy)
    vpath = os.path.join(PKG, "test", "data", "semicircle_vugts1968_digitized.csv")
    if os.path.exists(vpath):
        acc = {}
        with open(vpath) as f:
            for line in f:
                if line.startswith("#") or line.startswith("mode,"):
                    continue
                mode, qty, kind, om, val = line.split(",")[:5]
                om, val = float(om), float(val)
                if kind != "analytical" or om < 0.1 or qty not in ("added_mass", "damping", "radiated_wave_ratio"):
                    continue
                r = solve(om * om, mode, 80)
                mine = {"added_mass": r["C"], "damping": r["N"] * om, "radiated_wave_ratio": r["A"]}[qty]
                acc.setdefault((mode, qty), []).append((mine, val))
        out = []
        for (mode, qty), v in sorted(acc.items()):
            scale = max(abs(t) for _, t in v)
            rms = math.sqrt(sum((m - t) ** 2 for m, t in v) / len(v)) / scale
            out.append("%s %s: rms %.1f%%, max %.1f%% (%d pts)" % (
                mode, qty, 100 * rms, 100 * max(abs(m - t) for m, t in v) / scale, len(v)))
        print("== Check 7b: vs Vugts (1968) analytical curves digitized from figures (%s), "
              "difference / curve maximum:" % os.path.relpath(vpath, PKG))
        for o in out:
            print("   " + o)

    # ---- BEM values quoted in THEORY §6.1 / the task
    print("== Check 8: vs the quoted BEM values (80 panels, ~1e-4)")
    bem = {0.5: (0.6447, 0.8116, 0.5646, 0.9933, 0.8510, 0.5781),
           1.0: (0.6049, 0.3965, 0.7892, 0.3819, 0.7471, 1.0832),
           2.0: (0.7265, 0.1210, 0.8718, 0.1886, 0.3843, 1.5535),
           3.0: (0.8134, 0.0462, 0.8081, 0.1948, 0.2273, 1.7912),
           5.0: (0.8948, 0.0104, 0.6404, 0.2461, 0.1025, 2.0058),
           10.0: (0.9526, 0.00094, 0.3850, 0.3186, 0.0288, 2.127)}
    table = {round(r[0], 6): r for r in rows}
    for xi, ref in bem.items():
        r = table[round(xi, 6)]
        print("   xi=%-4g mp  " % xi + " ".join("%9.5f" % v for v in r[1:]))
        print("          BEM " + " ".join("%9.5f" % v for v in ref)
              + "   max abs diff %.1e" % max(abs(a - b) for a, b in zip(r[1:], ref)))

    # ---- limits
    print("== Check 9: limits")
    cinf3, cinf2 = solve_limit("heave", "inf", M), solve_limit("sway", "inf", M)
    cinf2c = solve_limit("sway", "inf", Mc)
    print("   xi -> inf with the same scheme (phi = 0 on y = 0): C33 = %.8f (exact 1), "
          "C22 = %.7f (M=%d: %.7f; exact 4/pi^2 = %.7f)" % (cinf3, cinf2, Mc, cinf2c, 4 / math.pi ** 2))
    trend = []
    for xi in (5.0, 10.0, 20.0, 50.0, 100.0):
        h, s = solve(xi, "heave", M), solve(xi, "sway", M)
        trend.append("xi=%g: C33 %.5f C22 %.5f" % (xi, h["C"], s["C"]))
    print("   large-xi trend: " + "; ".join(trend))
    trend = []
    for xi in (0.001, 0.005, 0.01, 0.05):
        h, s = solve(xi, "heave", M), solve(xi, "sway", M)
        trend.append("xi=%g: C22 %.5f N33 %.4f A3/(2xi) %.4f" % (xi, s["C"], h["N"], h["A"] / (2 * xi)))
    print("   small-xi trend (C22 -> 1, N33 -> 8/pi = %.4f, A3 -> 2 xi): " % (8 / math.pi) + "; ".join(trend))

    if args.panel_check:
        print("== Check 10 (optional): independent constant-panel BEM in this script, 80/160/320 panels,")
        print("   Richardson (error ~ N^-2) vs multipole; columns C33 N33 C22 N22")
        for xi in (1.0, 2.5):
            res = [panel_method(xi, npan) for npan in (80, 160, 320)]
            rich = [c + (c - b) / 3 for b, c in zip(res[1], res[2])]
            h, s_ = solve(xi, "heave", M), solve(xi, "sway", M)
            mpv = [h["C"], h["N"], s_["C"], s_["N"]]
            for npan, r in zip((80, 160, 320), res):
                print("   xi=%-4g N=%-4d " % (xi, npan) + " ".join("%.6f" % v for v in r))
            print("   xi=%-4g Richardson " % xi + " ".join("%.6f" % v for v in rich))
            print("   xi=%-4g multipole  " % xi + " ".join("%.6f" % v for v in mpv)
                  + "   max rel. diff %.1e" % max(abs(a - b) / abs(b) for a, b in zip(rich, mpv)))

    print("done in %.1f s" % (time.time() - t0))

    if args.out:
        with open(args.out, "w") as f:
            f.write("# Half-immersed circular cylinder (semicircle, radius R), deep water: heave and sway radiation\n")
            f.write("# coefficients by Ursell's multipole expansion (independent of the package's BEM and Green function).\n")
            f.write("# Method: outgoing wave source (heave) / wave dipole (sway) at the centre + M = %d wave-free multipoles\n" % M)
            f.write("#   heave: cos(2m t)/r^2m + K/(2m-1) cos((2m-1)t)/r^(2m-1);  sway: sin((2m+1)t)/r^(2m+1) + K/(2m) sin(2m t)/r^2m\n")
            f.write("#   body condition on r = R imposed by continuous least squares (%d Gauss-Legendre angles on 0 < t < pi/2);\n" % (2 * M + 40))
            f.write("#   wave source/dipole PV integrals via exp(-Kw)[E1(-Kw) - i pi] with mpmath at %d digits (checked against\n" % args.dps)
            f.write("#   direct PV quadrature); linear algebra in double (checked against a full mpmath solve).\n")
            f.write("# Normalisation: xi = omega^2 R/g; Cjj = a_jj/(rho pi R^2/2); Njj = b_jj/(rho omega pi R^2/2);\n")
            f.write("#   Aj = far-field radiated wave amplitude (one side) / motion amplitude.  Energy: Njj = 2 Aj^2/(pi xi^2).\n")
            f.write("# Estimated accuracy (max rel. change M=%d -> %d over the table, algebraic convergence ~M^-3, so the\n" % (Mc, M))
            f.write("#   actual error is smaller still): " + ", ".join("%s %.0e" % (k, v) for k, v in est.items()) + "\n")
            f.write("#   energy balance holds to %.0e (rel.); no irregular frequencies (rows at xi = 1.818, 3.252 are regular).\n" % energy)
            f.write("# Regenerate: /usr/bin/python3 scripts/reference/semicircle_multipole.py --out test/data/semicircle_multipole_reference.csv\n")
            f.write("# Documentation: docs/validation/SEMICIRCLE_REFERENCE.md\n")
            f.write("xi,C33,N33,A3,C22,N22,A2\n")
            for r in rows:
                f.write("%.3f," % r[0] + ",".join("%.8g" % v for v in r[1:]) + "\n")
        print("wrote %s (%d rows)" % (args.out, len(rows)))


if __name__ == "__main__":
    sys.exit(main())
