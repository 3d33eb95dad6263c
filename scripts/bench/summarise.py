"""Summary of bench.csv (scripts/bench-pysph.sh): medians per configuration,
fits, and the data files the gnuplot scripts read.

    summarise.py BENCH.csv OUTDIR --threads N

Writes into OUTDIR:
  summary.tsv   one line per code, dimension and spacing (the timed runs at N
                threads): medians of steps, loop wall time, wall time per
                step, fluid particle-steps per second, max RSS, RSS per
                particle, front Z and its errors, CPU microseconds per fluid
                particle-step (user + system time of the whole process) and
                the CPU share (CPU time / (threads x elapsed), 1 on an idle
                machine); spread = (max - min) / median of the loop wall
                time when a configuration ran more than once
  viscous.tsv   the viscous runs (Newtonian, mu = 1 Pa s) on the largest case
                of each dimension, in summary.tsv's columns
  threads.tsv   the thread-scaling window: rate at 1 and at N threads, CPU
                share and CPU microseconds per particle-step of each
  memory.tsv    max RSS = base + slope x (fluid + wall particles), least
                squares per code and dimension
  speedup.txt   lsph over PySPH on the largest case of each dimension: per
                fluid particle-step (by loop wall time, and by CPU time), and
                to the same simulated time per CPU second (PySPH's CPU
                seconds over lsph's, whole process, all threads), for the
                inviscid and the viscous runs; the last line is
                speedup_vs_pysph_3d=X, the inviscid 3D case to the same
                simulated time per CPU second
  plot-CODE-DIM.dat  per series: fluid, wall per step, loop wall, |err_mm| %,
                |err_ko| %, total particles, RSS bytes per particle, a/dp
  fits.gp       gnuplot variables: cost slope and intercept per series
"""
import argparse
import csv
import math
import os
import statistics as st

CODES = ("lsph", "pysph")


