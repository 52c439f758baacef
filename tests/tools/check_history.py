#!/usr/bin/python3
"""Checks on a run's history.csv for the validation tests.

Each subcommand prints what it measured and the threshold, and exits 1 when the
check fails (2 on a usage or file error). Uses Debian's /usr/bin/python3 with numpy (and
h5py for `hdf5`).
"""
import argparse
import math
import os
import sys

import numpy as np


def read_history(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(header)}


def timoshenko_cantilever_frequencies(E, nu, rho, L, e, kappa, n_modes=1, n_el=800):
    """Natural frequencies [Hz] of a clamped-free plane-strain Timoshenko beam (unit depth).

    Plane strain: bending modulus E/(1 - nu^2), shear modulus E/(2 (1 + nu)).
    Linear elements with one-point shear integration, converged with n_el."""
    Ep = E / (1.0 - nu * nu)
    G = E / (2.0 * (1.0 + nu))
    A, I = e, e ** 3 / 12.0
    h = L / n_el
    n = 2 * (n_el + 1)
    K = np.zeros((n, n))
    M = np.zeros((n, n))
    kb = Ep * I / h * np.array([[0, 0, 0, 0], [0, 1, 0, -1], [0, 0, 0, 0], [0, -1, 0, 1]], float)
    Bs = np.array([-1.0 / h, -0.5, 1.0 / h, -0.5])
    ks = kappa * G * A * h * np.outer(Bs, Bs)
    mw = rho * A * h / 6.0 * np.array([[2, 1], [1, 2]], float)
    mt = rho * I * h / 6.0 * np.array([[2, 1], [1, 2]], float)
    for k in range(n_el):
        d = [2 * k, 2 * k + 1, 2 * k + 2, 2 * k + 3]
        K[np.ix_(d, d)] += kb + ks
        M[np.ix_([d[0], d[2]], [d[0], d[2]])] += mw
        M[np.ix_([d[1], d[3]], [d[1], d[3]])] += mt
    free = np.arange(2, n)  # clamp w and theta at x = 0
    K, M = K[np.ix_(free, free)], M[np.ix_(free, free)]
    Lc = np.linalg.cholesky(M)
    Li = np.linalg.inv(Lc)
    lam = np.linalg.eigvalsh(Li @ K @ Li.T)
    return np.sqrt(lam[:n_modes]) / (2.0 * math.pi)


def zero_crossing_frequency(t, y):
    y = y - np.mean(y)
    s = np.sign(y)
    idx = np.where(s[:-1] * s[1:] < 0)[0]
    if len(idx) < 3:
        raise SystemExit("fewer than three zero crossings: cannot measure a period")
    tc = t[idx] - y[idx] * (t[idx + 1] - t[idx]) / (y[idx + 1] - y[idx])
    half = np.diff(tc)
    return 1.0 / (2.0 * np.mean(half)), len(tc)


def elastica_tip(k, n=4000):
    """Tip displacement (ux, uy) of an inextensible cantilever of unit length
    under a dead transverse tip load with k = P L^2 / (EI) (pointing to -y).

    theta'' = -k cos(theta), theta(0) = 0, theta'(1) = 0; x' = cos, y' = -sin.
    Shooting on theta'(0) with RK4 and bisection."""
    def shoot(c):
        h = 1.0 / n
        th, om, x, y = 0.0, c, 0.0, 0.0
        f = lambda th, om: (om, -k * math.cos(th), math.cos(th), -math.sin(th))
        for _ in range(n):
            k1 = f(th, om)
            k2 = f(th + 0.5 * h * k1[0], om + 0.5 * h * k1[1])
            k3 = f(th + 0.5 * h * k2[0], om + 0.5 * h * k2[1])
            k4 = f(th + h * k3[0], om + h * k3[1])
            th, om, x, y = (th + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]),
                            om + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]),
                            x + h / 6 * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2]),
                            y + h / 6 * (k1[3] + 2 * k2[3] + 2 * k3[3] + k4[3]))
        return om, th, x, y
    lo, hi = 0.0, k  # theta'(1) > 0 at c = k (straight-beam upper bound), < 0 at 0
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if shoot(mid)[0] > 0:
            hi = mid
        else:
            lo = mid
    om, th, x, y = shoot(0.5 * (lo + hi))
    return x - 1.0, y, th


def cmd_elastica(a):
    h = read_history(a.history)
    ux, uy, th = elastica_tip(a.k)
    ux, uy = ux * a.L, uy * a.L
    fx, fy = h[a.prefix + "_ux"][-1], h[a.prefix + "_uy"][-1]
    ex, ey = abs(fx - ux) / abs(ux), abs(fy - uy) / abs(uy)
    print(f"elastica (k = {a.k}): tip rotation {math.degrees(th):.2f} deg, ux = {ux:.6e}, "
          f"uy = {uy:.6e}; FE ux = {fx:.6e} ({100 * ex:.3f} %), uy = {fy:.6e} ({100 * ey:.3f} %),"
          f" allowed {100 * a.rtol:.2f} %")
    return ex <= a.rtol and ey <= a.rtol and math.degrees(th) > 30.0


def read_reference(path):
    """A reference CSV: '#' comment lines, one header row, two columns."""
    rows = [l for l in open(path) if l.strip() and not l.startswith("#")]
    return np.loadtxt(rows[1:], delimiter=",", ndmin=2)


