#!/usr/bin/python3
"""Measure one validation run file and print its CSV rows (no header).

Usage: measure.py CASE RUN.h5 --dim D --dp DP --options OPT --wall S [case options]
CASE is tank, dam-break, impact, incline, column, poiseuille, bingham, film or flume. Each
check below states its reference, the reference's source and the tolerance
next to the code that measures it.
Columns: case,dim,dp,particles,options,metric,value,reference,source,error,
tolerance,pass,wall_s,steps,particle_steps_per_s (particles: fluid particles).
"""
import argparse
import math
import os
import sys

import h5py
import numpy as np

G = 9.81


def load_reference(name):
    """Rows 'T Z [series]' of tests/data/NAME, comments skipped."""
    src = os.environ.get("LSPH_SOURCE") or os.path.join(os.path.dirname(__file__), "..", "..")
    rows = []
    with open(os.path.join(src, "tests", "data", name)) as fp:
        for line in fp:
            if line.startswith("#") or not line.strip():
                continue
            f = line.split()
            rows.append((float(f[0]), float(f[1])))
    return np.array(sorted(rows))


def interp_or_nan(T, Z, t):
    if t < T[0] or t > T[-1]:
        return math.nan
    return float(np.interp(t, T, Z))


def states(f, t_from):
    """(time, position, velocity, pressure) of the snapshots at t >= t_from and the final state."""
    out = []
    if "snapshots" in f["run"]:
        for k in sorted(f["run/snapshots"].keys()):
            g = f["run/snapshots"][k]
            if g.attrs["time"] >= t_from:
                out.append((g.attrs["time"], g["position"][:], g["velocity"][:], g["pressure"][:]))
    g = f["run/final"]
    out.append((g.attrs["time"], g["position"][:], g["velocity"][:], g["pressure"][:]))
    return out


def tank(f, a):
    """Hydrostatic tank: fluid of height H at rest."""
    H, dim, dp = a.height, a.dim, a.dp
    rho0 = float(f["materials/density"][0])
    tend = float(f["run"].attrs["end_time"])
    rows = []
    # Pressure profile against rho0 g (H - z), relative L2 over the particles at
    # least 2 dp below the free surface, averaged over the states of the last
    # fifth of the run (the acoustic noise of a weakly compressible fluid).
    # Tolerance 5%: the unit test holds the bottom pressure to 2% at H/dp = 20
    # (tests/unit/test_solver_hydrostatic.c); the L2 over the column is looser.
    errs = []
    for t, x, v, p in states(f, 0.8 * tend):
        z = x[:, 2]
        sel = z <= H - 2 * dp
        if sel.sum() == 0:
            continue
        pref = rho0 * G * (H - z[sel])
        errs.append(math.sqrt(np.sum((p[sel] - pref) ** 2) / np.sum(pref ** 2)))
    err = float(np.mean(errs)) if errs else math.nan
    rows.append(("pressure_l2", err, 0.0, "rho g depth (hydrostatics)", err, 0.05))
    # Spurious speed: the largest particle speed after 5 sqrt(H/g) over
    # sqrt(g H); tolerance 1% as in the unit test.
    s = f["run/series"]
    t, vmax = s["time"][:], s["max_speed"][:]
    late = vmax[t > 5 * math.sqrt(H / G)]
    sp = float(late.max() / math.sqrt(G * H)) if late.size else math.nan
    rows.append(("spurious_speed", sp, 0.0, "0 (at rest)", sp, 0.01))
    # Free-surface flatness: the top particle of every dp-wide column, the
    # spread max - min of their heights in units of dp, final state.
    # Tolerance 0.5 dp (a flat surface keeps the seeded lattice row).
    x = f["run/final/position"][:]
    cols = np.floor(x[:, 0] / dp).astype(int)
    if dim == 3:
        cols = cols * 100000 + np.floor(x[:, 1] / dp).astype(int)
    top = {}
    for c, zz in zip(cols, x[:, 2]):
        if c not in top or zz > top[c]:
            top[c] = zz
    tz = np.array(list(top.values()))
    flat = round(float((tz.max() - tz.min()) / dp), 6)  # a lattice row: 0, not rounding noise
    rows.append(("surface_spread_dp", flat, 0.0, "0 (flat surface)", flat, 0.5))
    return rows


