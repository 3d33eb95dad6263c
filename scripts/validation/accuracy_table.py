#!/usr/bin/python3
"""Write the dry run's accuracy table (libcore/run/accuracy_table.h, read by
libcore/run/accuracy.c) from the validation ladder's results.csv, the one
that gives docs/validation.md its generated results table.

Usage: accuracy_table.py RESULTS.csv OUT.h [--date YYYY-MM-DD]

The rows: case column, 2D, options cubic/a=A (the defaults: cubic kernel,
friction walls) with A <= 1.8 (Lube et al. 2005's short regime, a release
wider than it is thick), metric runout, every spacing present; each with
lsph's (L - L0)/L0 as results.csv holds it, the reference (Lube et al.'s
1.2 a) and the particles across the column height, H0/dp = A L0/dp. The
date cited in each row's source is the ladder's, by default the day (UTC)
results.csv was last written. scripts/validate.sh --update-doc runs this;
tests/unit/test_accuracy.c checks the table against the doc's.
"""
import argparse
import csv
import datetime
import math
import os
import re
import sys

L0 = 0.1  # the column's width, m (scripts/validate.sh, case 4)
SHORT = 1.8  # the short regime's largest aspect ratio (Lube et al. 2005)

HEADER = """\
/* The validation ladder's run-out accuracy against resolution, for the dry
 * run's table (libcore/run/accuracy.c includes this file, and only it).
 *
 * GENERATED: do not edit by hand. scripts/validate.sh --update-doc writes it
 * (scripts/validation/accuracy_table.py RESULTS.csv THIS_FILE) from the
 * results.csv that also writes docs/validation.md's results table, and
 * tests/unit/test_accuracy.c fails when the two disagree.
 *
 * The granular column collapse of docs/validation.md (case 4: L0 = 0.1 m,
 * H0 = a L0, 2D, cubic kernel, friction walls, Cross model of c = 0,
 * phi = 30 deg, mu_B = 1 Pa s, run until rest), its `runout` rows of the
 * results table: lsph's (L - L0)/L0 and Lube et al. 2005's 1.2 a. The short
 * regime only (a <= 1.8): a landslide release is far wider than it is thick.
 * Particles across = H0/dp = a L0/dp. A series' rows run coarse to fine. */
"""


def number(v):
    """A C literal for v: its shortest repr (exactly the double results.csv
    gave)."""
    return repr(float(v))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("csv")
    ap.add_argument("out")
    ap.add_argument("--date", help="the ladder's date (default: results.csv's, UTC)")
    a = ap.parse_args()
    date = a.date or datetime.datetime.fromtimestamp(
        os.path.getmtime(a.csv), datetime.timezone.utc).date().isoformat()
    if not re.fullmatch(r"\d{4}-\d{2}-\d{2}", date):
        sys.exit(f"accuracy_table: --date {date}: not YYYY-MM-DD")
    rows = {}
    with open(a.csv) as fp:
        for r in csv.DictReader(fp):
            parts = r["options"].split("/")
            if (r["case"] != "column" or int(r["dim"]) != 2 or r["metric"] != "runout"
                    or len(parts) != 2 or parts[0] != "cubic" or not parts[1].startswith("a=")):
                continue
            asp, dp, value = float(parts[1][2:]), float(r["dp"]), float(r["value"])
            if asp > SHORT:
                continue
            if not (math.isfinite(value) and math.isfinite(float(r["reference"]))):
                sys.exit(f"accuracy_table: {a.csv}: {r['options']} at dp = {r['dp']}: "
                         f"run-out {r['value']}, reference {r['reference']}")
            if (asp, dp) in rows:
                sys.exit(f"accuracy_table: {a.csv}: {r['options']} at dp = {r['dp']} twice")
            rows[(asp, dp)] = r
    if not rows:
        sys.exit(f"accuracy_table: {a.csv}: no column runout rows (cubic, a <= {SHORT}); "
                 f"{a.out} left as it is")
    lines = [HEADER,
             f'#define LADDER "docs/validation.md, results table, case column; ladder of {date}"',
             "static const lsph_accuracy_row table[] = {"]
    for (asp, dp), r in sorted(rows.items(), key=lambda kv: (kv[0][0], -kv[0][1])):
        n = asp * L0 / dp
        across = str(round(n)) if abs(n - round(n)) < 1e-6 * n else f"{n:.6g}"
        lines.append(f'    {{"column a={asp:g}", {across}, {number(r["dp"])}, '
                     f'{number(r["value"])}, {number(r["reference"])}, '
                     f'LADDER " (dp = {dp:g}, {r["options"]})"}},')
    lines.append("};")
    with open(a.out, "w") as fp:
        fp.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
