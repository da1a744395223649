"""numpy/scipy/matplotlib baseline of `beatlab paper --out DIR`.

The whole beat-period study of the paper's system (Zhauyt, Bauyrzhan &
Tursynkali: masses m1 = 2 kg, m2 = 3 kg, a rolling rigid body m3 = 8 kg of
radius R = 0.4 m, springs c1 = 2000, c2 = 4000, c3 = 3000 N/m), done the way a
researcher would with the scientific Python stack, in one run:

1. modal analysis (scipy.linalg.eigh(K, M)), characteristic polynomial,
   beat period, self-checks;
2. free response from x0 = (0.01, 0) m, 10 s at 1 ms: exact modal
   superposition, velocity Verlet, Newmark (average acceleration), scipy
   solve_ivp RK45 (rtol 1e-10, atol 1e-13), and the exact response from each
   pure mode shape; energies, errors, phase of a(t) against v(t);
3. Hann-windowed amplitude spectra with sub-bin peak refinement;
4. sweeps of c3, m1, m2, m3 and R (241 log points, eigh per point) with
   veering detection;
5. the beat-period map T_b(c1, c2) on 400 x 400 log points (vectorised closed
   form) and its coalescence point (least squares on K - lambda*M = 0);
6. matplotlib figures (ten-panel figure, each panel alone, map, sweeps),
   PNG and SVG;
7. CSV/NPY data, results.json (same layout as beatlab's), the paper's printed
   numbers and claims with verdicts, report.md and a self-contained
   report.html.

It is the Python side of bench/paper.sh, timed end to end (process start to
last file written) against `beatlab paper`:

    python3 bench/python/paper_matplotlib.py OUTDIR
"""
import base64
import html
import io
import json
import math
import os
import sys

import numpy as np
import scipy.linalg
from scipy.integrate import solve_ivp
from scipy.ndimage import maximum_filter, minimum_filter
from scipy.optimize import least_squares, minimize_scalar

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

EPS = np.finfo(float).eps

# --------------------------------------------------------------------------
# The model: T = ½ Σ m (gᵀẋ)², U = ½ Σ c (hᵀx)²  (Eqs. 1 and 3 of the paper)
# --------------------------------------------------------------------------
PARAMS = dict(m1=2.0, m2=3.0, m3=8.0, R=0.4, c1=2000.0, c2=4000.0, c3=3000.0)
UNITS = dict(m1="kg", m2="kg", m3="kg", R="m", c1="N/m", c2="N/m", c3="N/m")
COORDS = ["x1", "x2"]
X0 = np.array([0.01, 0.0])
V0 = np.zeros(2)
DT, T_END = 1e-3, 10.0
SWEEP_POINTS, MAP_POINTS = 241, 400
DEGENERATE_GAP = 1e-9  # relative gap below which ω1 = ω2


def inertias(p):
    """(inertia, velocity coefficients) of each term of the kinetic energy."""
    r = p["R"]
    return [
        (p["m1"], (1.0, 0.0)),
        (p["m2"], (0.0, 1.0)),
        (p["m3"], (1.0, 0.5)),  # translation of m3 with ẋ1 + ẋ2/2
        (p["m3"] * r**2 / 2, (1 / r, 1 / (2 * r))),  # rolling, ω = (ẋ1 + ẋ2/2)/R
    ]


def springs(p):
    """(stiffness, stretch coefficients) of each spring."""
    return [(p["c1"], (1.0, 0.0)), (p["c2"], (0.0, 1.0)), (p["c3"], (1.0, 0.5))]


def quadratic_form(elements):
    """Σ value·g gᵀ; values may be arrays (the matrix axes come last)."""
    return sum(np.multiply.outer(np.asarray(v, float), np.outer(g, g)) for v, g in elements)


def assemble(p):
    return quadratic_form(inertias(p)), quadratic_form(springs(p))


# --------------------------------------------------------------------------
# 1. Modal analysis
# --------------------------------------------------------------------------
def characteristic_polynomial(M, K):
    """A k⁴ − B k² + C = 0 for 2 × 2 M, K (entries may be arrays)."""
    a11, a12, a22 = M[..., 0, 0], M[..., 0, 1], M[..., 1, 1]
    c11, c12, c22 = K[..., 0, 0], K[..., 0, 1], K[..., 1, 1]
    A = a11 * a22 - a12 * a12
    B = a11 * c22 + a22 * c11 - 2.0 * a12 * c12
    C = c11 * c22 - c12 * c12
    # B² − 4AC written without cancellation (a sum of squares near ω1 = ω2)
    d1 = a11 * c22 - a22 * c11
    disc = np.maximum(d1 * d1 + 4.0 * (a11 * c12 - a12 * c11) * (a22 * c12 - a12 * c22), 0.0)
    q = 0.5 * (B + np.sqrt(disc))
    return A, B, C, disc, C / q, q / A


def beat(k2_lo, k2_hi):
    """(|ω2 − ω1|, T_b or inf, degenerate) from k²1 ≤ k²2."""
    w1, w2 = np.sqrt(k2_lo), np.sqrt(k2_hi)
    diff = np.abs(k2_hi - k2_lo) / (w1 + w2)
    degenerate = diff <= DEGENERATE_GAP * w2
    with np.errstate(divide="ignore"):
        tb = np.where(degenerate, np.inf, 2 * np.pi / diff)
    return diff, tb, degenerate


class Modes:
    """Eigenvalues, shapes and checks of one (M, K)."""

    def __init__(self, M, K):
        n = len(M)
        lam, phi = scipy.linalg.eigh(K, M)  # φᵀMφ = I, ascending
        mass_eigs = np.linalg.eigvalsh(M)
        self.condition = mass_eigs[-1] / mass_eigs[0]
        zero_tol = 64 * n * EPS * np.linalg.norm(K) / mass_eigs[0]
        if lam.min() < -zero_tol:
            raise ValueError(f"negative eigenvalue {lam.min()}")
        self.rigid = np.abs(lam) <= zero_tol
        lam = np.where(self.rigid, 0.0, lam)
        # sign convention: first non-negligible component positive
        for i in range(n):
            col = phi[:, i]
            first = np.flatnonzero(np.abs(col) > np.sqrt(EPS) * np.abs(col).max())[0]
            if col[first] < 0:
                phi[:, i] = -col
        self.lam, self.phi = lam, phi
        self.omega = np.sqrt(lam)
        self.freq = self.omega / (2 * np.pi)
        self.unit = phi / np.linalg.norm(phi, axis=0)
        self.ratio = phi / phi[0]  # A_j/A_1 of each mode (columns)
        self.diff, self.tb, self.degenerate = (float(v) for v in beat(lam[0], lam[1]))
        self.degenerate = bool(self.degenerate)
        A, B, C, disc, r1, r2 = characteristic_polynomial(M, K)
        self.poly = dict(A=A, B=B, C=C, discriminant=disc, roots=[r1, r2])
        self.checks = self._checks(M, K, (r1, r2))

    def _checks(self, M, K, roots):
        n = len(M)
        mn, kn = np.linalg.norm(M), np.linalg.norm(K)
        phi, lam = self.phi, self.lam
        res = np.linalg.norm(K @ phi - (M @ phi) * lam, axis=0)
        residual = np.max(res / ((kn + np.abs(lam) * mn) * np.linalg.norm(phi, axis=0)))
        ortho = np.abs(np.triu(phi.T @ M @ phi - np.eye(n))).max()
        sym = max(np.abs(np.triu(a - a.T, 1)).max() / np.abs(a).max() for a in (M, K))
        scale = max(self.condition, 1.0)
        tol = 256 * n * EPS * scale
        poly_diff = np.max(np.abs(lam - np.array(roots))) / max(abs(lam[-1]), np.finfo(float).tiny)
        assert residual <= tol and ortho <= tol and sym <= 16 * EPS, "eigen self-check failed"
        assert poly_diff <= 64 * EPS * scale, "characteristic polynomial disagrees with eigh"
        return dict(residual_max=residual, orthogonality_max=ortho, symmetry_max=sym,
                    mass_condition_number=self.condition,
                    characteristic_polynomial_max_relative_difference=poly_diff,
                    tolerance=tol)

    def mode_list(self):
        out = []
        for i in range(len(self.lam)):
            out.append(dict(
                index=i + 1, eigenvalue=self.lam[i], omega_rad_s=self.omega[i],
                frequency_hz=self.freq[i],
                period_s=None if self.rigid[i] else 2 * np.pi / self.omega[i],
                shape_unit=self.unit[:, i], shape_mass_normalized=self.phi[:, i],
                amplitude_ratios=self.ratio[:, i], rigid_body=bool(self.rigid[i])))
        return out


def modal_study(p):
    M, K = assemble(p)
    m = Modes(M, K)
    report = dict(
        model="paper", coordinates=COORDS, parameters=dict(p), mass_matrix=M,
        stiffness_matrix=K, characteristic_polynomial=m.poly, modes=m.mode_list(),
        beat_period_s=None if m.degenerate else m.tb, degenerate=m.degenerate,
        beat_periods=[dict(modes=[1, 2], omega_difference_rad_s=m.diff,
                           beat_period_s=None if m.degenerate else m.tb,
                           degenerate=m.degenerate)],
        checks=m.checks)
    return M, K, m, report