def dam_break_band(t_end=3.0):
    """The dam break's reference points: (T, Z, k, lo, hi) for every point
    0 < T <= min(3, t_end) of Martin & Moyce 1952 (k = 0) and Koshizuka & Oka
    1996 (k = 1), with the band [lo, hi] between it and the other experiment
    interpolated linearly in T (the point alone where the other has none)."""
    mm = load_reference("martin_moyce_1952.txt")  # Martin & Moyce 1952, both series
    ko = load_reference("koshizuka_oka_1996.txt")  # Koshizuka & Oka 1996
    pts = [(T, Z, 0) for T, Z in mm if 0 < T <= 3] + [(T, Z, 1) for T, Z in ko if 0 < T <= 3]
    ref = (mm, ko)
    out = []
    for T, Z, k in pts:
        if T > t_end:
            continue
        other = interp_or_nan(ref[1 - k][:, 0], ref[1 - k][:, 1], T)
        lo = hi = Z
        if not math.isnan(other):
            lo, hi = min(Z, other), max(Z, other)
        out.append((T, Z, k, lo, hi))
    return out


def dam_break_scatter():
    """The scatter of the two experiments: the band's half-width
    (hi - lo)/(hi + lo), how far either experiment lies from the middle of the
    two, averaged over the reference points where both are defined (0.026)."""
    w = [(hi - lo) / (hi + lo) for T, Z, k, lo, hi in dam_break_band() if hi > lo]
    return float(np.mean(w))


def dam_break(f, a):
    """Dam break, column a wide and 2a high: surge front Z = x/a against
    T = t sqrt(2g/a), for T <= 3, as tests/unit/test_solver_dambreak.c."""
    col, dp = a.column, a.dp
    s = f["run/series"]
    ts = s["time"][:] * math.sqrt(2 * G / col)
    zs = (s["front_position"][:] + 0.5 * dp) / col  # leading edge: farthest centre + dp/2
    band, dev = 0.0, ([], [])
    for T, Z, k, lo, hi in dam_break_band(ts[-1]):
        z = float(np.interp(T, ts, zs))
        out = z / hi - 1 if z > hi else (1 - z / lo if z < lo else 0.0)
        band = max(band, out)
        dev[k].append(z / Z - 1)
    rows = []
    # Largest deviation outside the band of the two experiments, at every
    # reference time T <= 3 of either; tolerance 10% (the unit test's).
    rows.append(("front_outside_band", band, 0.0, "Martin & Moyce 1952 / Koshizuka & Oka 1996",
                 band, 0.10))
    # RMS relative deviation from each experiment (T <= 3); tolerance 10%,
    # the bound for the front against one experiment.
    for k, name, src in ((0, "front_rms_mm", "Martin & Moyce 1952"),
                         (1, "front_rms_ko", "Koshizuka & Oka 1996")):
        d = np.array(dev[k])
        r = float(np.sqrt(np.mean(d ** 2))) if d.size else math.nan
        rows.append((name, r, 0.0, src, r, 0.10))
    return rows


