#!/usr/bin/python3
"""Summarise the validation CSV: the table, convergence orders, the cheapest
run meeting each tolerance, chart data (error against wall time with the
Pareto front) and the verdict on the finest default runs.

Usage: summarise.py RESULTS.csv OUTDIR [--elapsed S] [--doc docs/validation.md]
Writes OUTDIR/summary.md, chart-CASE.tsv, pareto-CASE.tsv, chart-CASE.title,
flume-force.tsv (the sand flume's force histories) and verdict ('pass' or
'fail'); rows marked 'info' (no reference to judge them by) are reported,
not judged. With --doc, the text between the markers
'<!-- generated: begin -->' and '<!-- generated: end -->' of that file is
replaced by summary.md.
"""
import argparse
import csv
import math
import os
import re
from collections import defaultdict

import numpy as np

# The metric each case's chart shows.
CHART = {"tank": "pressure_l2", "dam-break": "front_outside_band", "incline": "com_acceleration",
         "poiseuille": "profile_l2", "bingham": "profile_l2", "film": "profile_l2"}
TITLE = {"tank": "Hydrostatic tank: pressure L2 error",
         "dam-break": "Dam break: front outside the band of the two experiments",
         "incline": "Block on a 30 deg incline: error of the COM acceleration",
         "poiseuille": "Newtonian Poiseuille flow: profile L2 error",
         "bingham": "Bingham Poiseuille flow: profile L2 error",
         "film": "Bingham film on an 80 deg incline: profile L2 error"}
FLOOR = 1e-4  # errors of 0 are drawn at this value on the log axis
# Granular column collapse: the runs of one spacing and options differ by the
# aspect ratio, written "/a=A" in their options; the power-law fits over them
# are added as rows of the table (marked derived: no run of their own).
# (metric, aspects, reference exponent, tolerance, source)
COLUMN_FITS = (
    # Tall regime, Lube et al. 2005: (L - L0)/L0 ~ a^(2/3) for a >= 2.8.
    # Tolerance 0.15: published exponents of plane collapses spread from
    # about 0.65 (narrow slots) to about 0.9 (wide channels; Balmforth &
    # Kerswell 2005); 0.15 is a little over half that spread and still
    # separates 2/3 from the short regime's linear law.
    ("runout_exponent_tall", lambda a: a >= 2.8, 2 / 3, 0.15,
     "n of (L-L0)/L0 ~ a^n over a >= 2.8: 2/3, Lube et al. 2005"),
    # Short regime, Lube et al. 2005: (L - L0)/L0 = 1.2 a for a <= 1.8, an
    # exponent of 1. Tolerance 0.2, wider than the tall regime's: the fit
    # spans a factor of 3 in a only and the shortest column is 4 particles
    # high at the coarsest spacing; 1 - 0.2 still lies above 2/3 + 0.1.
    ("runout_exponent_short", lambda a: a <= 1.8, 1.0, 0.2,
     "n of (L-L0)/L0 ~ a^n over a <= 1.8: 1, Lube et al. 2005"),
)
BEGIN, END = "<!-- generated: begin -->", "<!-- generated: end -->"


def is_default(opts):
    """Cubic kernel, friction walls, the stress form of the viscous force
    (not 'morris'), lsph-run's artificial viscosity (not the dam break's
    'fixed-av') and, where given, lsph-run's default mu0/mu_B = 1e3
    (options 'mu0-1e2' etc. of the Bingham cases)."""
    mu0 = [o for o in opts.split("/") if o.startswith("mu0-")]
    return (opts.split("/")[0] == "cubic" and "free-slip" not in opts
            and not {"morris", "fixed-av"} & set(opts.split("/"))
            and all(o == "mu0-1e3" for o in mu0))


def fmt(v):
    v = float(v)
    if v == 0:
        return "0"
    return f"{v:.3g}"


def split_aspect(opts):
    """('cubic', 2.0) from 'cubic/a=2'; (opts, None) without an aspect."""
    parts = opts.split("/")
    rest = [p for p in parts if not p.startswith("a=")]
    asp = [float(p[2:]) for p in parts if p.startswith("a=")]
    return "/".join(rest), (asp[0] if asp else None)