# --------------------------------------------------------------------------
# 2. Free response: exact and three integrators
# --------------------------------------------------------------------------
def exact_response(m, M, x0, v0, t):
    """Modal superposition, vectorised over time."""
    q0, qd0 = m.phi.T @ M @ x0, m.phi.T @ M @ v0
    wt = np.outer(t, m.omega)
    c, s = np.cos(wt), np.sin(wt)
    q = c * q0 + s * (qd0 / m.omega)
    qd = -s * (q0 * m.omega) + c * qd0
    qdd = -q * m.omega**2
    return q @ m.phi.T, qd @ m.phi.T, qdd @ m.phi.T


def modal_amplitudes(m, M, x0, v0):
    """Eq. (13): x = Σ A_i ψ_i sin(ω_i t + β_i) with unit shapes ψ_i."""
    a = m.phi.T @ M @ x0
    b = (m.phi.T @ M @ v0) / m.omega
    return np.linalg.norm(m.phi, axis=0) * np.hypot(a, b), np.arctan2(a, b)


def verlet(M, K, x0, v0, dt, n):
    minv_k = np.linalg.solve(M, K)
    x, v, a = np.empty((n, 2)), np.empty((n, 2)), np.empty((n, 2))
    x[0], v[0], a[0] = x0, v0, -minv_k @ x0
    for k in range(1, n):
        vh = v[k - 1] + 0.5 * dt * a[k - 1]
        x[k] = x[k - 1] + dt * vh
        a[k] = -minv_k @ x[k]
        v[k] = vh + 0.5 * dt * a[k]
    return x, v, a, dict(steps=n - 1, rejected_steps=0, evaluations=n)


def newmark(M, K, x0, v0, dt, n, beta=0.25, gamma=0.5):
    c0, c1, c2 = 1 / (beta * dt**2), 1 / (beta * dt), 1 / (2 * beta) - 1
    d0 = gamma / (beta * dt)
    factor = scipy.linalg.cho_factor(K + c0 * M)
    x, v, a = np.empty((n, 2)), np.empty((n, 2)), np.empty((n, 2))
    x[0], v[0], a[0] = x0, v0, np.linalg.solve(M, -K @ x0)
    for k in range(1, n):
        p = M @ (c0 * x[k - 1] + c1 * v[k - 1] + c2 * a[k - 1])
        x[k] = scipy.linalg.cho_solve(factor, p, check_finite=False)
        dx = x[k] - x[k - 1]
        a[k] = c0 * dx - c1 * v[k - 1] - c2 * a[k - 1]
        v[k] = d0 * dx + (1 - gamma / beta) * v[k - 1] + dt * (1 - gamma / (2 * beta)) * a[k - 1]
    return x, v, a, dict(steps=n - 1, rejected_steps=0, evaluations=1)


def rk45(M, K, x0, v0, t):
    minv_k = np.linalg.solve(M, K)
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-minv_k, np.zeros((2, 2))]])
    sol = solve_ivp(lambda _t, y: A @ y, (t[0], t[-1]), np.concatenate([x0, v0]),
                    method="RK45", rtol=1e-10, atol=1e-13, t_eval=t)
    assert sol.success, sol.message
    x, v = sol.y[:2].T, sol.y[2:].T
    # solve_ivp does not report its step count; RK45 spends 6 evaluations per
    # attempted step (FSAL) plus 2 for the initial step selection.
    return x, v, -x @ minv_k.T, dict(steps=(sol.nfev - 2) // 6, rejected_steps=None,
                                     evaluations=sol.nfev)


def energies(M, K, x, v):
    kin = 0.5 * np.einsum("ij,jk,ik->i", v, M, v)
    pot = 0.5 * np.einsum("ij,jk,ik->i", x, K, x)
    return kin, pot