def incline(f, a):
    """Block on a plane tilted by theta: centre-of-mass acceleration along
    the slope, fitted over the early sliding phase."""
    th = math.radians(a.angle)
    phi = math.radians(a.friction_angle)
    n = f["boundary/normal"][:].mean(axis=0)
    n /= np.linalg.norm(n)
    g = np.array([0.0, 0.0, -1.0])
    sdir = g - g.dot(n) * n
    sdir /= np.linalg.norm(sdir)
    ts, d = [], []
    x0 = None
    for t, x, v, p in states(f, 0.0):
        com = x.mean(axis=0)
        if x0 is None:
            x0 = com
        ts.append(t)
        d.append((com - x0).dot(sdir))
    ts, d = np.array(ts), np.array(d)
    # Fit d = d0 + v0 t + acc t^2 / 2 over a.fit_from <= t <= a.fit_to.
    sel = (ts >= a.fit_from) & (ts <= a.fit_to + 1e-9)
    c = np.polyfit(ts[sel], d[sel], 2)
    acc = float(2 * c[0])
    if a.free_slip:
        # Free slip: no shear on the plate, so only gravity acts along it:
        # g sin(theta) exactly. Tolerance 5%.
        ref, src, tol = G * math.sin(th), "g sin(theta) (free slip)", 0.05
    else:
        # Coulomb friction at the base (tau = p tan(phi) with c = 0):
        # g (sin(theta) - cos(theta) tan(phi)), a rigid block on a plane.
        # Tolerance 10%: the block also deforms, and the Cross model reaches
        # tau_y only at shear rates well above tau_y/mu0.
        ref, src, tol = G * (math.sin(th) - math.cos(th) * math.tan(phi)), \
            "g (sin(theta) - cos(theta) tan(phi)) (Coulomb block)", 0.10
    return [("com_acceleration", acc, ref, src, abs(acc / ref - 1), tol)]


def lube_runout(a):
    """Lube et al. 2005 (Phys. Rev. E 72, 041301), plane geometry:
    (L - L0)/L0 = 1.2 a for a <= 1.8 and 1.9 a^(2/3) for a >= 2.8. Returns
    the band (lo, hi) of the reference: one value in either regime, the two
    laws between them (their transition, where neither is claimed)."""
    if a <= 1.8:
        return 1.2 * a, 1.2 * a
    if a >= 2.8:
        return 1.9 * a ** (2 / 3), 1.9 * a ** (2 / 3)
    lo, hi = 1.2 * a, 1.9 * a ** (2 / 3)
    return min(lo, hi), max(lo, hi)


def lube_height(a):
    """Lube et al. 2005: H/L0 = a for a <= 1.15 (the top is not reached by
    the failure) and a^(2/5) above."""
    return a if a <= 1.15 else a ** 0.4


def column(f, a):
    """Granular column collapse (plane geometry), column L0 wide and a L0
    high at the left wall, final state of a run to rest. Run-out L = the
    farthest particle centre + dp/2 along x; final height H = the highest
    particle centre + dp/2 among the particles within L0/2 of the left wall
    (where the deposit is highest in both regimes)."""
    L0, asp, dp = a.column, a.aspect, a.dp
    x = f["run/final/position"][:]
    L = float(x[:, 0].max()) + 0.5 * dp
    near = x[:, 0] < 0.5 * L0
    H = float(x[near, 2].max()) + 0.5 * dp if near.any() else 0.0
    runout, height = (L - L0) / L0, H / L0
    # The deposit must stop short of the far wall of the tank (inner face:
    # the smallest x of the particles with normals towards -x, less dp/2); a
    # front within 2 dp of it is a run-out cut by the wall: error nan.
    right = f["boundary/normal"][:, 0] < -0.5
    bx = f["boundary/position"][:, 0][right]
    wall = float(bx.min()) - 0.5 * dp if bx.size else math.inf
    blocked = L > wall - 2 * dp
    # Run-out against Lube et al. 2005; error: the relative distance outside
    # the reference band (zero inside). Tolerance 30%: the prefactors 1.2 and
    # 1.9 are fits over several granular materials and depend on the
    # material (Lube et al.; Balmforth & Kerswell 2005 find the run-out
    # depends on the channel width too), and the plane SPH continuum with a
    # Mohr-Coulomb yield stress is not the experiments' grains; the exponent
    # of the tall regime is the sharper check (summarise.py).
    lo, hi = lube_runout(asp)
    err = runout / hi - 1 if runout > hi else (1 - runout / lo if runout < lo else 0.0)
    if blocked:
        err = math.nan
    ref = math.sqrt(lo * hi)
    rows = [("runout", runout, ref, "(L-L0)/L0: Lube et al. 2005" +
             (" (band of the two laws)" if lo < hi else ""), err, 0.30)]
    # Final height against Lube et al. 2005, tolerance 30% as the run-out.
    href = lube_height(asp)
    rows.append(("height", height, href, "H/L0: Lube et al. 2005", abs(height / href - 1), 0.30))
    return rows