def front_error(T, Z, ref, T_min, T_max, shift=0.0, show=False):
    """Mean |Z_SPH / Z_exp - 1| over the reference points with T_exp in
    [T_min, T_max], the SPH front read at T_exp - shift (the simulated time
    shifted by +shift, as Lethe's dam-break example compares with Martin &
    Moyce); None if the run ends before the last point."""
    sel = (ref[:, 0] >= T_min) & (ref[:, 0] <= T_max)
    if not np.any(sel) or T[-1] < ref[sel, 0].max() - shift:
        return None
    Zi = np.interp(ref[sel, 0] - shift, T, Z)
    if show:
        for Tr, Zr, Zs in zip(ref[sel, 0], ref[sel, 1], Zi):
            print(f"  T = {Tr:.3f}: experiment Z = {Zr:.3f}, SPH Z = {Zs:.3f}")
    return float(np.mean(np.abs(Zi / ref[sel, 1] - 1.0)))


def cmd_front(a):
    """Surge front: mean relative error of Z = front_x / L against the
    experiment at its T = t sqrt(2 g / L) in [t_min, t_max], the simulated
    time shifted by --time-shift (in T); --report: the unshifted errors
    against other references, printed, not asserted."""
    h = read_history(a.history)
    T = h["time"] * math.sqrt(2.0 * a.g / a.L)
    Z = h["front_x"] / a.L
    for r in a.report or []:
        e = front_error(T, Z, read_reference(r), a.T_min, a.T_max)
        label = os.path.basename(r)
        print(f"reported, not asserted: mean relative error against {label} without a "
              f"time shift: " + ("run too short" if e is None else f"{100 * e:.2f} %"))
    err = front_error(T, Z, read_reference(a.reference), a.T_min, a.T_max, a.time_shift,
                      show=True)
    if err is None:
        print(f"the run ends at T = {T[-1]:.3f}, before the last reference point")
        return False
    print(f"mean relative error of Z over T in [{a.T_min}, {a.T_max}] against "
          f"{os.path.basename(a.reference)}, simulated T shifted by {a.time_shift:+.3f}: "
          f"{100 * err:.2f} % (allowed {100 * a.rtol:.1f} %)")
    return err <= a.rtol


def cmd_front_convergence(a):
    """Self-convergence of the surge front: Z(T) of three runs (coarse to
    fine, each halving the spacing) on T in [T_min, T_max] every 0.01; the
    mean |dZ| between the two finer runs must be smaller than between the two
    coarser; prints the observed order log2 of their ratio."""
    Ts = np.arange(a.T_min, a.T_max + 1e-9, 0.01)
    Zs = []
    for path in a.histories:
        h = read_history(path)
        T = h["time"] * math.sqrt(2.0 * a.g / a.L)
        if T[-1] < a.T_max:
            print(f"{path}: the run ends at T = {T[-1]:.3f} < {a.T_max}")
            return False
        Zs.append(np.interp(Ts, T, h["front_x"] / a.L))
    d_coarse = float(np.mean(np.abs(Zs[1] - Zs[0])))
    d_fine = float(np.mean(np.abs(Zs[2] - Zs[1])))
    for k, Tk in enumerate((0.5, 1.0, 1.5, 2.0, 2.5, 3.0)):
        if Tk <= a.T_max:
            i = int(np.argmin(np.abs(Ts - Tk)))
            print(f"  T = {Ts[i]:.2f}: Z = " + ", ".join(f"{z[i]:.4f}" for z in Zs))
    order = math.log2(d_coarse / d_fine) if d_fine > 0 and d_coarse > 0 else float("nan")
    print(f"mean |dZ| over T in [{a.T_min}, {a.T_max}]: coarse-medium {d_coarse:.4e}, "
          f"medium-fine {d_fine:.4e}; observed order {order:.2f} "
          f"(required: medium-fine < coarse-medium)")
    return d_fine < d_coarse


def cmd_frequency(a):
    h = read_history(a.history)
    f_fe, n = zero_crossing_frequency(h["time"], h[a.column])
    f_ref = timoshenko_cantilever_frequencies(a.E, a.nu, a.rho, a.L, a.e, a.kappa)[0]
    err = abs(f_fe - f_ref) / f_ref
    print(f"first frequency: FE {f_fe:.4f} Hz ({n} zero crossings of {a.column}), "
          f"plane-strain Timoshenko {f_ref:.4f} Hz (kappa = {a.kappa}), "
          f"relative difference {100 * err:.3f} % (allowed {100 * a.rtol:.3f} %)")
    return err <= a.rtol


def cmd_constant(a):
    h = read_history(a.history)
    total = sum(h[c] for c in a.columns.split("+"))
    ref = abs(total[0]) if total[0] != 0 else np.max(np.abs(total))
    drift = np.max(np.abs(total - total[0])) / ref
    print(f"{a.columns}: initial {total[0]:.12e}, largest relative change {drift:.3e} "
          f"(allowed {a.rtol:.1e})")
    return drift <= a.rtol


def cmd_bound(a):
    h = read_history(a.history)
    col = h[a.column]
    mask = h["time"] >= a.after
    value = {"max": np.max(col[mask]), "min": np.min(col[mask]), "last": col[mask][-1],
             "maxabs": np.max(np.abs(col[mask]))}[a.stat]
    ok = (a.below is None or value <= a.below) and (a.above is None or value >= a.above)
    print(f"{a.stat}({a.column}) for t >= {a.after}: {value:.10e}; "
          f"required: {'<= ' + repr(a.below) if a.below is not None else ''} "
          f"{'>= ' + repr(a.above) if a.above is not None else ''} -> {'ok' if ok else 'FAILED'}")
    return ok