def column_fits(rows):
    """The run-out exponents of the column collapse per dimension, spacing and
    options (least-squares slope of log run-out against log a): derived rows."""
    groups = defaultdict(list)
    for r in rows:
        if r["case"] == "column" and r["metric"] == "runout":
            base, asp = split_aspect(r["options"])
            if asp is not None and r["value"] > 0:
                groups[(r["dim"], r["dp"], base)].append((asp, r))
    out = []
    # coarse to fine, as the table
    for (dim, dp, base), g in sorted(groups.items(), key=lambda kv: (kv[0][0], -kv[0][1])):
        for metric, regime, ref, tol, src in COLUMN_FITS:
            sel = sorted((asp, r) for asp, r in g if regime(asp))
            if len(sel) < 2:
                continue
            la = np.log([asp for asp, _ in sel])
            lr = np.log([r["value"] for _, r in sel])
            n = float(np.polyfit(la, lr, 1)[0])
            err = abs(n - ref)
            wall = sum(r["wall_s"] for _, r in sel)
            steps = sum(r["steps"] for _, r in sel)
            psteps = sum(r["steps"] * r["particles"] for _, r in sel)
            out.append({"case": "column", "dim": dim, "dp": dp,
                        "particles": max(r["particles"] for _, r in sel), "options": base,
                        "metric": metric, "value": n, "reference": ref,
                        "source": src + f" ({len(sel)} runs)", "error": err,
                        "tolerance": tol, "pass": "pass" if err <= tol else "fail",
                        "wall_s": wall, "steps": steps,
                        "particle_steps_per_s": psteps / wall if wall > 0 else math.nan,
                        "derived": True})
    return out


def write_column_chart(rows, out, model=None):
    """OUTDIR/column-runout.tsv: one block per spacing of the default runs,
    'a runout height'; with model (an options prefix, 'elastoplastic': the
    rung-8 runs), OUTDIR/column-runout-MODEL.tsv of that model's runs.
    Nothing when no such column run is there."""
    pts = defaultdict(list)
    for r in rows:
        if r["case"] != "column" or r.get("derived"):
            continue
        if not (r["options"].split("/")[0] == model if model else is_default(r["options"])):
            continue
        base, asp = split_aspect(r["options"])
        if asp is not None:
            pts[r["dp"]].append((asp, r["metric"], r["value"]))
    path = os.path.join(out, "column-runout%s.tsv" % ("-" + model if model else ""))
    if not pts:
        if os.path.exists(path):
            os.remove(path)
        return
    with open(path, "w") as fp:
        for i, dp in enumerate(sorted(pts, reverse=True)):
            fp.write(("\n\n" if i else "") + f"# dp {dp:.4g}: a runout height\n")
            for asp in sorted({p[0] for p in pts[dp]}):
                v = {m: val for a_, m, val in pts[dp] if a_ == asp}
                fp.write(f"{asp:g}\t{v.get('runout', math.nan):.6g}"
                         f"\t{v.get('height', math.nan):.6g}\n")


def flume_trends(rows):
    """The sand flume's trends (Moriguchi et al. 2009; the seed paper's
    section 3, Fig. 6), across the runs of one spacing and kernel, options
    'KERNEL/friction|free-slip/ANGLEdeg': derived rows. Friction at the
    base lowers the peak impact force (the friction run's peak below the
    free-slip run's at the same angle), and the steeper flume gives the
    larger peak (55 over 45 degrees: the sand reaches the wall faster).
    Each is judged by its sign alone (tolerance 0 on the excess)."""
    peaks = {}
    for r in rows:
        if r["case"] == "flume" and r["metric"] == "peak_force":
            parts = r["options"].split("/")
            if len(parts) == 3 and parts[2].endswith("deg"):
                peaks[(r["dim"], r["dp"], parts[0], parts[1], parts[2])] = r

    def derived(a, b, opts, metric, ratio, err, src):
        wall = a["wall_s"] + b["wall_s"]
        return {"case": "flume", "dim": a["dim"], "dp": a["dp"],
                "particles": a["particles"], "options": opts, "metric": metric,
                "value": ratio, "reference": 1.0, "source": src, "error": err,
                "tolerance": 0.0, "pass": "pass" if err <= 0 else "fail", "wall_s": wall,
                "steps": a["steps"] + b["steps"],
                "particle_steps_per_s": (a["steps"] + b["steps"]) * a["particles"] / wall
                if wall > 0 else math.nan, "derived": True}

    out = []
    for (dim, dp, k, bc, ang), r in sorted(peaks.items(), key=lambda kv: (kv[0][0], -kv[0][1])):
        free = peaks.get((dim, dp, k, "free-slip", ang))
        if bc == "friction" and free:
            ratio = r["value"] / free["value"]
            out.append(derived(r, free, f"{k}/friction/{ang}", "peak_friction_over_free_slip",
                               ratio, max(ratio - 1, 0.0),
                               "below 1: friction lowers the peak, seed paper section 3 (Fig. 6)"))
        steep = peaks.get((dim, dp, k, bc, "55deg"))
        if ang == "45deg" and steep:
            ratio = steep["value"] / r["value"]
            out.append(derived(steep, r, f"{k}/{bc}", "peak_55_over_45", ratio,
                               max(1 - ratio, 0.0),
                               "above 1: the steeper flume, the faster sand, the larger peak"))
    return out