def along_and_across(f, a, x, v):
    """Positions and velocities in the frame of the plate tilted by --angle:
    s along it (downhill), d the height above its surface, u the speed along."""
    th = math.radians(a.angle)
    e = np.array([math.cos(th), 0.0, -math.sin(th)])  # lsph_box_plate's +x, downhill
    n = np.array([math.sin(th), 0.0, math.cos(th)])  # its surface normal
    return x @ e, x @ n, v @ e


def middle(f, a, s, frac):
    """The particles in the middle 1/frac of the fluid's initial length."""
    th = math.radians(a.angle)
    s0 = f["fluid/position"][:] @ np.array([math.cos(th), 0.0, -math.sin(th)])
    lo, hi = float(s0.min()), float(s0.max())
    c, w = 0.5 * (lo + hi), (hi - lo) / frac
    return (s > c - 0.5 * w) & (s < c + 0.5 * w)


def l2_rel(u, ref, scale):
    return float(np.sqrt(np.mean((u - ref) ** 2)) / scale) if u.size else math.nan


def final_state(f):
    g = f["run/final"]
    return float(g.attrs["time"]), g["position"][:], g["velocity"][:]


def poiseuille(f, a):
    """Newtonian channel flow between the plates at d = 0 and d = L, driven
    by the body force F = g sin(theta) along them, from rest (Morris et al.
    1997, J. Comput. Phys. 136:214, eq 17): u(d, t) = F/(2 nu) d (L - d)
    - sum over odd n of 4 F L^2/(nu pi^3 n^3) sin(n pi d/L) exp(-n^2 pi^2 nu t/L^2)."""
    L = a.height
    rho = float(f["materials/density"][0])
    nu = float(f["materials/viscosity"][0]) / rho
    F = float(f["run"].attrs["gravity"]) * math.sin(math.radians(a.angle))
    umax = F * L * L / (8 * nu)
    t, x, v = final_state(f)
    s, d, u = along_and_across(f, a, x, v)

    def series(dd):
        ref = F / (2 * nu) * dd * (L - dd)
        for n in range(1, 400, 2):
            ref -= (4 * F * L * L / (nu * math.pi ** 3 * n ** 3) * np.sin(n * math.pi * dd / L)
                    * math.exp(-n * n * math.pi ** 2 * nu * t / (L * L)))
        return ref

    m3, m5 = middle(f, a, s, 3), middle(f, a, s, 5)
    e3 = l2_rel(u[m3], series(d[m3]), umax)
    e5 = l2_rel(u[m5], series(d[m5]), umax)
    # Profile: L2 over the particles of the middle third, relative to
    # u_max = F L^2/(8 nu), against the series at the final time. Tolerance
    # 5%: a first-order check at the finest spacing (L/dp = 40); Morris et
    # al. 1997 report agreement within 0.5% with their Laplacian viscosity,
    # this solver takes the divergence of the SPH stress (paper eqs 10, 23).
    rows = [("profile_l2", e3, 0.0, "Morris et al. 1997 series", e3, 0.05)]
    # End effect: the same L2 over the middle fifth differs from the middle
    # third's by less than 1% of u_max when the open ends do not reach the
    # measured section.
    rows.append(("end_effect", abs(e5 - e3), 0.0, "0 (middle fifth vs middle third)",
                 abs(e5 - e3), 0.01))
    return rows


def plug_fit(d, u, depth):
    """Least-squares fit of the Bingham shape u = A (2 zp d - d^2) for
    d < zp, A zp^2 above (d: distance from the wall, zp: thickness of the
    sheared layer) with A and zp free; returns zp."""
    best, zbest = math.inf, math.nan
    for zp in np.linspace(0.01 * depth, depth, 991):
        phi = np.where(d < zp, 2 * zp * d - d * d, zp * zp)
        A = float(phi @ u / (phi @ phi))
        r = float(np.sum((u - A * phi) ** 2))
        if r < best:
            best, zbest = r, float(zp)
    return zbest