def cmd_fraction(a):
    """The share of the rows (t >= --after) in which |column| < --limit."""
    h = read_history(a.history)
    col = np.abs(h[a.column][h["time"] >= a.after])
    share = float(np.mean(col < a.limit))
    print(f"|{a.column}| < {a.limit:g} in {100 * share:.1f} % of {len(col)} rows "
          f"(required >= {100 * a.at_least:.1f} %) -> {'ok' if share >= a.at_least else 'FAILED'}")
    return share >= a.at_least


def cmd_ratio(a):
    """max |num| / max |den| over the run."""
    h = read_history(a.history)
    num = np.max(np.abs(h[a.numerator]))
    den = np.max(np.abs(h[a.denominator]))
    r = num / den
    print(f"max|{a.numerator}| / max|{a.denominator}| = {num:.6e} / {den:.6e} = {r:.3e} "
          f"(allowed {a.below:.1e})")
    return r <= a.below


def cmd_value(a):
    """Compares the last (or interpolated) value of a column with an expected one."""
    h = read_history(a.history)
    v = h[a.column][-1] if a.at is None else np.interp(a.at, h["time"], h[a.column])
    err = abs(v - a.expected) / abs(a.expected)
    print(f"{a.column} = {v:.10e}, expected {a.expected:.10e}: relative difference "
          f"{100 * err:.4f} % (allowed {100 * a.rtol:.4f} %)")
    return err <= a.rtol


def rms_over_peak(h, column, reference, subtract_first=True, t_max=None, times=None):
    """RMS of (simulation - experiment) at the experimental times (up to
    t_max if given), divided by the experimental peak |value|; the first
    experimental value is an offset (subtracted) when subtract_first. With
    times (an array), the reference curve is read (interpolated) at those
    times instead of its own, so that several curves are compared on the
    same instants."""
    ref = read_reference(reference)
    if times is not None:
        if times.max() > ref[-1, 0] + 1e-12:
            raise ValueError(f"{reference} ends at t = {ref[-1, 0]}, before t = {times.max()}")
        ref = np.column_stack((times, np.interp(times, ref[:, 0], ref[:, 1])))
    if t_max is not None:
        ref = ref[ref[:, 0] <= t_max + 1e-12]
    t_ref, y_ref = ref[:, 0], ref[:, 1] - (ref[0, 1] if subtract_first else 0.0)
    sel = t_ref <= h["time"][-1] + 1e-12
    if not np.all(sel):
        raise ValueError(f"the run ends at t = {h['time'][-1]} before the last experimental point")
    y_sim = np.interp(t_ref, h["time"], h[column])
    rms = math.sqrt(np.mean((y_sim - y_ref) ** 2))
    peak = np.max(np.abs(y_ref))
    return rms / peak, t_ref, y_ref, y_sim


def cmd_experiment(a):
    """RMS error against an experimental time series over its peak, at most
    --rtol, or at most that of another code's published curve on the same
    measure (--no-worse-than: a CSV t, value without offset)."""
    h = read_history(a.history)
    e, t_ref, y_ref, y_sim = rms_over_peak(h, a.column, a.reference)
    for t, yr, ys in zip(t_ref, y_ref, y_sim):
        print(f"  t = {t:.4f} s: experiment {1e3 * yr:8.3f} mm, simulation {1e3 * ys:8.3f} mm")
    if a.no_worse_than is not None:
        other = read_reference(a.no_worse_than)
        y_other = np.interp(t_ref, other[:, 0], other[:, 1])
        limit = math.sqrt(np.mean((y_other - y_ref) ** 2)) / np.max(np.abs(y_ref))
        what = f"that of {os.path.basename(a.no_worse_than)}"
    else:
        limit, what = a.rtol, "allowed"
    print(f"{a.column}: RMS error / experimental peak = {100 * e:.2f} % ({what}: {100 * limit:.1f} %)")
    return e <= limit


def cmd_envelope(a):
    """The simulated curve inside the envelope of other codes' published
    curves, at each time of the experiment up to --t-max: between the
    smallest and the largest of them there, widened by --widen. A code's
    curve that starts after t = 0 starts from rest (0 at t = 0)."""
    h = read_history(a.history)
    t_exp = read_reference(a.times)[:, 0]
    t_exp = t_exp[t_exp <= a.t_max]
    if h["time"][-1] < t_exp.max() - 1e-12:
        raise ValueError(f"the run ends at t = {h['time'][-1]} before the last experimental time")
    curves = []
    for c in a.codes:
        r = read_reference(c)
        t, y = r[:, 0], r[:, 1]
        if t[0] > 0.0:
            t, y = np.concatenate(([0.0], t)), np.concatenate(([0.0], y))
        if t[-1] < t_exp.max():
            raise ValueError(f"{os.path.basename(c)} ends at t = {t[-1]} before the last time")
        curves.append(np.interp(t_exp, t, y))
    lo = np.min(curves, axis=0) - a.widen
    hi = np.max(curves, axis=0) + a.widen
    y = np.interp(t_exp, h["time"], h[a.column])
    ok = True
    for k, tk in enumerate(t_exp):
        inside = lo[k] <= y[k] <= hi[k]
        ok = ok and inside
        print(f"  t = {tk:.4f} s: {a.column} = {1e3 * y[k]:7.2f} mm, envelope "
              f"[{1e3 * lo[k]:7.2f}, {1e3 * hi[k]:7.2f}] mm" + ("" if inside else "  OUTSIDE"))
    names = ", ".join(os.path.basename(c) for c in a.codes)
    print(f"{a.column} inside the envelope of {names} widened by {1e3 * a.widen:.1f} mm at the "
          f"{len(t_exp)} experimental times up to {a.t_max} s: {ok}")
    return ok