# --------------------------------------------------------------------------
# 3. Spectra, sub-bin peaks, phase of a against v
# --------------------------------------------------------------------------
class Analyzer:
    """Periodic Hann window, rfft amplitude spectrum and the windowed DTFT."""

    def __init__(self, n, dt):
        self.n, self.dt = n, dt
        self.idx = np.arange(n, dtype=float)
        self.w = 0.5 - 0.5 * np.cos(2 * np.pi * self.idx / n)  # periodic Hann
        self.sum_w = self.w.sum()
        self.df = 1.0 / (n * dt)
        self.f = np.arange(n // 2 + 1) * self.df

    def spectrum(self, x):
        amp = 2 * np.abs(np.fft.rfft(self.w * x)) / self.sum_w
        amp[0] /= 2
        if self.n % 2 == 0:
            amp[-1] /= 2
        return amp

    def dtft(self, x, f, moments=1):
        """Σ wₙxₙ nᵏ e^{−2πifnΔt} for k < moments."""
        ue = self.w * x * np.exp(-2j * np.pi * f * self.dt * self.idx)
        out = [ue.sum()]
        for _ in range(1, moments):
            ue = ue * self.idx
            out.append(ue.sum())
        return out

    def refine(self, x, k, amp):
        """Maximise |X(f)|² near bin k: parabola on log amplitudes, then Newton
        on P'(f) = 0; bounded scalar search as a fallback."""
        df = self.df
        lo, hi = (k - 1) * df, (k + 1) * df
        l, c, r = np.log(max(amp[k - 1], 1e-300)), np.log(amp[k]), np.log(max(amp[k + 1], 1e-300))
        denom = l - 2 * c + r
        f = k * df + (0.5 * (l - r) / denom * df if denom < 0 else 0.0)
        g = 2 * np.pi * self.dt
        prev = np.inf
        for _ in range(12):
            X0, X1, X2 = self.dtft(x, f, moments=3)
            dX, ddX = -1j * g * X1, -g * g * X2
            d1 = 2 * (X0.conjugate() * dX).real
            d2 = 2 * (abs(dX) ** 2 + (X0.conjugate() * ddX).real)
            if not d2 < 0:
                break
            step = -d1 / d2
            if abs(step) <= 1e-12 * df or (abs(step) <= 1e-6 * df and abs(step) > 0.5 * prev):
                return f
            f += step
            if not lo <= f <= hi:
                break
            prev = abs(step)
        res = minimize_scalar(lambda f: -abs(self.dtft(x, f)[0]), bounds=(lo, hi),
                              method="bounded", options=dict(xatol=1e-9 * df))
        return res.x

    def peaks(self, x, amp=None, limit=None):
        """Bins that are the largest within ±3 bins and ≥ 1 % of the top bin,
        refined; strongest first."""
        amp = self.spectrum(x) if amp is None else amp
        top = amp[1:].max()
        if not top > 0:
            return []
        is_peak = (amp == maximum_filter(amp, size=7, mode="nearest")) & (amp >= 0.01 * top)
        is_peak[[0, -1]] = False
        cand = np.flatnonzero(is_peak)
        cand = cand[np.argsort(-amp[cand], kind="stable")][:limit]
        out = []
        for k in cand:
            f = self.refine(x, k, amp)
            out.append(dict(frequency_hz=f, amplitude=2 * abs(self.dtft(x, f)[0]) / self.sum_w,
                            bin_frequency_hz=self.f[k]))
        return sorted(out, key=lambda p: -p["amplitude"])

    def phase_lead_deg(self, a, b):
        """Phase of b relative to a at a's strongest refined peak, degrees."""
        pk = self.peaks(a, limit=1)
        if not pk:
            return None
        A, = self.dtft(a, pk[0]["frequency_hz"])
        B, = self.dtft(b, pk[0]["frequency_hz"])
        deg = math.degrees(np.angle(B * A.conjugate()))
        return deg + 360 if deg <= -180 else deg


def run_summary(method, m, M, K, x0, v0, t, x, v, a, stats, exact_x, an):
    """Energy, error, spectra, matched peaks and phases of one run."""
    kin, pot = energies(M, K, x, v)
    e0 = kin[0] + pot[0]
    drift = np.abs(kin + pot - e0).max() / e0
    err = 0.0 if exact_x is None else np.abs(x - exact_x).max() / np.abs(exact_x).max()
    amps, phases = modal_amplitudes(m, M, x0, v0)
    spectra, peaks, leads = [], [], []
    n = an.n
    for j, q in enumerate(COORDS):
        amp = an.spectrum(x[:n, j])
        spectra.append(amp)
        for pk in an.peaks(x[:n, j], amp):
            i = int(np.argmin(np.abs(m.freq - pk["frequency_hz"])))
            fi = m.freq[i]
            peaks.append(dict(coordinate=q, **pk, analytic_hz=fi, mode=i + 1,
                              relative_error=abs(pk["frequency_hz"] - fi) / fi,
                              bin_relative_error=abs(pk["bin_frequency_hz"] - fi) / fi))
        leads.append(an.phase_lead_deg(v[:n, j], a[:n, j]))
    summary = dict(
        model="paper", coordinates=COORDS, method=method, dt_s=DT, duration_s=t[-1],
        samples=len(t), x0_m=x0, v0_m_s=v0,
        energy=dict(initial_j=e0, max_relative_drift=drift), max_error_vs_exact=err,
        stats=stats, modal=dict(amplitudes=amps, phases_rad=phases, frequencies_hz=m.freq),
        window="hann", spectrum_resolution_hz=an.df, spectrum_peaks=peaks,
        phase_lead_acc_vs_vel_deg=leads)
    return summary, dict(x=x, v=v, a=a, T=kin, U=pot, spectra=spectra)


def simulations(m, M, K):
    t = np.arange(int(round(T_END / DT)) + 1) * DT
    # Spectra over the half-open record [0, T): every sample but the last,
    # which closes the period (as beatlab: bins exactly k/T).
    an = Analyzer(len(t) - 1, DT)
    xe, ve, ae = exact_response(m, M, X0, V0, t)
    none = dict(steps=0, rejected_steps=0, evaluations=0)
    exact, traj = run_summary("exact", m, M, K, X0, V0, t, xe, ve, ae, none, None, an)
    integrators = []
    for name, run in [("verlet", lambda: verlet(M, K, X0, V0, DT, len(t))),
                      ("newmark", lambda: newmark(M, K, X0, V0, DT, len(t))),
                      ("rk45", lambda: rk45(M, K, X0, V0, t))]:
        x, v, a, stats = run()
        integrators.append(run_summary(name, m, M, K, X0, V0, t, x, v, a, stats, xe, an)[0])
    pure = []
    amp = np.abs(X0).max()
    for i in range(2):
        x0 = amp * m.unit[:, i] / np.abs(m.unit[:, i]).max()
        x, v, a = exact_response(m, M, x0, V0, t)
        pure.append(run_summary("exact", m, M, K, x0, V0, t, x, v, a, none, None, an)[0])
    traj["t"], traj["f"] = t, an.f
    return exact, integrators, pure, traj


# --------------------------------------------------------------------------
# 4. Sweeps with veering detection
# --------------------------------------------------------------------------
def mac(a, b):
    d = (a @ a) * (b @ b)
    return (a @ b) ** 2 / d if d > 0 else 0.0


def veering(values, points, solve):
    """Interior minima of k²2 − k²1: a crossing if the refined gap closes, a
    veering if it stays open and the shapes exchange (MAC ≥ ½)."""
    g = np.array([max(pt.lam[1] - pt.lam[0], 0.0) for pt in points])
    veerings, crossings = [], []
    for p in range(1, len(values) - 1):
        if not (g[p] <= g[p - 1] and g[p] <= g[p + 1] and (g[p] < g[p - 1] or g[p] < g[p + 1])):
            continue
        if g[p] == g[p - 1]:
            continue
        res = minimize_scalar(lambda v: solve(v).lam @ (-1, 1), method="bounded",
                              bounds=(values[p - 1], values[p + 1]),
                              options=dict(xatol=1e-13 * values[p + 1]))
        best = solve(res.x)
        gap = best.diff
        gap_rel = gap / best.omega[1]
        if gap_rel <= DEGENERATE_GAP:
            crossings.append(dict(modes=[1, 2], value=res.x, omega_rad_s=best.omega.mean(),
                                  gap_relative=gap_rel))
            continue
        pl, pr = p, p
        while pl > 0 and g[pl - 1] >= g[pl]:
            pl -= 1
        while pr + 1 < len(g) and g[pr + 1] >= g[pr]:
            pr += 1
        shape = lambda q, j: points[q].unit[:, j]  # noqa: E731
        exchange = min(mac(shape(pl, 0), shape(pr, 1)), mac(shape(pl, 1), shape(pr, 0)))
        if exchange < 0.5:
            continue
        start = next((q for q in range(p, pl - 1, -1) if mac(shape(q, 0), shape(pl, 0)) >= 0.9), pl)
        end = next((q for q in range(p, pr + 1) if mac(shape(q, 0), shape(pr, 0)) >= 0.9), pr)
        nmin = min([mac(shape(q, 0), shape(q + 1, 0)) for q in range(start, end)], default=1.0)
        veerings.append(dict(modes=[1, 2], start_value=values[start], end_value=values[end],
                             min_gap_value=res.x, min_gap_rad_s=gap, min_gap_relative=gap_rel,
                             exchange_mac=exchange, neighbour_mac_min=nmin))
    return veerings, crossings


def sweep(name, lo, hi):
    values = np.geomspace(lo, hi, SWEEP_POINTS)

    def solve(v):
        return Modes(*assemble({**PARAMS, name: v}))

    points = [solve(v) for v in values]
    veer, cross = veering(values, points, solve)
    return dict(
        model="paper", parameter=name, unit=UNITS[name], spacing="log", values=values,
        points=[dict(value=v, modes=pt.mode_list(),
                     beat_period_s=None if pt.degenerate else pt.tb, degenerate=pt.degenerate)
                for v, pt in zip(values, points)],
        veering=veer, crossings=cross), points


# --------------------------------------------------------------------------
# 5. Beat-period map and its coalescence point
# --------------------------------------------------------------------------
def map_eigenvalues(c1, c2):
    M, K = assemble({**PARAMS, "c1": c1, "c2": c2})
    _, _, _, _, k2_lo, k2_hi = characteristic_polynomial(M, K)
    return k2_lo, k2_hi


def coalescence(c1, c2, gap_rel, k2_lo, k2_hi):
    """Solve K(c1, c2) = λM from the local minima of the relative gap."""
    seeds = np.argwhere(gap_rel <= minimum_filter(gap_rel, size=3, mode="nearest"))
    seeds = seeds[np.argsort(gap_rel[tuple(seeds.T)], kind="stable")][:64]
    M = assemble(PARAMS)[0]
    dlx, dly = np.diff(np.log(c1))[0], np.diff(np.log(c2))[0]
    found = []
    for i, j in seeds:
        lam0 = 0.5 * (k2_lo[i, j] + k2_hi[i, j])

        def residual(z):
            K = assemble({**PARAMS, "c1": z[0], "c2": z[1]})[1]
            r = K - z[2] * M
            return np.array([r[0, 0], r[0, 1], r[1, 1]]) / (lam0 * np.linalg.norm(M))

        sol = least_squares(residual, [c1[j], c2[i], lam0], jac="3-point", method="lm",
                            x_scale=[c1[j] * dlx, c2[i] * dly, lam0], xtol=1e-15, ftol=1e-15)
        x, y, lam = sol.x
        if not (c1[0] <= x <= c1[-1] and c2[0] <= y <= c2[-1]):
            continue
        lo, hi = map_eigenvalues(x, y)
        gap = float(beat(lo, hi)[0] / np.sqrt(hi))
        if gap > DEGENERATE_GAP:
            continue
        if any(abs(math.log(x / f["x"])) < dlx and abs(math.log(y / f["y"])) < dly for f in found):
            continue
        found.append(dict(x=x, y=y, omega_rad_s=math.sqrt(0.5 * (lo + hi)), gap_relative=gap))
    return found


def beat_map():
    c1 = np.geomspace(1e2, 1e4, MAP_POINTS)
    c2 = np.geomspace(1e2, 1e4, MAP_POINTS)
    C1, C2 = np.meshgrid(c1, c2)  # row i = c2[i]
    k2_lo, k2_hi = map_eigenvalues(C1, C2)
    diff, tb, degenerate = beat(k2_lo, k2_hi)
    finite = np.isfinite(tb)

    def loc(flat):
        i, j = np.unravel_index(flat, tb.shape)
        return dict(x=c1[j], y=c2[i], row=int(i), column=int(j), value=tb[i, j])

    i_max_finite = np.flatnonzero(finite)[np.argmax(tb[finite])]
    axis = lambda name, v: dict(parameter=name, unit="N/m", spacing="log",  # noqa: E731
                                start=v[0], stop=v[-1], count=len(v), values=v)
    summary = dict(
        model="paper", quantity="beat-period", unit="s", path="closed-form-2dof",
        shape=list(tb.shape), x=axis("c1", c1), y=axis("c2", c2), parameters=PARAMS,
        min=tb[finite].min(), max=tb.max(), argmax=loc(np.argmax(tb)),
        max_finite=tb.flat[i_max_finite], argmax_finite=loc(i_max_finite),
        degenerate_cells=int(degenerate.sum()),
        coalescence=coalescence(c1, c2, diff / np.sqrt(k2_hi), k2_lo, k2_hi))
    return summary, dict(c1=c1, c2=c2, C1=C1, C2=C2, tb=tb)


# --------------------------------------------------------------------------
# The paper's printed numbers and claims
# --------------------------------------------------------------------------
def g(v, sig):
    """`v` with `sig` significant digits (like %g, trailing zeros trimmed)."""
    if v is None:
        return "—"
    if v == 0:
        return "0"
    if not math.isfinite(v):
        return "∞" if v > 0 else "-∞"
    s = f"{v:.{sig}g}"
    if "e" in s:
        mant, e = s.split("e")
        return f"{mant}e{int(e)}"
    return s


def sci(v, d):
    """Scientific notation with a short exponent: 9.53e-5."""
    mant, e = f"{v:.{d}e}".split("e")
    return f"{mant}e{int(e)}"


def paper_numbers(rep):
    M, K, P = rep["mass_matrix"], rep["stiffness_matrix"], rep["characteristic_polynomial"]
    m1, m2 = rep["modes"]
    flip = ("the paper prints Φ₁ = (−0.9765, −0.2154); a shape's sign is arbitrary and this "
            "script's first component is positive, so −Φ₁ is compared")
    rows = [
        ("a11 = m1 + 3/2·m3 (kg)", 14.0, M[0, 0], 0, ""),
        ("a12 = 3/4·m3 (kg)", 6.0, M[0, 1], 0, ""),
        ("a22 = m2 + 3/8·m3 (kg)", 6.0, M[1, 1], 0, ""),
        ("c11 = c1 + c3 (N/m)", 5000.0, K[0, 0], 0, ""),
        ("c12 = c3/2 (N/m)", 1500.0, K[0, 1], 0, ""),
        ("c22 = c2 + c3/4 (N/m)", 4750.0, K[1, 1], 0, ""),
        ("A (kg²)", 48.0, P["A"], 0, "the paper's formula A = a11·c22 − a12² is a typo; its "
         "value 48 is a11·a22 − a12² = det M"),
        ("B (kg·N/m)", 78500.0, P["B"], 0, ""),
        ("C (N²/m²)", 21_500_000.0, P["C"], 0, ""),
        ("k1² (rad²/s²)", 347.88895, m1["eigenvalue"], 5, ""),
        ("k2² (rad²/s²)", 1287.52772, m2["eigenvalue"], 5, ""),
        ("ω1 (rad/s)", 18.6518, m1["omega_rad_s"], 4, ""),
        ("ω2 (rad/s)", 35.8821, m2["omega_rad_s"], 4, ""),
        ("f1 (Hz)", 2.97, m1["frequency_hz"], 2, ""),
        ("f2 (Hz)", 5.71, m2["frequency_hz"], 2, ""),
        ("Φ1[1]", -0.9765, -m1["shape_unit"][0], 4, flip),
        ("Φ1[2]", -0.2154, -m1["shape_unit"][1], 4, flip),
        ("Φ2[1]", 0.4312, m2["shape_unit"][0], 4, "unit-length shape"),
        ("Φ2[2]", -0.9023, m2["shape_unit"][1], 4, "unit-length shape"),
        ("r1 = A2/A1 of mode 1", 0.2206, m1["amplitude_ratios"][1], 4, ""),
        ("r2 = A2/A1 of mode 2", -2.09, m2["amplitude_ratios"][1], 2, ""),
    ]
    # key "beatlab" kept so that both results.json files have the same layout
    return [dict(quantity=q, paper=p, beatlab=float(v), decimals=d,
                 match=bool(abs(v - p) <= 0.5 * 10.0**-d + 1e-9 * abs(p)), note=n)
            for q, p, v, d, n in rows]


def verdict(parts):
    return "holds" if all(parts) else "partly holds" if any(parts) else "does not hold"


def claims(S):
    """The paper's qualitative claims, each with evidence and a verdict."""
    out = []

    def claim(cid, source, text, v, evidence):
        out.append(dict(id=cid, claim=text, source=source, verdict=v, evidence=evidence))

    rep, mp, tb = S["modes"], S["map"], S["map_data"]["tb"]
    sweeps = {s["parameter"]: (s, pts) for s, pts in S["sweeps"]}
    modes = rep["modes"]
    f1, f2 = modes[0]["frequency_hz"], modes[1]["frequency_hz"]
    c3 = PARAMS["c3"]

    # 1. converging frequencies near c1 = c2
    diag = np.diag(tb)
    k = int(np.argmax(diag))
    co = mp["coalescence"]
    on_diag = lambda c: abs(math.log(c["y"] / c["x"])) <= math.log(1.1)  # noqa: E731
    pts = "; ".join(f"(c1, c2) = ({c['x']:.4f} N/m, {c['y']:.4f} N/m), c2/c1 = "
                    f"{c['y'] / c['x']:.4f}, ω = {c['omega_rad_s']:.4f} rad/s" for c in co) or "none"
    axes = (f"{mp['shape'][1]} × {mp['shape'][0]} log-spaced points, c1, c2 ∈ "
            f"[{g(mp['x']['start'], 6)}, {g(mp['x']['stop'], 6)}] N/m")
    claim("converging-frequencies", "Abstract",
          "When c1 and c2 are close in magnitude, the modal frequencies converge, leading to a long "
          "beat period and pronounced energy exchange between oscillators.",
          "holds" if co and all(on_diag(c) for c in co) else "does not hold",
          f"ω1 = ω2 (T_b = ∞) only where K = λM, i.e. c1 = c3/6 and c2 = c3/4 for the paper's "
          f"masses; in the map ({axes}) {len(co)} coalescence point(s) are found: {pts}. On the "
          f"diagonal c1 = c2 the beat period stays finite: its longest value in the map is "
          f"T_b = {diag[k]:.3f} s at c1 = c2 = {mp['x']['values'][k]:.1f} N/m. Verdict rule: "
          f"holds only if every coalescence point has |ln(c2/c1)| ≤ ln 1.1. Long beats come from "
          f"K ∝ M (here c2/c1 = 1.5 at c3 = {c3:.0f} N/m), not from c1 ≈ c2.")

    # 2. asymmetry along c1·c2 = const through the nominal point
    c1n, c2n = PARAMS["c1"], PARAMS["c2"]
    gm = math.sqrt(c1n * c2n)
    us = -2.0 + 0.05 * np.arange(81)
    tbs = np.array([Modes(*assemble({**PARAMS, "c1": gm * math.exp(u), "c2": gm * math.exp(-u)})).tb
                    for u in us])
    imax = int(np.argmax(tbs))
    umax = us[imax]
    mono = bool(np.all(np.diff(tbs[imax:]) <= 0) and np.all(np.diff(tbs[:imax + 1]) >= 0))
    claim("asymmetry-shortens-beat", "Abstract",
          "Greater stiffness asymmetry increases modal separation and shortens the beat cycle.",
          verdict([mono, abs(umax) <= 0.5 * math.log(1.1)]),
          f"Along c1·c2 = {c1n:.0f}·{c2n:.0f} N²/m² (through the paper's point), T_b falls "
          f"monotonically on both sides of its maximum ({'yes' if mono else 'no'}), from "
          f"{tbs[imax]:.3f} s to {tbs[0]:.3f} s at c1/c2 = e⁻⁴ and {tbs[-1]:.3f} s at c1/c2 = e⁴, "
          f"but the maximum is at c1/c2 = {math.exp(2 * umax):.2f} ({gm * math.exp(umax):.0f} N/m, "
          f"{gm * math.exp(-umax):.0f} N/m), not at c1 = c2 (T_b = {tbs[40]:.3f} s there). "
          f"Asymmetry measured from the K ∝ M ratio, not from c1 = c2, is what shortens the beat. "
          f"Verdict rule: holds if T_b is monotonic on both sides and peaks within 10 % of c1 = c2.")

    # 3. ω vs c3
    sw, spts = sweeps["c3"]
    v = sw["values"]
    w1 = np.array([p.omega[0] for p in spts])
    w2 = np.array([p.omega[1] for p in spts])
    r1 = np.array([p.ratio[1, 0] for p in spts])
    r2 = np.array([p.ratio[1, 1] for p in spts])
    n, tenth = len(v) - 1, len(v) // 10

    def slope(w, upper):
        a, b = (n - tenth, n) if upper else (0, tenth)
        return math.log(w[b] / w[a]) / math.log(v[b] / v[a])

    s1l, s1h, s2l, s2h = slope(w1, False), slope(w1, True), slope(w2, False), slope(w2, True)
    gradual1 = s1h < 0.1 and w1[n] / w1[0] < 10
    veer = (f"the modes veer around c3 = {sw['veering'][0]['min_gap_value']:.0f} N/m (minimum gap "
            f"{sw['veering'][0]['min_gap_rad_s']:.3f} rad/s), where their shapes exchange"
            if sw["veering"] else "no veering was detected")
    claim("frequencies-vs-coupling", "Sec. 3, Fig. 2(2)",
          "The lower mode ω1 increases gradually with c3, representing the global (in-phase) motion "
          "of the system, while the higher mode ω2 rises sharply due to localized deformation of the "
          "coupling spring.",
          "holds" if gradual1 and s2l > 0.25 and s2h > 0.25
          else "partly holds" if gradual1 or s2h > 0.4 else "does not hold",
          f"Over c3 ∈ [{v[0]:.0f}, {v[n]:.0f}] N/m: ω1 rises from {w1[0]:.3f} to {w1[n]:.3f} rad/s "
          f"and saturates (slope d ln ω/d ln c3 = {s1l:.3f} at the low end, {s1h:.3f} at the high "
          f"end); ω2 stays nearly flat ({w2[0]:.3f} → {w2[n // 2]:.3f} rad/s at c3 = "
          f"{v[n // 2]:.0f} N/m; slope {s2l:.4f}) and only then rises as √c3 (slope {s2h:.3f}) to "
          f"{w2[n]:.1f} rad/s; {veer}. So at small c3 it is ω1 that grows while ω2 is flat; ω2 "
          f"rises sharply only beyond the veering. Verdict rule: holds if ω1 saturates (slope < 0.1) "
          f"and ω2 rises with slope > 0.25 at both ends.")

    # 4–5. amplitude ratios at the ends of the c3 sweep
    claim("ratios-weak-coupling", "Sec. 3, Fig. 2(3)",
          "At weak coupling, the amplitude ratio r1 is small, and r2 is large and negative "
          "signifying that the masses move almost independently.",
          verdict([abs(r1[0]) < 0.5, r2[0] < -1.5]),
          f"At the weakest coupling of the sweep, c3 = {v[0]:.0f} N/m: r1 = {r1[0]:.4f}, r2 = "
          f"{r2[0]:.4f}. Verdict rule: |r1| < 0.5 and r2 < −1.5. (The masses are still inertially "
          f"coupled through m3, a12 = 3/4·m3, so they do not move independently even at c3 → 0.)")
    claim("ratios-strong-coupling", "Sec. 3, Fig. 2(3)",
          "With increasing coupling stiffness, the system transitions to a regime where r1 ≈ +1 and "
          "r2 ≈ −1, indicating fully in-phase and counter-phase oscillations.",
          verdict([abs(r1[n] - 1) <= 0.1, abs(r2[n] + 1) <= 0.1]),
          f"At the strongest coupling of the sweep, c3 = {v[n]:.0f} N/m: r1 = {r1[n]:.4f}, r2 = "
          f"{r2[n]:.4f}. As c3 → ∞ the spring c3 enforces x1 + x2/2 = 0, so the low mode tends to "
          f"r1 = −2 and the high mode to the shape M⁻¹(1, ½)ᵀ, r2 = +1/3 (for the paper's masses) — "
          f"the opposite signs of the claim. Verdict rule: |r1 − 1| ≤ 0.1 and |r2 + 1| ≤ 0.1.")

    # 6. closely spaced frequencies
    spread = (f2 - f1) / (0.5 * (f1 + f2))
    claim("closely-spaced-beat", "Sec. 3, Fig. 2(1)",
          "Both masses perform periodic oscillations that are not purely harmonic but consist of two "
          "closely spaced frequencies. The presence of a beat phenomenon-amplitude modulation over "
          "time-is the direct consequence of mode superposition.",
          "holds" if spread < 0.2 else "partly holds",
          f"f1 = {f1:.4f} Hz and f2 = {f2:.4f} Hz: f2/f1 = {f2 / f1:.3f}, relative spacing "
          f"(f2 − f1)/f̄ = {spread:.3f}. T_b = 2π/(ω2 − ω1) = {rep['beat_period_s']:.4f} s is about "
          f"one period of the slower mode ({1 / f1:.4f} s): the envelope changes as fast as the "
          f"oscillation itself, so there is no beat in the usual sense of a slow modulation. The "
          f"response is a superposition of two frequencies (not purely harmonic), but they are not "
          f"closely spaced. Verdict rule: closely spaced means (f2 − f1)/f̄ < 0.2.")

    # 7. energy
    sim, integ = S["simulation"], S["integrators"]
    ex = sim["energy"]["max_relative_drift"]
    runs = ", ".join(f"{r['method']} {sci(r['energy']['max_relative_drift'], 2)}" for r in integ)
    claim("energy-conservation", "Sec. 3, Fig. 2(6)",
          "The kinetic energy T(t) and potential energy U(t) oscillate in antiphase, and their sum "
          "E(t) remains constant over time.",
          "holds" if ex <= 1e-12 and all(r["energy"]["max_relative_drift"] <= 1e-3 for r in integ)
          else "does not hold",
          f"max |E − E0|/E0 over {sim['samples']} samples: exact {sci(ex, 2)}; {runs}. T and U "
          f"oscillate in antiphase and E is constant to rounding for the exact solution. Verdict "
          f"rule: exact drift ≤ 1e-12 and every integrator ≤ 1e-3 (Verlet's bounded O((ωΔt)²) "
          f"error; Newmark conserves E; RK45's drift is its tolerance).")

    # 8. spectral peaks
    peaks = sim["spectrum_peaks"]
    ok, parts = True, []
    for q in COORDS:
        found = []
        for i, md in enumerate(modes):
            p = next((p for p in peaks if p["coordinate"] == q and p["mode"] == i + 1), None)
            if p is not None and p["relative_error"] < 0.01:
                found.append(f"{p['frequency_hz']:.6f} Hz (f{i + 1} = {md['frequency_hz']:.6f} Hz, "
                             f"error {sci(p['relative_error'], 1)})")
            else:
                ok = False
                found.append(f"no peak near f{i + 1}")
        parts.append(f"{q}: {', '.join(found)}")
    claim("fft-peaks", "Sec. 3, Fig. 2(7)",
          "The frequency-domain spectra validate the analytical results by revealing two distinct "
          "peaks corresponding to the theoretical natural frequencies f1 = 2.97 Hz and f2 = 5.71 Hz.",
          "holds" if ok else "does not hold",
          f"Hann-windowed FFT of the {g(sim['duration_s'], 6)} s record, peaks refined below the "
          f"bin width ({sim['spectrum_resolution_hz']:.4f} Hz): {'; '.join(parts)}. Verdict rule: "
          f"every coordinate has a peak within 1 % of each f_i.")

    # 9. peak dominance
    def pamp(q, mode):
        return next((p["amplitude"] for p in peaks if p["coordinate"] == q and p["mode"] == mode), 0.0)

    a11, a12, a21, a22 = pamp("x1", 1), pamp("x1", 2), pamp("x2", 1), pamp("x2", 2)
    claim("peak-dominance", "Sec. 3, Fig. 2(7)",
          "The amplitude distribution confirms that the lower mode dominates the first coordinate, "
          "while the higher mode governs the second.",
          verdict([a11 > 1.1 * a12, a22 > 1.1 * a21]),
          f"From x0 = ({g(X0[0], 6)}, {g(X0[1], 6)}) m: x1's spectrum has amplitude {sci(a11, 4)} m "
          f"at f1 and {sci(a12, 4)} m at f2 (ratio {a11 / a12:.2f}); x2's has {sci(a21, 4)} m at f1 "
          f"and {sci(a22, 4)} m at f2 (ratio f2/f1 {a22 / a21:.4f}). The lower mode dominates x1, but in x2 "
          f"the two modes are equally strong — forced by x2(0) = 0, which makes the two modal "
          f"contributions to x2 equal and opposite. Verdict rule: a mode dominates when its peak "
          f"is > 1.1× the other.")

    # 10. frequency errors
    plain = max(p["bin_relative_error"] for p in peaks)
    refined = max(p["relative_error"] for p in peaks)
    claim("frequency-errors", "Sec. 3, Fig. 2(8)",
          "A quantitative comparison of analytical and numerical results indicates relative errors "
          "below 2 %, which are acceptable within engineering standards. This small discrepancy may "
          "arise from finite discretization or numerical rounding.",
          "holds" if plain < 0.02 else "does not hold",
          f"Largest relative error of the FFT peak frequency against f_i: {100 * plain:.3f} % for "
          f"the plain FFT bin of the {g(sim['duration_s'], 6)} s record (resolution "
          f"{sim['spectrum_resolution_hz']:.4f} Hz: the error is the bin width, i.e. the record "
          f"length), {sci(refined, 1)} after sub-bin refinement. Verdict rule: plain-FFT error < 2 %.")

    # 11. phase lead of a over v
    leads = [d for r in [sim] + S["pure_modes"] for d in r["phase_lead_acc_vs_vel_deg"] if d is not None]
    worst = max(abs(d - 90) for d in leads)
    two = all(any(p["mode"] == i + 1 and p["coordinate"] == "x1" for p in peaks) for i in range(2))
    claim("acceleration-leads-velocity", "Sec. 3, Fig. 2(10)",
          "The velocity-acceleration relationships demonstrate that acceleration leads velocity by "
          "approximately 90°, confirming purely harmonic motion.",
          verdict([worst < 1.0, not two]),
          f"Measured phase of a(t) relative to v(t) at the dominant spectral peak, for the default "
          f"run and for each pure mode: {', '.join(f'{d:.4f}°' for d in leads)} (largest deviation "
          f"from 90°: {worst:.4f}°). The 90° lead holds for every harmonic component, so it does not "
          f"confirm purely harmonic motion: the default response has {'two' if two else 'one'} "
          f"spectral components. Verdict rule: within 1° of 90°, and a single component for "
          f"\"purely harmonic\".")

    # 12. mode shapes
    q1, q2 = modes[0]["amplitude_ratios"][1], modes[1]["amplitude_ratios"][1]
    claim("mode-shapes", "Sec. 3, Fig. 2(9)",
          "In the first mode, both masses move together in the same direction (in-phase), whereas in "
          "the second mode they move oppositely (out-of-phase).",
          verdict([q1 > 0, q2 < 0]),
          f"r1 = {q1:.4f} > 0 (x1 and x2 in phase), r2 = {q2:.4f} < 0 (in antiphase). Verdict rule: "
          f"r1 > 0 and r2 < 0.")

    # 13. acceleration amplitudes
    acc = S["trajectory"]["a"]
    am1, am2 = np.abs(acc[:, 0]).max(), np.abs(acc[:, 1]).max()
    claim("acceleration-amplitudes", "Sec. 3, Fig. 2(10)",
          "The higher acceleration amplitudes of the second mass highlight the influence of the "
          "high-frequency mode.",
          "holds" if am2 > am1 else "does not hold",
          f"From x0 = ({g(X0[0], 6)}, {g(X0[1], 6)}) m: max |a1| = {am1:.4f} m/s², max |a2| = "
          f"{am2:.4f} m/s². Verdict rule: max |a2| > max |a1|.")

    # 14. the radius R
    rsw, rpts = sweeps["R"]
    wr = np.array([p.omega for p in rpts])
    d1, d2 = (wr.max(axis=0) - wr.min(axis=0)) / wr.max(axis=0)
    masses = "; ".join(
        f"ω1 changes by a factor {pts_[0].omega[0] / pts_[-1].omega[0]:.2f} over {name} ∈ "
        f"[{g(s_['values'][0], 6)}, {g(s_['values'][-1], 6)}] kg"
        for name in ("m1", "m2", "m3") for s_, pts_ in [sweeps[name]])
    claim("geometric-parameter-r", "Sec. 3",
          "Parametric studies were carried out to observe the effect of variations in coupling "
          "stiffness c3, mass distribution m_i, and geometric parameter R on system performance.",
          "holds" if max(d1, d2) > 1e-9 else "partly holds",
          f"Over R ∈ [{g(rsw['values'][0], 6)}, {g(rsw['values'][-1], 6)}] m the relative spread "
          f"of ω1 is {sci(d1, 1)} and of ω2 {sci(d2, 1)}: R has no influence. The rolling body's "
          f"rotational energy ½(m3R²/2)((ẋ1 + ẋ2/2)/R)² = ¼m3(ẋ1 + ẋ2/2)² does not contain R. The "
          f"masses do matter: {masses}. Verdict rule: holds if c3, every m_i and R each change ω by "
          f"more than 1e-9 relative; partly holds if R does not.")
    return out


# --------------------------------------------------------------------------
# 6. Figures
# --------------------------------------------------------------------------
PANEL_NAMES = ["displacement", "frequencies", "ratios", "phase-portrait", "orbit", "energy",
               "spectrum", "frequency-errors", "mode-shapes", "velocity-acceleration"]


def vline(ax, x, label, y=0.98):
    ax.axvline(x, ls="--", color="0.25", lw=1.2)
    ax.text(x, y, " " + label, transform=ax.get_xaxis_transform(), va="top", ha="left",
            fontsize=8)


def finish(ax, title, xlabel, ylabel, legend=True, grid_alpha=1.0):
    ax.set_title(title, fontweight="bold")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, which="major", color="0.85", alpha=grid_alpha)
    ax.grid(True, which="minor", color="0.93", lw=0.5, alpha=grid_alpha)
    if legend:
        ax.legend(fontsize=8, loc="best")