def cross_profile(d, depth, tau0, mu_b, ratio, G):
    """The exact steady profile of the Cross law (rheology.h, m = 1) in the
    same layer: tau = G (depth - d) at distance d from the wall (depth: the
    half gap or the film depth), the shear rate from tau = tau0 x (1 + x/r)
    / (1 + x) with x = mu0 gdot / tau0, integrated from the wall."""
    zz = np.linspace(0.0, depth, 4001)
    sr = G * (depth - zz) / tau0  # tau / tau0
    x = 0.5 * ratio * ((sr - 1) + np.sqrt((1 - sr) ** 2 + 4 * sr / ratio))
    gdot = x * tau0 / (ratio * mu_b)
    uz = np.concatenate(([0.0], np.cumsum(0.5 * (gdot[1:] + gdot[:-1]) * np.diff(zz))))
    return np.interp(d, zz, uz), float(uz[-1])


def bingham_layer(f, a, d, depth, G, zp, label):
    """Rows of a sheared Bingham layer of thickness zp under a plug, depth
    the distance from the wall to the plug's middle (half gap) or its top
    (film); d maps the height above the lower plate to the distance from
    the wall that shears the particle."""
    mu_b = float(f["materials/viscosity"][0])
    tau0 = float(f["materials/cohesion"][0])
    ratio = float(f["run"].attrs["mu0_ratio"])
    up = G * zp * zp / (2 * mu_b)
    t, x, v = final_state(f)
    s, dd, u = along_and_across(f, a, x, v)
    dd = d(dd)
    m3 = middle(f, a, s, 3)

    def ref(z):
        return np.where(z < zp, G / (2 * mu_b) * (2 * zp * z - z * z), up)

    e3 = l2_rel(u[m3], ref(dd[m3]), up)
    rows = [("profile_l2", e3, 0.0, f"Bingham {label}", e3, 0.05)]
    # Tolerances: profile L2 (relative to the plug speed) 5%, as the
    # Newtonian channel; the plug's edge within one particle spacing (the
    # edge is fitted, the bins are dp apart); plug speed (the mean speed of
    # the particles inside the analytic plug) 5%.
    zfit = plug_fit(dd[m3], u[m3], depth)
    plug = depth - zfit
    rows.append(("plug_width", plug, depth - zp, f"plug {'half-width' if 'channel' in label else 'thickness'}: Bingham {label}",
                 abs(zfit - zp) / a.dp, 1.0))
    inside = m3 & (dd >= zp)
    sp = float(u[inside].mean()) if inside.any() else math.nan
    rows.append(("plug_speed", sp, up, f"G zp^2/(2 mu_B): Bingham {label}", abs(sp / up - 1), 0.05))
    # Steadiness: the plug speed of the snapshot nearest 0.8 t_end against
    # the final one; tolerance 2% (the run is long enough for a steady plug).
    snaps = [g for k, g in sorted(f["run/snapshots"].items())] if "snapshots" in f["run"] else []
    if snaps:
        g = min(snaps, key=lambda g: abs(g.attrs["time"] - 0.8 * t))
        s1, d1, u1 = along_and_across(f, a, g["position"][:], g["velocity"][:])
        d1 = d(d1)
        in1 = middle(f, a, s1, 3) & (d1 >= zp)
        sp1 = float(u1[in1].mean()) if in1.any() else math.nan
        drift = abs(sp / sp1 - 1)
        rows.append(("plug_speed_drift", drift, 0.0,
                     f"0 (plug speed at t = {g.attrs['time']:.3g} s vs {t:.3g} s)", drift, 0.02))
    # The regularisation alone: the exact steady Cross profile of this
    # mu0/mu_B (no SPH) against the Bingham one, plug speed; tolerance 1%.
    _, ucross = cross_profile(np.array([depth]), depth, tau0, mu_b, ratio, G)
    rows.append(("cross_plug_speed", ucross, up, f"exact Cross law, mu0/mu_B = {ratio:g}, vs Bingham",
                 abs(ucross / up - 1), 0.01))
    return rows


