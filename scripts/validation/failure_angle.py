#!/usr/bin/python3
"""The failure plane of a 2D column collapse (docs/validation.md, rung 8,
"The failure angle"): the column stands against the left wall at x = 0 on
the floor z = 0, L0 wide. The static wedge is, by --measure,
  plastic       the particles whose accumulated plastic shear strain
                (the elasto-plastic model's plastic_shear_strain) is below
                THRESHOLD (default; a dilating mass moves its wedge too, so
                displacement does not tell it there), or
  displacement  those that have moved less than THRESHOLD x dp since t = 0;
its upper boundary is the failure plane. For each vertical strip of width
dp over the column's width, the top (at t = 0) of the static particles in
it; the strips whose top lies inside the column (above the floor by 2 dp,
below the column's top by 2 dp) are fitted with a straight line (least
squares), and its angle from the horizontal is the failure angle.
Rankine's active plane is at 45 + phi/2 degrees.

    failure_angle.py RUN.h5 [--time T] [--measure plastic|displacement] [--threshold F]...

With --time T the snapshot nearest T (default: the final state). Prints
one line a threshold: threshold, time, angle (degrees), the line's
foot on the floor (x where it meets z = 0, m), the strips fitted."""
import argparse
import math
import sys

import h5py
import numpy as np


def state(h, t):
    """The group of the final state, or of the snapshot nearest t."""
    if t is None:
        return h["run/final"]
    snaps = h["run/snapshots"]
    return snaps[min(snaps, key=lambda k: abs(snaps[k].attrs["time"] - t))]


def angle(x0, z0, static, dp):
    """The fitted failure line of the static particles."""
    L0, H = x0.max() + 0.5 * dp, z0.max() + 0.5 * dp
    xs, zs = [], []
    for k in range(int(round(L0 / dp))):
        a, b = k * dp, (k + 1) * dp
        sel = static & (x0 >= a) & (x0 < b)
        if not sel.any():
            continue
        top = z0[sel].max()
        if 2 * dp < top < H - 2 * dp:
            xs.append(0.5 * (a + b))
            zs.append(top)
    if len(xs) < 3:
        return math.nan, math.nan, len(xs)
    slope, icpt = np.polyfit(xs, zs, 1)
    return math.degrees(math.atan(-slope)), -icpt / slope if slope else math.nan, len(xs)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("--time", type=float)
    ap.add_argument("--measure", choices=("plastic", "displacement"), default="plastic")
    ap.add_argument("--threshold", type=float, action="append")
    a = ap.parse_args()
    with h5py.File(a.run, "r") as h:
        dp = float(h.attrs["spacing"])
        p0 = h["fluid/position"][:]
        g = state(h, a.time)
        t, p = float(g.attrs.get("time", math.nan)), g["position"][:]
        if a.measure == "plastic":
            if "plastic_shear_strain" not in g:
                sys.exit("failure_angle: %s: no plastic_shear_strain (not an elasto-plastic "
                         "run, or written before it): use --measure displacement" % a.run)
            gp = g["plastic_shear_strain"][:]
    if p0.shape[1] != 3 or np.ptp(p0[:, 1]) > 0:
        sys.exit("failure_angle: %s: not a 2D run (x, z)" % a.run)
    moved = np.hypot(p[:, 0] - p0[:, 0], p[:, 2] - p0[:, 2]) / dp
    unit = "dp" if a.measure == "displacement" else "(plastic shear strain)"
    for thr in a.threshold or ([0.5] if a.measure == "displacement" else [0.1, 0.25, 0.5]):
        static = moved < thr if a.measure == "displacement" else gp < thr
        ang, foot, n = angle(p0[:, 0], p0[:, 2], static, dp)
        print("%s < %g %s\tt %.4g s\tangle %.1f deg\tfoot %.4g m\tstrips %d" %
              (a.measure, thr, unit, t, ang, foot, n))


if __name__ == "__main__":
    main()