def time_window(S):
    """First max(2 s, 4·T_b) of the record, at most 4000 points."""
    t = S["trajectory"]["t"]
    tb = S["modes"]["beat_period_s"] or 0.0
    last = min(int(round(min(max(4 * tb, 2.0), t[-1]) / DT)), len(t) - 1)
    return slice(0, last + 1, max(last // 4000, 1))


def panel_displacement(ax, S):
    tr, sl = S["trajectory"], time_window(S)
    t = tr["t"][sl]
    m = S["modal"]
    amps, phases = S["simulation"]["modal"]["amplitudes"], S["simulation"]["modal"]["phases_rad"]
    for j, q in enumerate(COORDS):
        ax.plot(t, tr["x"][sl, j], lw=1, color=f"C{j}", label=q)
    for j, q in enumerate(COORDS):
        a, b = amps[0] * m.unit[j, 0], amps[1] * m.unit[j, 1]
        env = np.sqrt(np.maximum(a * a + b * b + 2 * a * b * np.cos(
            (m.omega[1] - m.omega[0]) * t + phases[1] - phases[0]), 0))
        ax.plot(t, env, "--", lw=2, color=f"C{j + 2}", label=f"envelope of {q}")
        ax.plot(t, -env, "--", lw=2, color=f"C{j + 2}")
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 2))
    tb = S["modes"]["beat_period_s"]
    if tb is not None and tb < t[-1]:
        vline(ax, tb, f"T_b = {tb:.3f} s")
    finish(ax, "(1) Displacement and beat envelope", "time t (s)", "displacement (m)")