def bingham(f, a):
    """Bingham channel of half-width b = L/2, the plane Bingham Poiseuille
    solution (e.g. Bird, Dai & Yarusso 1983, Rev. Chem. Eng. 1:1): plug
    |y| <= y0 = tau0/G, G = rho g sin(theta),
    u = (G/2mu_B)[(b^2 - y^2) - 2 y0 (b - |y|)] outside, G (b - y0)^2/(2 mu_B)
    in the plug; with d = b - |y| the distance from the nearer plate the
    sheared layer is u = (G/2mu_B)(2 zp d - d^2), zp = b - y0."""
    b = 0.5 * a.height
    rho = float(f["materials/density"][0])
    tau0 = float(f["materials/cohesion"][0])
    G = rho * float(f["run"].attrs["gravity"]) * math.sin(math.radians(a.angle))
    return bingham_layer(f, a, lambda y: np.minimum(y, a.height - y), b, G, b - tau0 / G,
                         "channel")


def film(f, a):
    """Bingham film of depth H on a plate tilted by theta: plug above
    z_p = H - tau0/(rho g sin(theta)), u = (rho g sin(theta)/mu_B)(z_p z - z^2/2)
    below, rho g sin(theta) z_p^2/(2 mu_B) in the plug."""
    H = a.height
    rho = float(f["materials/density"][0])
    tau0 = float(f["materials/cohesion"][0])
    G = rho * float(f["run"].attrs["gravity"]) * math.sin(math.radians(a.angle))
    return bingham_layer(f, a, lambda z: z, H, G, H - tau0 / G, "film")