def cmd_falls(a):
    """|numerator / denominator| at time --at (the last row at or before it)
    falls strictly from one history to the next (coarse to fine runs)."""
    values = []
    for path in a.histories:
        h = read_history(path)
        i = int(np.searchsorted(h["time"], a.at + 1e-9)) - 1
        if i < 0 or h["time"][i] < a.at - 1e-6:
            raise ValueError(f"{path} ends at t = {h['time'][-1]}, before t = {a.at}")
        values.append(abs(h[a.numerator][i] / h[a.denominator][i]))
        print(f"  {path}: |{a.numerator} / {a.denominator}| at t = {h['time'][i]:.4f} s: "
              f"{100 * values[-1]:.3f} %")
    ok = all(b < c for c, b in zip(values, values[1:]))
    print(f"falls from run to run: {ok}")
    return ok


def cmd_peak(a):
    """The largest value of a column and when it occurs, within bounds; and
    optionally that the last value has come back by a fraction of it."""
    h = read_history(a.history)
    col, t = h[a.column], h["time"]
    i = int(np.argmax(col))
    ok = a.min_value <= col[i] and a.t_min <= t[i] <= a.t_max
    upper = ""
    if a.max_value is not None:
        ok = ok and col[i] <= a.max_value
        upper = f" and <= {a.max_value}"
    msg = (f"max {a.column} = {col[i]:.6e} at t = {t[i]:.4f} s (required >= {a.min_value}{upper}, "
           f"t in [{a.t_min}, {a.t_max}])")
    if a.returns_by is not None:
        back = (col[i] - col[-1]) / col[i]
        ok = ok and back >= a.returns_by
        msg += f"; last value {col[-1]:.6e}, back by {100 * back:.1f} % of the peak (required >= {100 * a.returns_by:.0f} %)"
    print(msg)
    return ok


def window(h, column, t_from, t_to):
    sel = (h["time"] >= t_from - 1e-12) & (h["time"] <= t_to + 1e-12)
    if np.count_nonzero(sel) < 2:
        raise ValueError(f"fewer than two rows with t in [{t_from}, {t_to}]")
    return h["time"][sel], h[column][sel]


def cmd_slope(a):
    """Least-squares slope of a column against time over [--from, --to],
    within --rtol of --expected (or inside [--min, --max] times --expected)."""
    h = read_history(a.history)
    t, y = window(h, a.column, a.t_from, a.t_to)
    slope = np.polyfit(t, y, 1)[0]
    r = slope / a.expected
    lo, hi = (1 - a.rtol, 1 + a.rtol) if a.rtol is not None else (a.min, a.max)
    ok = lo <= r <= hi
    print(f"d{a.column}/dt over t in [{a.t_from}, {a.t_to}] s: {slope:.6e}, expected "
          f"{a.expected:.6e}: ratio {r:.4f} (required in [{lo:.3f}, {hi:.3f}])")
    return ok


def cmd_window_mean(a):
    """Mean of a column over [--from, --to] against the mean of a reference
    curve (CSV t, value times --scale) over the same window, or --expected.
    Several columns: the mean of their values at each row (e.g. probes
    spread over a sensor's face) over the window. Without --rtol the ratio
    is printed, not asserted."""
    h = read_history(a.history)
    t, y = window(h, a.column[0], a.t_from, a.t_to)
    for c in a.column[1:]:
        y = y + window(h, c, a.t_from, a.t_to)[1]
    y = y / len(a.column)
    mean = np.trapz(y, t) / (t[-1] - t[0])
    if a.reference is not None:
        ref = read_reference(a.reference)
        tr = np.linspace(a.t_from, a.t_to, 500)
        if ref[0, 0] > a.t_from + 1e-12 or ref[-1, 0] < a.t_to - 1e-12:
            raise ValueError(f"{a.reference} does not cover [{a.t_from}, {a.t_to}]")
        expected = a.scale * np.mean(np.interp(tr, ref[:, 0], ref[:, 1]))
        what = os.path.basename(a.reference)
    else:
        expected, what = a.expected, "expected"
    r = mean / expected
    ok = a.rtol is None or abs(r - 1) <= a.rtol
    print(f"mean {' + '.join(a.column)}{'' if len(a.column) == 1 else f' (over {len(a.column)})'} "
          f"over t in [{a.t_from}, {a.t_to}] s: {mean:.6e}, {what}: {expected:.6e}: ratio {r:.4f} "
          + (f"(allowed {1 - a.rtol:.3f} to {1 + a.rtol:.3f})" if a.rtol is not None
             else "(reported, not asserted)"))
    return ok