def panel_frequencies(ax, S):
    sw, pts = S["sweeps"][0]
    w = np.array([p.omega for p in pts])
    for i in range(2):
        ax.plot(sw["values"], w[:, i], lw=2, label=f"ω{i + 1}")
    ax.set_xscale("log")
    vline(ax, PARAMS["c3"], f"model c3 = {g(PARAMS['c3'], 6)} N/m")
    for v in sw["veering"]:
        vline(ax, v["min_gap_value"], f"veering at {g(v['min_gap_value'], 3)}", y=0.9)
    finish(ax, "(2) Natural frequencies vs c3", "c3 (N/m)", "ω (rad/s)")


def break_at_poles(x, r):
    """NaN between samples where the ratio jumps through ±∞."""
    jump = np.flatnonzero((r[:-1] * r[1:] < 0) & (np.abs(r[:-1]) > 1) & (np.abs(r[1:]) > 1))
    return np.insert(x, jump + 1, 0.5 * (x[jump] + x[jump + 1])), np.insert(r, jump + 1, np.nan)


def panel_ratios(ax, S):
    sw, pts = S["sweeps"][0]
    x = sw["values"]
    r = np.array([p.ratio[1] for p in pts])
    bound = max(1.0, np.abs(r[[0, -1]]).max())
    for i in range(2):
        ax.plot(*break_at_poles(x, r[:, i]), lw=2, label=f"r{i + 1}")
    for y, lab in [(1, "+1"), (-1, "−1")]:
        ax.plot(x[[0, -1]], [y, y], "--", color="0.45", label=f"r = {lab} (the paper's limit)")
    ax.set_ylim(-2 * bound, 2 * bound)
    ax.set_xscale("log")
    vline(ax, PARAMS["c3"], f"model c3 = {g(PARAMS['c3'], 6)} N/m")
    finish(ax, "(3) Mode amplitude ratios vs c3", "c3 (N/m)", "r = x2/x1")