def flume(f, a):
    """Sand flume after Moriguchi et al. 2009 (lsph-case flume): the
    horizontal force of the flow on the measuring wall (the obstacle
    boundary), N/m in 2D, from /run/series/obstacle_force; also written as
    RUN.force.tsv (time, force, its 10 ms running mean) for the chart."""
    s = f["run/series"]
    t, fx = s["time"][:], s["obstacle_force"][:, 0]
    # The 10 ms running mean (centred): it keeps the impact (tens of ms
    # long) and drops the single-step acoustic spikes of the weakly
    # compressible scheme; the series is written every 1 ms (validate.sh).
    dt = float(np.median(np.diff(t))) if t.size > 1 else 1.0
    k = max(1, int(round(0.01 / dt)))
    w = np.ones(k)
    fs = np.convolve(fx, w, mode="same") / np.convolve(np.ones_like(fx), w, mode="same")
    tsv = os.path.splitext(a.run)[0] + ".force.tsv"
    with open(tsv, "w") as fp:
        fp.write("# time_s force_N_per_m force_10ms_mean_N_per_m\n")
        for row in zip(t, fx, fs):
            fp.write("%.5f\t%.6g\t%.6g\n" % row)
    i = int(np.argmax(fs))
    peak, tpeak = float(fs[i]), float(t[i])
    nan = math.nan
    # The measured peaks of Moriguchi et al. 2009 are given in their
    # figures only (no table or text value was found): the peak and its
    # time are reported, not judged; the trends are judged across runs by
    # summarise.py (friction below free slip, 55 above 45 degrees).
    src = "no measured value found (figures only)"
    rows = [("peak_force", peak, 0.0, f"N/m, 10 ms mean; x {a.flume_width:g} m = "
             f"{peak * a.flume_width:.4g} N; {src}", nan, nan),
            ("peak_time", tpeak, 0.0, f"s after the door opens; {src}", nan, nan)]
    # Plateau: the mean force over the last 0.1 s, against the earth
    # pressure of the deposit at rest against the wall. The wall is the
    # obstacle block, face x_w, back x_b, on the floor z_f, height H_w; the
    # deposit heights in front (h_f) and behind (h_b) are the highest fluid
    # particle (+ dp/2) within 3 dp of either face. A face of height H_w
    # under a deposit h carries K rho g (h H_w - H_w^2/2) (h >= H_w) or
    # K rho g h^2/2, with K between Rankine's active (1 - sin phi)/(1 +
    # sin phi) and 1 (hydrostatic: the Cross model keeps little deviatoric
    # stress at rest); the band is [K_a S_f - S_b, S_f - K_a S_b].
    # Reported, not judged (tolerance nan; the error column is the distance
    # outside the band over S_f): both slopes are steeper than phi, so the
    # mass left on the slope never comes to rest and keeps pushing the
    # deposit, and the band bounds a free-standing deposit only.
    plateau = float(fx[t >= t[-1] - 0.1].mean())
    dp, rho = a.dp, float(f["materials/density"][0])
    phi = math.radians(float(f["materials/friction_angle"][0]))
    ka = (1 - math.sin(phi)) / (1 + math.sin(phi))
    kind = f["boundary/kind"][:]
    bx = f["boundary/position"][:][kind == 1]
    xw, xb = float(bx[:, 0].min()) - 0.5 * dp, float(bx[:, 0].max()) + 0.5 * dp
    zf, hw = float(bx[:, 2].min()) - 0.5 * dp, float(bx[:, 2].max() - bx[:, 2].min()) + dp
    x = f["run/final/position"][:]

    def depth(sel):
        return float(x[sel, 2].max()) + 0.5 * dp - zf if sel.any() else 0.0

    def load(h):
        return rho * G * (h * hw - 0.5 * hw * hw if h >= hw else 0.5 * h * h)

    sf = load(depth((x[:, 0] < xw) & (x[:, 0] > xw - 3 * dp)))
    sb = load(depth((x[:, 0] > xb) & (x[:, 0] < xb + 3 * dp)))
    lo, hi = ka * sf - sb, sf - ka * sb
    err = (lo - plateau) / sf if plateau < lo else ((plateau - hi) / sf if plateau > hi else 0.0)
    if not sf > 0:
        err = nan
    rows.append(("plateau_force", plateau, hi, f"N/m, last 0.1 s; earth pressure of the deposit: "
                 f"band {lo:.4g}..{hi:.4g} (K_a = {ka:.3f} to 1)", err, nan))
    return rows