def num(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return float("nan")


def med(rows, key):
    v = [num(r[key]) for r in rows if not math.isnan(num(r[key]))]
    return st.median(v) if v else float("nan")


def cpu_us(rows):
    """median CPU microseconds per fluid particle-step"""
    return st.median(num(r["cpu_s"]) / (int(r["fluid"]) * num(r["steps"])) * 1e6 for r in rows)


def fit(xs, ys):
    """least squares y = c + s x; (s, c) or NaNs with fewer than 2 points"""
    if len(xs) < 2 or len(set(xs)) < 2:
        return float("nan"), float("nan")
    mx, my = st.fmean(xs), st.fmean(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    s = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    return s, my - s * mx


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv")
    ap.add_argument("out")
    ap.add_argument("--threads", type=int, default=2)
    o = ap.parse_args()
    with open(o.csv) as f:
        rows = list(csv.DictReader(f))
    J = o.threads

    def group(kind, code, dim, n, j):
        return [r for r in rows if r["kind"] == kind and r["code"] == code and
                int(r["dim"]) == dim and int(r["n"]) == n and int(r["threads"]) == j]

    header = ("code\tdim\ta/dp\tfluid\twall\tsteps\tloop_wall_s\tspread_%\truns\t"
              "ms_per_step\tparticle_steps_per_s\tmax_rss_MiB\tbytes_per_particle\t"
              "T\tZ\terr_mm_%\terr_ko_%\tcpu_us_per_particle_step\tcpu_share\tcpu_s")

    def summarise(kind):
        """medians of the runs of a kind per code, dimension and spacing"""
        out, lines = {}, [header]
        for dim, n in sorted({(int(r["dim"]), int(r["n"])) for r in rows if r["kind"] == kind}):
            for code in CODES:
                g = group(kind, code, dim, n, J)
                if not g:
                    continue
                walls = [num(r["loop_wall_s"]) for r in g]
                m = {k: med(g, k) for k in ("steps", "loop_wall_s", "wall_per_step_s",
                                            "particle_steps_per_s", "max_rss_kib",
                                            "rss_bytes_per_particle", "T", "Z", "err_mm",
                                            "err_ko", "cpu_share", "cpu_s")}
                m["cpu_us"] = cpu_us(g)
                m["fluid"], m["wall"] = int(g[0]["fluid"]), int(g[0]["boundary"])
                spread = (max(walls) - min(walls)) / st.median(walls) * 100 if len(g) > 1 else float("nan")
                out[(code, dim, n)] = m
                lines.append("%s\t%d\t%d\t%d\t%d\t%d\t%.1f\t%s\t%d\t%.3f\t%.3g\t%.0f\t%.0f\t%.3f\t%.3f"
                             "\t%+.1f\t%+.1f\t%.2f\t%.2f\t%.1f" % (
                    code, dim, n, m["fluid"], m["wall"], m["steps"], m["loop_wall_s"],
                    "-" if math.isnan(spread) else "%.0f" % spread, len(g),
                    m["wall_per_step_s"] * 1e3, m["particle_steps_per_s"], m["max_rss_kib"] / 1024,
                    m["rss_bytes_per_particle"], m["T"], m["Z"], m["err_mm"] * 100,
                    m["err_ko"] * 100, m["cpu_us"], m["cpu_share"], m["cpu_s"]))
        return out, lines

    summ, lines = summarise("run")
    visc, vlines = summarise("viscous")
    with open(os.path.join(o.out, "viscous.tsv"), "w") as f:
        f.write("\n".join(vlines) + "\n")
    with open(os.path.join(o.out, "summary.tsv"), "w") as f:
        f.write("\n".join(lines) + "\n")

    # thread scaling
    tl = ["code\tdim\ta/dp\tsim_time_s\trate_1_thread\trate_%d_threads\tspeedup\tefficiency\t"
          "cpu_share_1\tcpu_share_%d\tcpu_us_1\tcpu_us_%d" % (J, J, J)]
    for dim, n in sorted({(int(r["dim"]), int(r["n"])) for r in rows if r["kind"] == "threads"}):
        for code in CODES:
            g1, gJ = group("threads", code, dim, n, 1), group("threads", code, dim, n, J)
            if not g1 or not gJ:
                continue
            r1, rJ = med(g1, "particle_steps_per_s"), med(gJ, "particle_steps_per_s")
            tl.append("%s\t%d\t%d\t%.4g\t%.3g\t%.3g\t%.2f\t%.0f%%\t%.2f\t%.2f\t%.2f\t%.2f" % (
                code, dim, n, num(g1[0]["sim_time_s"]), r1, rJ, rJ / r1, 100 * rJ / r1 / J,
                med(g1, "cpu_share"), med(gJ, "cpu_share"), cpu_us(g1), cpu_us(gJ)))
    with open(os.path.join(o.out, "threads.tsv"), "w") as f:
        f.write("\n".join(tl) + "\n")

    # plot data, cost fits, memory fits
    fits, mem = [], ["code\tdim\tbytes_per_particle\tbase_MiB"]
    for code in CODES:
        for dim in (2, 3):
            keys = sorted(n for (c, d, n) in summ if c == code and d == dim)
            with open(os.path.join(o.out, "plot-%s-%d.dat" % (code, dim)), "w") as f:
                f.write("# fluid wall_per_step_s loop_wall_s |err_mm|_% |err_ko|_% particles "
                        "rss_bytes_per_particle a/dp\n")
                for n in keys:
                    m = summ[(code, dim, n)]
                    f.write("%d %.6g %.4g %.3f %.3f %d %.1f %d\n" % (
                        m["fluid"], m["wall_per_step_s"], m["loop_wall_s"], abs(m["err_mm"]) * 100,
                        abs(m["err_ko"]) * 100, m["fluid"] + m["wall"], m["rss_bytes_per_particle"], n))
                if not keys:   # gnuplot needs a point; this one is off every chart
                    f.write("NaN NaN NaN NaN NaN NaN NaN NaN\n")
            xs = [math.log10(summ[(code, dim, n)]["fluid"]) for n in keys]
            ys = [math.log10(summ[(code, dim, n)]["wall_per_step_s"]) for n in keys]
            s, c = fit(xs, ys)
            ok = 0 if math.isnan(s) else 1
            fits.append("ok_%s_%d = %d\ns_%s_%d = %.6g\nc_%s_%d = %.6g\n" % (
                code, dim, ok, code, dim, 0 if not ok else s, code, dim, 0 if not ok else c))
            ms, mc = fit([summ[(code, dim, n)]["fluid"] + summ[(code, dim, n)]["wall"] for n in keys],
                         [summ[(code, dim, n)]["max_rss_kib"] * 1024 for n in keys])
            if not math.isnan(ms):
                mem.append("%s\t%d\t%.0f\t%.0f" % (code, dim, ms, mc / 2 ** 20))
    with open(os.path.join(o.out, "fits.gp"), "w") as f:
        f.write("".join(fits))
    with open(os.path.join(o.out, "memory.tsv"), "w") as f:
        f.write("\n".join(mem) + "\n")

    # speedups on the largest case of each dimension (3D last)
    def largest(table, dim):
        ns = [n for (c, d, n) in table if d == dim and c == "lsph" and ("pysph", d, n) in table]
        return max(ns) if ns else None

    with open(os.path.join(o.out, "speedup.txt"), "w") as f:
        head = None
        for dim in (2, 3):
            n = largest(summ, dim)
            if n is None:
                continue
            L, P = summ[("lsph", dim, n)], summ[("pysph", dim, n)]
            f.write("# %dD, a/dp = %d, %d threads, lsph over PySPH: _per_step, fluid particle-steps\n"
                    "# per second of the loop; _per_step_cpu, per CPU second (whole process, all\n"
                    "# threads); _viscous, mu = 1 Pa s; no suffix: PySPH's CPU seconds over lsph's\n"
                    "# to the same simulated time (steps %d and %d)\n" % (dim, n, J, L["steps"], P["steps"]))
            f.write("speedup_vs_pysph_%dd_per_step=%.3g\n" % (
                dim, L["particle_steps_per_s"] / P["particle_steps_per_s"]))
            f.write("speedup_vs_pysph_%dd_per_step_cpu=%.3g\n" % (dim, P["cpu_us"] / L["cpu_us"]))
            nv = largest(visc, dim)
            if nv is not None:
                LV, PV = visc[("lsph", dim, nv)], visc[("pysph", dim, nv)]
                f.write("speedup_vs_pysph_%dd_viscous=%.3g\n" % (dim, PV["cpu_s"] / LV["cpu_s"]))
            line = "speedup_vs_pysph_%dd=%.3g\n" % (dim, P["cpu_s"] / L["cpu_s"])
            if dim == 3:
                head = line
            else:
                f.write(line)
        f.write(head if head else "speedup_vs_pysph_3d=nan\n")


if __name__ == "__main__":
    main()