def panel_phase_portrait(ax, S):
    tr, sl = S["trajectory"], time_window(S)
    for j, q in enumerate(COORDS):
        ax.plot(tr["x"][sl, j], tr["v"][sl, j], lw=1, label=q)
    ax.ticklabel_format(axis="x", style="sci", scilimits=(-2, 2))
    finish(ax, "(4) Phase portraits", "displacement x (m)", "velocity v (m/s)")


def panel_orbit(ax, S):
    tr, sl = S["trajectory"], time_window(S)
    ax.plot(tr["x"][sl, 0], tr["x"][sl, 1], lw=1, color="C1", label="x2 vs x1")
    ax.set_aspect("equal", adjustable="datalim")
    ax.ticklabel_format(style="sci", scilimits=(-2, 2))
    finish(ax, "(5) Coupled motion trajectory", "x1 (m)", "x2 (m)")


def panel_energy(ax, S):
    tr = S["trajectory"]
    last = min(int(round(min(2.0, tr["t"][-1]) / DT)), len(tr["t"]) - 1)
    sl = slice(0, last + 1, max(last // 4000, 1))
    t = tr["t"][sl]
    ax.plot(t, tr["T"][sl], lw=1, label="kinetic T")
    ax.plot(t, tr["U"][sl], lw=1, label="potential U")
    drift = S["simulation"]["energy"]["max_relative_drift"]
    ax.plot(t, tr["T"][sl] + tr["U"][sl], lw=2, color="C3", label=f"total E (drift {drift:.1e})")
    finish(ax, "(6) Kinetic, potential and total energy", "time t (s)", "energy (J)")


def panel_spectrum(ax, S):
    tr, m = S["trajectory"], S["modal"]
    f_hi = 2 * m.freq.max()
    for j, q in enumerate(COORDS):
        amp = tr["spectra"][j]
        keep = (tr["f"] <= f_hi) & (amp > 0)
        ax.semilogy(tr["f"][keep], amp[keep], lw=1, label=q)
    for i, f in enumerate(m.freq):
        vline(ax, f, f"f{i + 1} = {f:.3f} Hz")
    sim = S["simulation"]
    finish(ax, f"(7) FFT amplitude spectra ({sim['window']} window, "
               f"Δf = {sim['spectrum_resolution_hz']:.3f} Hz)", "frequency f (Hz)", "amplitude (m)")


def panel_frequency_errors(ax, S):
    peaks = S["simulation"]["spectrum_peaks"]
    errs = [max(p[k], 1e-17) for p in peaks for k in ("relative_error", "bin_relative_error")]
    bottom = 10 ** math.floor(math.log10(min(errs)) - 0.5)
    for j, q in enumerate(COORDS):
        pk = [p for p in peaks if p["coordinate"] == q]
        xs = np.array([p["mode"] for p in pk]) + (j - 0.5) * 0.08
        plain = [max(p["bin_relative_error"], 1e-17) for p in pk]
        ref = [max(p["relative_error"], 1e-17) for p in pk]
        ax.vlines(xs, bottom, plain, color=f"C{j}", lw=2)
        ax.plot(xs, plain, "o", color=f"C{j}", label=f"{q}: plain FFT bin")
        ax.plot(xs, ref, "^D"[j], color=f"C{j + 2}", label=f"{q}: refined peak")
    ax.plot([0.5, 2.5], [0.02, 0.02], "--", color="0.45", label="2 % (the paper's bound)")
    ax.set_yscale("log")
    ax.set_ylim(bottom, 1.0)
    ax.set_xlim(0.5, 2.5)
    ax.set_xticks([1, 2], ["mode 1", "mode 2"])
    finish(ax, "(8) Frequency errors: FFT vs analytic", "mode", "relative error |f − f_i|/f_i")


def panel_mode_shapes(ax, S):
    m = S["modal"]
    for i in range(2):
        ax.plot([1, 2], m.unit[:, i], "-o", lw=2, label=f"mode {i + 1} ({m.freq[i]:.3f} Hz)")
    ax.axhline(0, ls="--", color="0.45")
    ax.set_xlim(0.8, 2.2)
    ax.set_xticks([1, 2], COORDS)
    finish(ax, "(9) Normalised mode shapes", "coordinate", "unit-length shape φ (1)")


def panel_velocity_acceleration(ax, S):
    tr, sl = S["trajectory"], time_window(S)
    leads = S["simulation"]["phase_lead_acc_vs_vel_deg"]
    for j, q in enumerate(COORDS):
        lab = q if leads[j] is None else f"{q} (a leads v by {leads[j]:.2f}°)"
        ax.plot(tr["v"][sl, j], tr["a"][sl, j], lw=1, label=lab)
    finish(ax, "(10) Velocity vs acceleration", "velocity v (m/s)", "acceleration a (m/s²)")


PANELS = [panel_displacement, panel_frequencies, panel_ratios, panel_phase_portrait, panel_orbit,
          panel_energy, panel_spectrum, panel_frequency_errors, panel_mode_shapes,
          panel_velocity_acceleration]


def log_levels(lo, hi):
    """1-2-5 levels within [lo, hi]."""
    out = [m * 10.0**k for k in range(math.floor(math.log10(lo)) - 1, math.ceil(math.log10(hi)) + 2)
           for m in (1, 2, 5)]
    return [v for v in out if lo * (1 - 1e-9) <= v <= hi * (1 + 1e-9)]


def figure_map(S):
    md, mp = S["map_data"], S["map"]
    tb = np.ma.masked_invalid(md["tb"])
    lo, hi = tb.min(), tb.max()
    fig, ax = plt.subplots(figsize=(7.6, 5.2), dpi=100, layout="constrained")
    cf = ax.contourf(md["C1"], md["C2"], tb, levels=np.geomspace(lo, hi, 49),
                     norm=LogNorm(lo, hi), cmap="viridis")
    fig.colorbar(cf, ax=ax, label="T_b (s)", ticks=log_levels(lo, hi))
    cl = ax.contour(md["C1"], md["C2"], tb, levels=log_levels(lo, hi), colors="k", linewidths=0.8)
    ax.clabel(cl, fmt="%g", fontsize=8)
    ax.plot(PARAMS["c1"], PARAMS["c2"], "o", ms=8, mfc="white", mec="k",
            label=f"model ({PARAMS['c1']:.0f}, {PARAMS['c2']:.0f})")
    for c in mp["coalescence"]:
        ax.plot(c["x"], c["y"], "X", ms=10, mfc="red", mec="k",
                label=f"ω1 = ω2 ({c['x']:.0f}, {c['y']:.0f})")
    ax.set_xscale("log")
    ax.set_yscale("log")
    finish(ax, "Beat period T_b(c1, c2), model paper", "c1 (N/m)", "c2 (N/m)", grid_alpha=0.25)
    ax.legend(fontsize=8, loc="upper left")
    return fig


def figure_parameter_sweeps(S):
    fig, axs = plt.subplots(2, 2, figsize=(12.4, 8.96), dpi=100, layout="constrained")
    for ax, (sw, pts) in zip(axs.flat, S["sweeps"][1:]):
        w = np.array([p.omega for p in pts])
        for i in range(2):
            ax.plot(sw["values"], w[:, i], lw=2, label=f"ω{i + 1}")
        ax.set_xscale("log")
        name = sw["parameter"]
        vline(ax, PARAMS[name], f"model {name} = {g(PARAMS[name], 6)} {sw['unit']}")
        finish(ax, f"Natural frequencies vs {name}", f"{name} ({sw['unit']})", "ω (rad/s)")
    fig.suptitle("Natural frequencies vs mass and radius", fontweight="bold", fontsize=14)
    return fig


def save(fig, out, stem, images):
    """PNG (kept for the HTML report) and SVG."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    images[f"{stem}.png"] = buf.getvalue()
    with open(os.path.join(out, f"{stem}.png"), "wb") as f:
        f.write(buf.getvalue())
    fig.savefig(os.path.join(out, f"{stem}.svg"), format="svg")
    plt.close(fig)


def figures(S, out):
    images = {}
    fig, axs = plt.subplots(5, 2, figsize=(12.4, 21.86), dpi=100, layout="constrained")
    for ax, draw in zip(axs.flat, PANELS):
        draw(ax, S)
    fig.suptitle(f"Fig. 2 recomputed with numpy/scipy/matplotlib: the paper's system "
                 f"(T_b = {g(S['modes']['beat_period_s'], 5)} s)", fontweight="bold", fontsize=14)
    save(fig, out, "figure", images)
    for k, (draw, name) in enumerate(zip(PANELS, PANEL_NAMES)):
        fig, ax = plt.subplots(figsize=(7.6, 5.2), dpi=100, layout="constrained")
        draw(ax, S)
        save(fig, out, f"panels/panel-{k + 1:02d}-{name}", images)
    save(figure_map(S), out, "beat_period_map", images)
    save(figure_parameter_sweeps(S), out, "parameter_sweeps", images)
    return images


# --------------------------------------------------------------------------
# 7. Data files, results.json, report.md, report.html
# --------------------------------------------------------------------------
def write_data(S, out):
    tr = S["trajectory"]
    data = np.column_stack([tr["t"], tr["x"], tr["v"], tr["a"], tr["T"], tr["U"], tr["T"] + tr["U"]])
    np.savetxt(os.path.join(out, "data/response.csv"), data, delimiter=",", fmt="%.17g",
               header="t,x1,x2,v1,v2,a1,a2,T,U,E", comments="")
    np.savetxt(os.path.join(out, "data/spectrum.csv"), np.column_stack([tr["f"], *tr["spectra"]]),
               delimiter=",", fmt="%.17g", header="f,x1,x2", comments="")
    for sw, pts in S["sweeps"]:
        with open(os.path.join(out, f"data/sweep_{sw['parameter']}.csv"), "w") as f:
            f.write(f"{sw['parameter']},omega1_rad_s,omega2_rad_s,frequency1_hz,frequency2_hz,"
                    "beat_period_s,degenerate\n")
            for v, p in zip(sw["values"], pts):
                cols = [v, *p.omega, *p.freq]
                f.write(",".join(repr(float(c)) for c in cols)
                        + f",{'' if p.degenerate else repr(float(p.tb))},{str(p.degenerate).lower()}\n")
    md = S["map_data"]
    np.save(os.path.join(out, "data/map.npy"), md["tb"])
    np.savetxt(os.path.join(out, "data/map.csv"),
               np.column_stack([md["C1"].ravel(), md["C2"].ravel(), md["tb"].ravel()]),
               delimiter=",", fmt="%.17g", header="c1,c2,beat_period_s", comments="")


def plain(o):
    """numpy → JSON types; non-finite numbers → null."""
    if isinstance(o, dict):
        return {k: plain(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [plain(v) for v in o]
    if isinstance(o, np.ndarray):
        return plain(o.tolist())
    if isinstance(o, (bool, np.bool_)):
        return bool(o)
    if isinstance(o, (int, np.integer)):
        return int(o)
    if isinstance(o, (float, np.floating)):
        return float(o) if math.isfinite(o) else None
    return o


def report_blocks(S):
    rep, mp = S["modes"], S["map"]
    m1, m2 = rep["modes"]
    nums, cls = S["paper_numbers"], S["claims"]
    count = lambda v: sum(c["verdict"] == v for c in cls)  # noqa: E731
    co = mp["coalescence"]
    b = [("h", 1, "The beat-period study of Zhauyt, Bauyrzhan & Tursynkali, reproduced with "
                  "numpy/scipy/matplotlib"),
         ("p", "Paper: “Influence of stiffness parameters on the beat period of a coupled two degree "
               "of freedom oscillatory system”. System: masses m1, m2 and a rolling rigid body m3 "
               "(radius R, inertia m3R²/2) coupled by springs c1, c2, c3; parameters "
               + ", ".join(f"{k} = {g(v, 6)} {UNITS[k]}" for k, v in PARAMS.items())
               + ". Every number below was computed by `bench/python/paper_matplotlib.py` (numpy "
               f"{np.__version__}, scipy {scipy.__version__}, matplotlib {matplotlib.__version__})."),
         ("h", 2, "Summary"),
         ("ul", [f"**{sum(n['match'] for n in nums)} of {len(nums)}** printed numbers (a_ij, c_ij, "
                 f"A, B, C, k², ω, f, Φ, r) match at the paper's printed precision.",
                 f"Natural frequencies: ω1 = {g(m1['omega_rad_s'], 9)} rad/s (f1 = "
                 f"{g(m1['frequency_hz'], 6)} Hz), ω2 = {g(m2['omega_rad_s'], 9)} rad/s (f2 = "
                 f"{g(m2['frequency_hz'], 6)} Hz); beat period T_b = 2π/(ω2 − ω1) = "
                 f"{g(rep['beat_period_s'], 6)} s.",
                 f"Of {len(cls)} qualitative claims, {count('holds')} hold, {count('partly holds')} "
                 f"partly hold and {count('does not hold')} do not hold.",
                 (f"The beat period is infinite only where K ∝ M: at (c1, c2) = ({g(co[0]['x'], 6)}, "
                  f"{g(co[0]['y'], 6)}) N/m for c3 = {g(PARAMS['c3'], 6)} N/m, where c2/c1 = "
                  f"{g(co[0]['y'] / co[0]['x'], 4)} — not on the diagonal c1 = c2 as the paper states."
                  if co else "No point with ω1 = ω2 lies inside the mapped domain.")]),
         ("img", "figure.png", "Fig. 2 recomputed: the ten panels of the paper's figure for the "
                               "paper's system (x0 = (0.01, 0) m, v0 = 0, exact modal "
                               "superposition, 10 s at 1 ms)."),
         ("h", 2, "The paper's numbers"),
         ("p", "A value matches when the computed value rounds to the printed one at the printed "
               "number of decimals."),
         ("table", ["quantity", "paper", "computed", "match", "note"],
          [[n["quantity"], f"{n['paper']:.{n['decimals']}f}", g(n["beatlab"], 12),
            "yes" if n["match"] else "no", n["note"]] for n in nums]),
         ("h", 2, "The paper's claims"),
         ("p", "Each claim is quoted from the paper and treated as a hypothesis; the verdict follows "
               "from the computed evidence by the stated rule."),
         ("table", ["claim (quoted)", "where", "verdict", "evidence"],
          [[f"“{c['claim']}”", c["source"], c["verdict"], c["evidence"]] for c in cls]),
         ("h", 2, "Beat period over (c1, c2)"),
         ("img", "beat_period_map.png",
          f"T_b(c1, c2) for c3 = {g(PARAMS['c3'], 6)} N/m on a {mp['shape'][1]} × {mp['shape'][0]} "
          f"log grid; contour lines on a log scale; the markers show the paper's (c1, c2) and the "
          f"coalescence point(s)."),
         ("ul", [f"Shortest T_b in the map: {g(mp['min'], 6)} s; longest finite: "
                 f"{g(mp['max_finite'], 6)} s at (c1, c2) = ({g(mp['argmax_finite']['x'], 6)}, "
                 f"{g(mp['argmax_finite']['y'], 6)}) N/m.",
                 f"Cells with ω1 = ω2 on the grid: {mp['degenerate_cells']}."]
          + [f"Coalescence ω1 = ω2 = {g(c['omega_rad_s'], 9)} rad/s at (c1, c2) = ({g(c['x'], 10)}, "
             f"{g(c['y'], 10)}) N/m, located by least squares on K = λM (relative gap there "
             f"{sci(c['gap_relative'], 1)})." for c in co]),
         ("h", 2, "Frequencies against the masses and R"),
         ("img", "parameter_sweeps.png", "ω1, ω2 against m1, m2, m3 and R (log axes; the dashed "
                                         "line is the paper's value)."),
         ("h", 2, "Time integration against the exact solution"),
         ("table", ["method", "max error vs exact", "energy drift", "steps", "evaluations"],
          [[r["method"], sci(r["max_error_vs_exact"], 2), sci(r["energy"]["max_relative_drift"], 2),
            str(r["stats"]["steps"]), str(r["stats"]["evaluations"])]
           for r in [S["simulation"]] + S["integrators"]]),
         ("h", 2, "The ten panels, one by one")]
    for k, name in enumerate(PANEL_NAMES):
        b.append(("img", f"panels/panel-{k + 1:02d}-{name}.png",
                  f"Panel {k + 1:02d}-{name}: {name.replace('-', ' ')}."))
    b += [("h", 2, "Files"),
          ("ul", ["`results.json` — every number of this report (`paper_numbers`, `claims`, `modes`, "
                  "`simulation`, `integrators`, `pure_modes`, `sweeps`, `map`).",
                  "`figure.png`, `figure.svg` — the ten panels; `panels/` — each panel alone.",
                  "`beat_period_map.png`/`.svg`, `parameter_sweeps.png`/`.svg`.",
                  "`data/response.csv`, `data/spectrum.csv`, `data/sweep_<param>.csv`, "
                  "`data/map.npy` (float64, shape (ny, nx), row i = c2[i]), `data/map.csv`."])]
    return b


def render_markdown(blocks):
    out = []
    for blk in blocks:
        kind = blk[0]
        if kind == "h":
            out.append("#" * blk[1] + " " + blk[2])
        elif kind == "p":
            out.append(blk[1])
        elif kind == "ul":
            out.append("\n".join(f"- {i}" for i in blk[1]))
        elif kind == "img":
            out.append(f"![{blk[2]}]({blk[1]})\n\n*{blk[2]}*")
        elif kind == "table":
            cell = lambda c: c.replace("|", "\\|")  # noqa: E731
            rows = [blk[1], ["---"] * len(blk[1])] + blk[2]
            out.append("\n".join("| " + " | ".join(cell(c) for c in r) + " |" for r in rows))
    return "\n\n".join(out) + "\n"


def inline_html(text):
    parts = html.escape(text).split("`")
    out = []
    for i, part in enumerate(parts):
        if i % 2:
            out.append(f"<code>{part}</code>")
        else:
            segs = part.split("**")
            out.append("".join(s if k % 2 == 0 else f"<strong>{s}</strong>" for k, s in enumerate(segs)))
    return "".join(out)


CSS = """body{margin:0;background:#fafafa;color:#1d1d1f;font:16px/1.55 'DejaVu Sans',Helvetica,Arial,sans-serif}
main{max-width:1180px;margin:0 auto;padding:24px 28px 64px;background:#fff}
h2{border-bottom:1px solid #ddd;padding-bottom:.2em;margin-top:1.8em}
figure{margin:1.2em 0;text-align:center}figure img{max-width:100%;height:auto;border:1px solid #e3e3e3}
figcaption{font-size:.92em;color:#555}table{border-collapse:collapse;width:100%;font-size:.92em}
th,td{border:1px solid #ddd;padding:6px 9px;text-align:left;vertical-align:top}th{background:#f2f4f7}
td.ok{background:#e6f4ea}td.partly{background:#fff4dc}td.bad{background:#fde8e7}
code{background:#f2f2f4;padding:1px 4px}"""


def render_html(blocks, images):
    cls = {"holds": "ok", "yes": "ok", "partly holds": "partly", "does not hold": "bad", "no": "bad"}
    s = ["<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<title>The beat-period study (numpy/scipy/matplotlib)</title>\n"
         f"<style>{CSS}</style>\n</head>\n<body>\n<main>"]
    for blk in blocks:
        kind = blk[0]
        if kind == "h":
            s.append(f"<h{blk[1]}>{inline_html(blk[2])}</h{blk[1]}>")
        elif kind == "p":
            s.append(f"<p>{inline_html(blk[1])}</p>")
        elif kind == "ul":
            s.append("<ul>\n" + "\n".join(f"<li>{inline_html(i)}</li>" for i in blk[1]) + "\n</ul>")
        elif kind == "img":
            src = "data:image/png;base64," + base64.b64encode(images[blk[1]]).decode()
            s.append(f"<figure><img src=\"{src}\" alt=\"{html.escape(blk[2])}\">"
                     f"<figcaption>{inline_html(blk[2])}</figcaption></figure>")
        elif kind == "table":
            head = "".join(f"<th>{inline_html(h)}</th>" for h in blk[1])
            body = "\n".join("<tr>" + "".join(
                f"<td{' class=' + repr(cls[c]) if c in cls else ''}>{inline_html(c)}</td>" for c in r)
                + "</tr>" for r in blk[2])
            s.append(f"<table>\n<thead><tr>{head}</tr></thead>\n<tbody>\n{body}\n</tbody></table>")
    s.append("</main>\n</body>\n</html>\n")
    return "\n".join(s)


# --------------------------------------------------------------------------
def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    os.makedirs(os.path.join(out, "panels"), exist_ok=True)
    os.makedirs(os.path.join(out, "data"), exist_ok=True)

    M, K, modal, rep = modal_study(PARAMS)                                  # 1
    sim, integrators, pure, traj = simulations(modal, M, K)                 # 2, 3
    sweeps = [sweep("c3", 1e2, 1e6)] + [sweep(m, 0.1, 100.0) for m in ("m1", "m2", "m3")] \
        + [sweep("R", 0.01, 10.0)]                                          # 4
    map_summary, map_data = beat_map()                                      # 5
    S = dict(modes=rep, modal=modal, simulation=sim, integrators=integrators, pure_modes=pure,
             trajectory=traj, sweeps=sweeps, map=map_summary, map_data=map_data)
    S["paper_numbers"] = paper_numbers(rep)
    S["claims"] = claims(S)

    images = figures(S, out)                                                # 6
    write_data(S, out)                                                      # 7
    results = dict(model="paper", paper_numbers=S["paper_numbers"], claims=S["claims"], modes=rep,
                   simulation=sim, integrators=integrators, pure_modes=pure,
                   sweeps=[sw for sw, _ in sweeps], map=map_summary)
    with open(os.path.join(out, "results.json"), "w") as f:
        json.dump(plain(results), f, indent=2, ensure_ascii=False)
        f.write("\n")
    blocks = report_blocks(S)
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write(render_markdown(blocks))
    with open(os.path.join(out, "report.html"), "w") as f:
        f.write(render_html(blocks, images))

    matched = sum(n["match"] for n in S["paper_numbers"])
    print(f"paper_matplotlib: {matched} of {len(S['paper_numbers'])} printed numbers match; "
          f"{len(S['claims'])} claims checked")
    for c in S["claims"]:
        print(f"  {c['verdict']:<14} {c['claim']}")
    print(f"wrote the report to {out} (open {os.path.join(out, 'report.html')})")


if __name__ == "__main__":
    main()