def impact(f, a):
    """Dam break of Lobovsky et al. 2014 (J. Fluids Struct. 48, 407): a
    column --column wide and --height (H) high in a tank --length long; the
    pressure on the downstream wall at the sensors P1 (3 mm above the floor)
    and P4 (80 mm), as p/(rho g H) against T = t sqrt(g/H) (the time axis of
    their figures; REFERENCES.md). The wall pressure is read off the fluid
    particles next to the wall: the mean pressure of those whose centre lies
    within 1.5 dp of the wall surface and within dp of the sensor's height,
    in every snapshot."""
    H, L, dp = a.height, a.length, a.dp
    rho0 = float(f["materials/density"][0])
    T, p1, p4 = [], [], []
    for t, x, v, p in states(f, 0.0):
        near = x[:, 0] >= L - 1.5 * dp
        vals = []
        for zs in (0.003, 0.080):
            sel = near & (np.abs(x[:, 2] - zs) <= dp)
            vals.append(float(p[sel].mean()) / (rho0 * G * H) if sel.any() else 0.0)
        T.append(t * math.sqrt(G / H))
        p1.append(vals[0])
        p4.append(vals[1])
    T, p1, p4 = np.array(T), np.array(p1), np.array(p4)
    rows = []
    # First rise at P1: the first snapshot with p > 0.1 rho g H, against
    # T = 2.43 (Lobovsky et al. 2014, H = 300 mm, as REFERENCES.md quotes
    # them). Tolerance 10%: the 2D dam break's front runs up to 8% ahead of
    # the experiments before it reaches the wall (case 2), and the snapshots
    # every 0.01 s resolve T to 0.06 (2.3%).
    hit = np.nonzero(p1 > 0.1)[0]
    rise = float(T[hit[0]]) if hit.size else math.nan
    rows.append(("impact_rise_p1", rise, 2.43, "Lobovsky et al. 2014, P1 first rise",
                 abs(rise / 2.43 - 1), 0.10))
    # Plateaus after the impact (the run-up has fallen back): the mean of
    # p/(rho g H) over 3.5 <= T <= 5.5 at P1 (0.59) and P4 (0.52), Lobovsky
    # et al. 2014. Peaks are not judged: they scatter widely between the
    # experiment's repetitions. Tolerance 15%: the plateau is a slowly varying
    # hydrostatic-like load that WCSPH resolves within its pressure noise
    # (2D tank: about 3% L2 at the coarsest spacing, case 1), widened for the
    # 2D idealisation of a 150 mm wide tank and the wall reading above.
    win = (T >= 3.5) & (T <= 5.5)
    for name, series, ref in (("impact_plateau_p1", p1, 0.59), ("impact_plateau_p4", p4, 0.52)):
        m = float(series[win].mean()) if win.any() else math.nan
        rows.append((name, m, ref, f"Lobovsky et al. 2014, {name[-2:].upper()} mean over T 3.5-5.5",
                     abs(m / ref - 1), 0.15))
    # The peak at P1 is reported (info), against the measured 2.84.
    pk = float(p1.max()) if p1.size else math.nan
    rows.append(("impact_peak_p1", pk, 2.84, "Lobovsky et al. 2014, P1 peak (scatters; not judged)",
                 abs(pk / 2.84 - 1), math.nan))
    if a.series:
        with open(a.series, "w") as fp:
            fp.write("# T=t*sqrt(g/H) p1/(rho g H) p4/(rho g H)\n")
            for row in zip(T, p1, p4):
                fp.write("%.5g %.5g %.5g\n" % row)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case", choices=["tank", "dam-break", "incline", "column", "poiseuille",
                                     "bingham", "film", "flume", "impact"])
    ap.add_argument("run")
    ap.add_argument("--dim", type=int, required=True)
    ap.add_argument("--dp", type=float, required=True)
    ap.add_argument("--options", required=True)
    ap.add_argument("--wall", type=float, required=True)
    ap.add_argument("--height", type=float, default=1.0)
    ap.add_argument("--column", type=float, default=0.5)
    ap.add_argument("--aspect", type=float, default=2.0)
    ap.add_argument("--angle", type=float, default=30.0)
    ap.add_argument("--friction-angle", type=float, default=0.0)
    ap.add_argument("--free-slip", action="store_true")
    ap.add_argument("--fit-from", type=float, default=0.0)
    ap.add_argument("--fit-to", type=float, default=1.0)
    ap.add_argument("--flume-width", type=float, default=0.5)
    ap.add_argument("--length", type=float, default=1.61)
    ap.add_argument("--series", help="impact: write the sensor pressures against time here")
    a = ap.parse_args()
    with h5py.File(a.run, "r") as f:
        rows = {"tank": tank, "dam-break": dam_break, "incline": incline,
                "column": column, "poiseuille": poiseuille, "bingham": bingham,
                "film": film, "flume": flume, "impact": impact}[a.case](f, a)
        steps = int(f["run"].attrs["steps"])
        npart = int(f["run/final/position"].shape[0])
    pps = npart * steps / a.wall if a.wall > 0 else math.nan
    for metric, value, ref, src, err, tol in rows:
        ok = "pass" if (not math.isnan(err) and err <= tol) else "fail"
        if math.isnan(tol):  # reported, not judged (no reference to judge it by)
            ok = "info"
        print(f"{a.case},{a.dim},{a.dp:g},{npart},{a.options},{metric},{value:.6g},{ref:.6g},"
              f"\"{src}\",{err:.6g},{tol:g},{ok},{a.wall:.2f},{steps},{pps:.4g}")


if __name__ == "__main__":
    sys.exit(main())