def cmd_reference(a):
    """RMS of (simulation - reference) at the reference's times up to --t-max,
    over the reference's peak |value|, at most --rtol; and the simulation's
    peak over [0, t_max] within --peak-rtol of the reference's peak."""
    h = read_history(a.history)
    e, t_ref, y_ref, y = rms_over_peak(h, a.column, a.reference, subtract_first=False,
                                       t_max=a.t_max)
    ref = np.column_stack((t_ref, y_ref))
    peak = np.max(np.abs(y_ref))
    sel = h["time"] <= a.t_max + 1e-12
    sim_peak = np.max(np.abs(h[a.column][sel]))
    pe = sim_peak / peak - 1
    ok = e <= a.rtol and (a.peak_rtol is None or abs(pe) <= a.peak_rtol)
    for tk, rk, yk in zip(ref[::max(1, len(ref) // 12), 0], ref[::max(1, len(ref) // 12), 1],
                          y[::max(1, len(ref) // 12)]):
        print(f"  t = {1e3 * tk:.3f} ms: reference {rk:.6e}, simulation {yk:.6e}")
    print(f"{a.column} against {os.path.basename(a.reference)} up to t = {a.t_max} s: "
          f"RMS / peak = {100 * e:.2f} % (allowed {100 * a.rtol:.1f} %); peak "
          f"{sim_peak:.6e} against {peak:.6e}: {100 * pe:+.2f} %"
          + (f" (allowed +-{100 * a.peak_rtol:.0f} %)" if a.peak_rtol is not None else ""))
    return ok


def cmd_nearest(a):
    """RMS / peak (rms_over_peak, as `reference`) of --column against each
    curve of --nearest and --report, every curve at its own times up to
    --t-max (or at those of --times) and over its own peak there; the
    smallest of the --nearest curves' errors at most --rtol (without --rtol:
    printed, not asserted). E.g. the Scolan midpoint against the
    semi-analytic solution and two other SPH-FE codes."""
    h = read_history(a.history)
    times = None
    if a.times is not None:
        times = read_reference(a.times)[:, 0]
        times = times[times <= a.t_max + 1e-12]
    sel = h["time"] <= a.t_max + 1e-12
    sim_peak = np.max(np.abs(h[a.column][sel]))
    errors = {}
    for c in list(dict.fromkeys(a.report + a.nearest)):
        e, t_ref, y_ref, _ = rms_over_peak(h, a.column, c, subtract_first=False, t_max=a.t_max,
                                           times=times)
        errors[c] = e
        peak = np.max(np.abs(y_ref))
        where = os.path.basename(a.times if a.times is not None else c)
        print(f"{a.column} against {os.path.basename(c)} at the {len(t_ref)} times of "
              f"{where} up to t = {a.t_max} s: RMS / peak = {100 * e:.2f} %; "
              f"peak {sim_peak:.6e} against {peak:.6e}: {100 * (sim_peak / peak - 1):+.2f} %")
    best = min(a.nearest, key=lambda c: errors[c])
    print(f"the nearer of {', '.join(os.path.basename(c) for c in a.nearest)}: "
          f"{os.path.basename(best)}, RMS / peak = {100 * errors[best]:.2f} % "
          + (f"(allowed {100 * a.rtol:.1f} %)" if a.rtol is not None else "(reported, not asserted)"))
    return a.rtol is None or errors[best] <= a.rtol


def cmd_ledger(a):
    """The global ledger of a coupled run (doc/output.md, paper Fig. 13):
    dE_FS = E_outside + E_interface - E_S_dissipated + closure at every row,
    to --rtol of max |dE_FS| (E_interface = E_body_fluid - E_fluid_body holds
    the rigid walls' share, printed apart)."""
    h = read_history(a.history)
    walls = h["E_body_fluid"] - h["E_body_fluid_wet"]
    rhs = h["E_outside"] + h["E_interface"] - h["E_S_dissipated"] + h["closure"]
    res = np.max(np.abs(h["dE_FS"] - rhs)) / np.max(np.abs(h["dE_FS"]))
    i = len(h["time"]) - 1
    print(f"at t = {h['time'][i]:.6g} s: dE_FS = {h['dE_FS'][i]:.6e}, E_outside = "
          f"{h['E_outside'][i]:.6e}, E_interface = {h['E_interface'][i]:.6e} (rigid walls' share "
          f"{walls[i]:.6e}), E_S_dissipated = {h['E_S_dissipated'][i]:.6e}")
    print(f"max |dE_FS - (E_outside + E_interface - E_S_dissipated + closure)| / "
          f"max |dE_FS| = {res:.3e} (allowed {a.rtol:.1e})")
    return res <= a.rtol


def cmd_converges(a):
    """A measure of each history (coarse to fine), over --expected: the slope
    of --column over [--from, --to] (--metric slope) or its mean there
    (--metric mean); the ratio must come closer to 1 from run to run and
    stay at most --max (e.g. below a theory known to overestimate)."""
    ratios = []
    for path in a.histories:
        h = read_history(path)
        t, y = window(h, a.column, a.t_from, a.t_to)
        m = np.polyfit(t, y, 1)[0] if a.metric == "slope" else np.trapz(y, t) / (t[-1] - t[0])
        ratios.append(m / a.expected)
        print(f"  {path}: {a.metric} of {a.column} over t in [{a.t_from}, {a.t_to}] s = "
              f"{m:.6e}, {ratios[-1]:.4f} of {a.expected:.6e}")
    closer = all(abs(1 - f) < abs(1 - c) for c, f in zip(ratios, ratios[1:]))
    below = all(r <= a.max for r in ratios)
    print(f"closer to 1 from run to run: {closer}; all at most {a.max}: {below}")
    return closer and below


def cmd_agree(a):
    """Two runs of one case agree: the RMS over time (up to --t-max) of the
    difference of --column, the other run interpolated at this run's rows,
    over the other run's peak |value|, at most --rtol."""
    h, o = read_history(a.history), read_history(a.against)
    t_max = min(a.t_max, h["time"][-1], o["time"][-1])
    sel = h["time"] <= t_max + 1e-12
    y = h[a.column][sel]
    y_o = np.interp(h["time"][sel], o["time"], o[a.column])
    peak = np.max(np.abs(o[a.column][o["time"] <= t_max + 1e-12]))
    e = math.sqrt(np.mean((y - y_o) ** 2)) / peak
    print(f"{a.column} of {a.history} against {a.against} up to t = {t_max:.6g} s: "
          f"RMS difference / peak = {100 * e:.3f} % (allowed {100 * a.rtol:.2f} %)")
    return e <= a.rtol


def roughness(h, column, t_from, t_to, width):
    """RMS of a column minus its running mean over --width seconds (the
    high-frequency part), over the RMS of the column, in [t_from, t_to]."""
    t, y = window(h, column, t_from, t_to)
    dt = float(np.median(np.diff(t)))
    k = max(3, int(round(width / dt)) | 1)  # odd number of rows
    if len(y) < 2 * k:
        raise ValueError(f"[{t_from}, {t_to}] holds {len(y)} rows, fewer than twice the "
                         f"running mean's {k}")
    smooth = np.convolve(y, np.ones(k) / k, mode="valid")
    high = y[k // 2: k // 2 + len(smooth)] - smooth
    return math.sqrt(np.mean(high ** 2)) / math.sqrt(np.mean(y ** 2)), k


def cmd_roughness(a):
    """The high-frequency content of --column (roughness()) over
    [--from, --to]: at most --below, or at least --factor times that of the
    --against run (an instability: the paper's Fig. 16); --against without
    --factor prints the ratio, not asserted."""
    h = read_history(a.history)
    r, k = roughness(h, a.column, a.t_from, a.t_to, a.width)
    print(f"{a.history}: RMS of {a.column} minus its {k}-row running mean ({a.width:g} s) / "
          f"RMS of {a.column} over t in [{a.t_from}, {a.t_to}] s = {r:.4e}")
    ok = True
    if a.below is not None:
        ok = ok and r <= a.below
        print(f"  required at most {a.below:.4e}")
    if a.against is not None:
        r_o, _ = roughness(read_history(a.against), a.column, a.t_from, a.t_to, a.width)
        print(f"  {a.against}: {r_o:.4e}; ratio {r / r_o:.3f} "
              + (f"(required at least {a.factor})" if a.factor is not None
                 else "(reported, not asserted)"))
        ok = ok and (a.factor is None or r >= a.factor * r_o)
    return ok


def cmd_smaller(a):
    """max |--column| over [--from, --to] of this run at most --factor times
    that of the --against run (e.g. the interface energy of one load method
    against another's)."""
    def maxabs(path):
        t, y = window(read_history(path), a.column, a.t_from, a.t_to)
        i = int(np.argmax(np.abs(y)))
        return abs(y[i]), t[i]
    m, tm = maxabs(a.history)
    o, to = maxabs(a.against)
    print(f"max |{a.column}| over t in [{a.t_from}, {a.t_to}] s: {a.history}: {m:.4e} "
          f"(t = {tm:.4g} s); {a.against}: {o:.4e} (t = {to:.4g} s); ratio {m / o:.4f} "
          f"(allowed {a.factor})")
    return m <= a.factor * o


def cmd_hdf5(a):
    """history.h5 next to history.csv holds the same columns: one 1D float64
    dataset per CSV column (no other), the same number of rows, each value
    printed as the CSV prints it (%.10e) equal to the CSV's text, and a
    non-empty string attribute "unit" on each (--unit NAME=UNIT: that one)."""
    import h5py  # python3-h5py (scripts/setup); only this check needs it

    path = os.path.join(os.path.dirname(os.path.abspath(a.history)), "history.h5")
    with open(a.history) as f:
        rows = [line.rstrip("\n").split(",") for line in f]
    header, rows = rows[0], rows[1:]
    expected_units = dict(u.split("=", 1) for u in a.unit)
    ok = True
    with h5py.File(path, "r") as h5:
        extra = sorted(set(h5.keys()) - set(header))
        if extra:
            print(f"datasets without a CSV column: {extra}")
            ok = False
        for i, name in enumerate(header):
            if name not in h5:
                print(f"{name}: no dataset")
                ok = False
                continue
            d = h5[name]
            unit = d.attrs.get("unit")
            if isinstance(unit, bytes):
                unit = unit.decode()
            text = ["%.10e" % v for v in d[()]] if d.ndim == 1 else []
            csv = [r[i] for r in rows]
            problems = []
            if d.ndim != 1 or d.dtype != np.float64:
                problems.append(f"shape {d.shape}, dtype {d.dtype} (expected 1D float64)")
            elif len(text) != len(csv):
                problems.append(f"{len(text)} values, the CSV has {len(csv)} rows")
            else:
                bad = [k for k in range(len(csv)) if text[k] != csv[k]]
                if bad:
                    k = bad[0]
                    problems.append(f"{len(bad)} values differ from the CSV, first row {k}: "
                                    f"{text[k]} against {csv[k]}")
            if not isinstance(unit, str) or not unit:
                problems.append(f"unit attribute {unit!r} (expected a non-empty string)")
            elif name in expected_units and unit != expected_units[name]:
                problems.append(f"unit {unit!r}, expected {expected_units[name]!r}")
            print(f"{name} [{unit}]: {len(text)} rows" + ("; " + "; ".join(problems) if problems else ""))
            ok = ok and not problems
    missing = sorted(set(expected_units) - set(header))
    if missing:
        print(f"--unit names no column: {missing}")
        ok = False
    print(f"{len(header)} columns, {len(rows)} rows: history.h5 {'matches' if ok else 'does NOT match'} history.csv")
    return ok


def main():
    p = argparse.ArgumentParser(description=__doc__)
    sub = p.add_subparsers(dest="cmd", required=True)
    f = sub.add_parser("frequency")
    f.add_argument("history")
    f.add_argument("--column", required=True)
    for k in ("E", "nu", "rho", "L", "e", "rtol"):
        f.add_argument("--" + k, type=float, required=True)
    f.add_argument("--kappa", type=float, default=5.0 / 6.0)
    c = sub.add_parser("constant")
    c.add_argument("history")
    c.add_argument("--columns", required=True, help="'A+B': sum of columns")
    c.add_argument("--rtol", type=float, required=True)
    b = sub.add_parser("bound")
    b.add_argument("history")
    b.add_argument("--column", required=True)
    b.add_argument("--stat", choices=["max", "min", "last", "maxabs"], default="maxabs")
    b.add_argument("--after", type=float, default=-1e300)
    b.add_argument("--below", type=float)
    b.add_argument("--above", type=float)
    fn = sub.add_parser("fraction")
    fn.add_argument("history")
    fn.add_argument("--column", required=True)
    fn.add_argument("--limit", type=float, required=True)
    fn.add_argument("--at-least", type=float, required=True)
    fn.add_argument("--after", type=float, default=-1e300)
    r = sub.add_parser("ratio")
    r.add_argument("history")
    r.add_argument("--numerator", required=True)
    r.add_argument("--denominator", required=True)
    r.add_argument("--below", type=float, required=True)
    v = sub.add_parser("value")
    v.add_argument("history")
    v.add_argument("--column", required=True)
    v.add_argument("--expected", type=float, required=True)
    v.add_argument("--rtol", type=float, required=True)
    v.add_argument("--at", type=float)
    el = sub.add_parser("elastica")
    el.add_argument("history")
    el.add_argument("--prefix", required=True, help="monitor point name")
    el.add_argument("--k", type=float, required=True, help="P L^2 / (E I)")
    el.add_argument("--L", type=float, required=True)
    el.add_argument("--rtol", type=float, required=True)
    fr = sub.add_parser("front")
    fr.add_argument("history")
    fr.add_argument("--reference", required=True)
    fr.add_argument("--L", type=float, required=True)
    fr.add_argument("--g", type=float, default=9.81)
    fr.add_argument("--T-min", dest="T_min", type=float, default=0.4)
    fr.add_argument("--T-max", dest="T_max", type=float, default=3.0)
    fr.add_argument("--rtol", type=float, required=True)
    fr.add_argument("--time-shift", dest="time_shift", type=float, default=0.0,
                    help="added to the simulated T before the comparison")
    fr.add_argument("--report", action="append",
                    help="another reference: its unshifted error is printed, not asserted")
    fc = sub.add_parser("front-convergence")
    fc.add_argument("histories", nargs=3, help="coarse, medium, fine")
    fc.add_argument("--L", type=float, required=True)
    fc.add_argument("--g", type=float, default=9.81)
    fc.add_argument("--T-min", dest="T_min", type=float, default=0.4)
    fc.add_argument("--T-max", dest="T_max", type=float, default=3.0)
    ex = sub.add_parser("experiment")
    ex.add_argument("history")
    ex.add_argument("--column", required=True)
    ex.add_argument("--reference", required=True, help="CSV t, value; first value = offset")
    lim = ex.add_mutually_exclusive_group(required=True)
    lim.add_argument("--rtol", type=float)
    lim.add_argument("--no-worse-than", dest="no_worse_than",
                     help="another code's curve (CSV t, value): its RMS / peak is the limit")
    en = sub.add_parser("envelope")
    en.add_argument("history")
    en.add_argument("--column", required=True)
    en.add_argument("--times", required=True, help="CSV t, value: the experiment's times")
    en.add_argument("--codes", nargs="+", required=True, help="CSVs t, value of other codes")
    en.add_argument("--widen", type=float, required=True, help="[same unit as the column]")
    en.add_argument("--t-max", dest="t_max", type=float, default=0.4)
    fa = sub.add_parser("falls")
    fa.add_argument("histories", nargs="+", help="coarse to fine")
    fa.add_argument("--numerator", required=True)
    fa.add_argument("--denominator", required=True)
    fa.add_argument("--at", type=float, required=True)
    pk = sub.add_parser("peak")
    pk.add_argument("history")
    pk.add_argument("--column", required=True)
    pk.add_argument("--min-value", dest="min_value", type=float, required=True)
    pk.add_argument("--max-value", dest="max_value", type=float)
    pk.add_argument("--t-min", dest="t_min", type=float, required=True)
    pk.add_argument("--t-max", dest="t_max", type=float, required=True)
    pk.add_argument("--returns-by", dest="returns_by", type=float)
    sl = sub.add_parser("slope")
    sl.add_argument("history")
    sl.add_argument("--column", required=True)
    sl.add_argument("--from", dest="t_from", type=float, required=True)
    sl.add_argument("--to", dest="t_to", type=float, required=True)
    sl.add_argument("--expected", type=float, required=True)
    sl.add_argument("--rtol", type=float)
    sl.add_argument("--min", type=float, help="lowest ratio to --expected (with --max)")
    sl.add_argument("--max", type=float)
    wm = sub.add_parser("window-mean")
    wm.add_argument("history")
    wm.add_argument("--column", nargs="+", required=True, help="one or more (their mean)")
    wm.add_argument("--from", dest="t_from", type=float, required=True)
    wm.add_argument("--to", dest="t_to", type=float, required=True)
    wm.add_argument("--reference")
    wm.add_argument("--scale", type=float, default=1.0)
    wm.add_argument("--expected", type=float)
    wm.add_argument("--rtol", type=float, help="without it: printed, not asserted")
    rf = sub.add_parser("reference")
    rf.add_argument("history")
    rf.add_argument("--column", required=True)
    rf.add_argument("--reference", required=True)
    rf.add_argument("--t-max", dest="t_max", type=float, required=True)
    rf.add_argument("--rtol", type=float, required=True)
    rf.add_argument("--peak-rtol", dest="peak_rtol", type=float)
    nr = sub.add_parser("nearest")
    nr.add_argument("history")
    nr.add_argument("--column", required=True)
    nr.add_argument("--times", help="CSV t, value: read every curve at its times (default: "
                    "each curve at its own)")
    nr.add_argument("--t-max", dest="t_max", type=float, required=True)
    nr.add_argument("--nearest", nargs="+", required=True,
                    help="CSVs t, value: the nearest of them within --rtol")
    nr.add_argument("--report", nargs="+", default=[], help="CSVs t, value: printed only")
    nr.add_argument("--rtol", type=float, help="without it: printed, not asserted")
    cv = sub.add_parser("converges")
    cv.add_argument("histories", nargs="+", help="coarse to fine")
    cv.add_argument("--metric", choices=["slope", "mean"], required=True)
    cv.add_argument("--column", required=True)
    cv.add_argument("--from", dest="t_from", type=float, required=True)
    cv.add_argument("--to", dest="t_to", type=float, required=True)
    cv.add_argument("--expected", type=float, required=True)
    cv.add_argument("--max", type=float, required=True)
    lg = sub.add_parser("ledger")
    lg.add_argument("history")
    lg.add_argument("--rtol", type=float, required=True)
    ag = sub.add_parser("agree")
    ag.add_argument("history")
    ag.add_argument("--against", required=True, help="the other run's history.csv")
    ag.add_argument("--column", required=True)
    ag.add_argument("--t-max", dest="t_max", type=float, default=math.inf)
    ag.add_argument("--rtol", type=float, required=True)
    ro = sub.add_parser("roughness")
    ro.add_argument("history")
    ro.add_argument("--column", required=True)
    ro.add_argument("--from", dest="t_from", type=float, required=True)
    ro.add_argument("--to", dest="t_to", type=float, required=True)
    ro.add_argument("--width", type=float, required=True, help="running mean's width [s]")
    ro.add_argument("--below", type=float)
    ro.add_argument("--against", help="another run's history.csv (with --factor)")
    ro.add_argument("--factor", type=float, help="without it: the ratio printed, not asserted")
    sm = sub.add_parser("smaller")
    sm.add_argument("history")
    sm.add_argument("--against", required=True, help="the other run's history.csv")
    sm.add_argument("--column", required=True)
    sm.add_argument("--from", dest="t_from", type=float, default=-math.inf)
    sm.add_argument("--to", dest="t_to", type=float, default=math.inf)
    sm.add_argument("--factor", type=float, required=True)
    h5 = sub.add_parser("hdf5")
    h5.add_argument("history")
    h5.add_argument("--unit", action="append", default=[], help="NAME=UNIT, expected unit of a column")
    a = p.parse_args()
    if a.cmd == "slope" and a.rtol is None and (a.min is None or a.max is None):
        p.error("slope needs --rtol or both --min and --max")
    if a.cmd == "window-mean" and (a.reference is None) == (a.expected is None):
        p.error("window-mean needs exactly one of --reference and --expected")
    if a.cmd == "roughness" and (a.below is None and a.against is None
                                 or a.factor is not None and a.against is None):
        p.error("roughness needs --below, or --against (with --factor to assert)")
    try:
        ok = {"frequency": cmd_frequency, "constant": cmd_constant, "bound": cmd_bound,
              "fraction": cmd_fraction,
              "ratio": cmd_ratio, "value": cmd_value,
              "elastica": cmd_elastica, "front": cmd_front,
              "front-convergence": cmd_front_convergence, "experiment": cmd_experiment,
              "envelope": cmd_envelope, "falls": cmd_falls,
              "peak": cmd_peak, "slope": cmd_slope, "window-mean": cmd_window_mean,
              "reference": cmd_reference, "nearest": cmd_nearest, "ledger": cmd_ledger,
              "hdf5": cmd_hdf5,
              "converges": cmd_converges, "agree": cmd_agree,
              "roughness": cmd_roughness, "smaller": cmd_smaller}[a.cmd](a)
    except (OSError, KeyError, ValueError) as e:
        print(f"check_history: error: {e}", file=sys.stderr)
        sys.exit(2)
    print("PASSED" if ok else "FAILED")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