def write_flume_chart(rows, out):
    """OUTDIR/flume-force.tsv: the force histories (RUNS/flume-2d-DP-OPTIONS
    .force.tsv, written by measure.py) of the finest cubic runs, one block
    per run headed '# ANGLEdeg/BOUNDARY dp DP'; nothing when no flume run is there."""
    runs = [r for r in rows if r["case"] == "flume" and r["metric"] == "peak_force"
            and r["options"].startswith("cubic/")]
    path = os.path.join(out, "flume-force.tsv")
    if os.path.exists(path):
        os.remove(path)
    if not runs:
        return
    dp = min(r["dp"] for r in runs)
    blocks = []
    for r in sorted((r for r in runs if r["dp"] == dp), key=lambda r: r["options"]):
        src = os.path.join(out, "runs", f"flume-2d-{dp:g}-{r['options'].replace('/', '-')}.force.tsv")
        if os.path.exists(src):
            _, bc, ang = r["options"].split("/")
            blocks.append((f"{ang}/{bc}", open(src).read()))
    if blocks:
        with open(path, "w") as fp:
            for i, (title, text) in enumerate(blocks):
                fp.write(("\n\n" if i else "") + f"# {title} dp {dp:g}\n" + text)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv")
    ap.add_argument("out")
    ap.add_argument("--elapsed", type=float, default=math.nan)
    ap.add_argument("--doc")
    a = ap.parse_args()
    with open(a.csv) as fp:
        rows = list(csv.DictReader(fp))
    for r in rows:
        for k in ("dp", "value", "reference", "error", "tolerance", "wall_s",
                  "particle_steps_per_s"):
            r[k] = float(r[k])
        for k in ("dim", "particles", "steps"):
            r[k] = int(r[k])
    runs = {(r["case"], r["dim"], r["dp"], r["options"]): r for r in rows}
    rows += column_fits(rows)
    rows += flume_trends(rows)
    write_column_chart(rows, a.out)
    write_column_chart(rows, a.out, "elastoplastic")
    write_flume_chart(rows, a.out)
    md = []
    total = sum(r["wall_s"] for r in runs.values())
    md.append(f"{len(runs)} runs, "
              f"{total:.0f} s of lsph-run wall time"
              + (f", {a.elapsed:.0f} s for the whole script" if not math.isnan(a.elapsed) else "")
              + ". Cost: wall time of lsph-run (s), steps, and fluid particle-steps per second.")
    md.append("")
    md.append("| case | dim | dp (m) | options | metric | reference (source) | lsph | error "
              "| tolerance | result | wall (s) | steps | particle-steps/s |")
    md.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        ref = r["source"] if r["reference"] == 0 else f"{fmt(r['reference'])}: {r['source']}"
        md.append(f"| {r['case']} | {r['dim']}D | {r['dp']:.4g} | {r['options']} | {r['metric']} "
                  f"| {ref} | {fmt(r['value'])} | {fmt(r['error'])} | {fmt(r['tolerance'])} "
                  f"| {r['pass']} | {r['wall_s']:.1f} | {r['steps']} "
                  f"| {r['particle_steps_per_s']:.3g} |")
    md.append("")

    # Convergence: least-squares slope of log(error) against log(dp).
    groups = defaultdict(list)
    for r in rows:
        groups[(r["case"], r["dim"], r["metric"], r["options"])].append(r)
    md.append("Observed convergence order p (error ~ dp^p, least-squares fit over the "
              "spacings; n/a where an error is 0 or fewer than three spacings ran):")
    md.append("")
    md.append("| case | dim | metric | options | errors, coarse to fine | p |")
    md.append("|---|---|---|---|---|---|")
    for (case, dim, metric, opts), g in groups.items():
        g = sorted(g, key=lambda r: -r["dp"])
        e = np.array([r["error"] for r in g])
        d = np.array([r["dp"] for r in g])
        p = "n/a"
        if len(g) >= 3 and np.all(e > 0):
            p = f"{np.polyfit(np.log(d), np.log(e), 1)[0]:.2f}"
        md.append(f"| {case} | {dim}D | {metric} | {opts} | {', '.join(fmt(x) for x in e)} | {p} |")
    md.append("")

    # The cheapest run meeting each tolerance.
    md.append("Cheapest run meeting each tolerance (per case, dimension, metric and "
              "options; 'none' where no spacing does):")
    md.append("")
    md.append("| case | dim | metric | options | tolerance | spacing | wall (s) |")
    md.append("|---|---|---|---|---|---|---|")
    for (case, dim, metric, opts), g in groups.items():
        if all(r["pass"] == "info" for r in g):  # reported, not judged
            continue
        ok = sorted((r for r in g if r["pass"] == "pass"), key=lambda r: r["wall_s"])
        tol = fmt(g[0]["tolerance"])
        if ok:
            md.append(f"| {case} | {dim}D | {metric} | {opts} | {tol} | dp = {ok[0]['dp']:.4g} "
                      f"| {ok[0]['wall_s']:.1f} |")
        else:
            md.append(f"| {case} | {dim}D | {metric} | {opts} | {tol} | none | |")
    md.append("")

    # Verdict: every metric of the finest spacing with the default options.
    verdict, failed = "pass", []
    for (case, dim, metric, opts), g in groups.items():
        if not is_default(opts) or all(r["pass"] == "info" for r in g):
            continue
        fine = min(g, key=lambda r: r["dp"])
        if fine["pass"] != "pass":
            verdict = "fail"
            at = f" {opts}" if split_aspect(opts)[1] is not None else ""  # column: the aspect
            failed.append(f"{case} {dim}D {metric}{at} at dp = {fine['dp']:.4g}")
    md.append("Verdict (every metric of the finest spacing with the default options, cubic "
              f"kernel and friction walls): **{verdict}**"
              + (" (missed: " + "; ".join(failed) + ")" if failed else "") + ".")
    md.append("")
    with open(os.path.join(a.out, "verdict"), "w") as fp:
        fp.write(verdict + "\n")

    # Chart data: one block per dimension; the Pareto front per dimension.
    for case, metric in CHART.items():
        pts = [r for r in rows if r["case"] == case and r["metric"] == metric]
        if not pts:
            continue
        with open(os.path.join(a.out, f"chart-{case}.title"), "w") as fp:
            fp.write(TITLE[case] + "\n")
        with open(os.path.join(a.out, f"chart-{case}.tsv"), "w") as cf, \
                open(os.path.join(a.out, f"pareto-{case}.tsv"), "w") as pf:
            for dim in (2, 3):
                sel = sorted((r for r in pts if r["dim"] == dim), key=lambda r: r["wall_s"])
                cf.write(f"# {dim}D: wall_s error label default wendland\n")
                pf.write(f"# {dim}D Pareto front: wall_s error\n")
                best = math.inf
                for r in sel:
                    e = max(r["error"], FLOOR)
                    cf.write(f"{r['wall_s']:.3f}\t{e:.6g}\t\"dp {r['dp']:.3g} {r['options']}\""
                             f"\t{1 if is_default(r['options']) else 0}"
                             f"\t{0 if r['options'].startswith('cubic') else 1}\n")
                    if e < best:
                        best = e
                        pf.write(f"{r['wall_s']:.3f}\t{e:.6g}\n")
                if not sel:  # keep two blocks so that the chart's indices hold
                    cf.write("nan\tnan\t\"\"\t0\t0\n")
                    pf.write("nan\tnan\n")
                cf.write("\n\n")
                pf.write("\n\n")
    text = "\n".join(md)
    with open(os.path.join(a.out, "summary.md"), "w") as fp:
        fp.write(text)
    if a.doc:
        doc = open(a.doc).read()
        pat = re.compile(re.escape(BEGIN) + ".*?" + re.escape(END), re.S)
        if not pat.search(doc):
            raise SystemExit(f"summarise: no generated markers in {a.doc}")
        doc = pat.sub(lambda m: BEGIN + "\n" + text + "\n" + END, doc)
        with open(a.doc, "w") as fp:
            fp.write(doc)


if __name__ == "__main__":
    main()
