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

#define LADDER "docs/validation.md, results table, case column; ladder of 2026-12-14"
static const lsph_accuracy_row table[] = {
    {"column a=0.5", 4, 0.0125, 0.610973, 0.6, LADDER " (dp = 0.0125, cubic/a=0.5)"},
    {"column a=0.5", 8, 0.00625, 0.552314, 0.6, LADDER " (dp = 0.00625, cubic/a=0.5)"},
    {"column a=0.5", 16, 0.003125, 0.539811, 0.6, LADDER " (dp = 0.003125, cubic/a=0.5)"},
    {"column a=1", 8, 0.0125, 1.27646, 1.2, LADDER " (dp = 0.0125, cubic/a=1)"},
    {"column a=1", 16, 0.00625, 1.21668, 1.2, LADDER " (dp = 0.00625, cubic/a=1)"},
    {"column a=1", 32, 0.003125, 1.20892, 1.2, LADDER " (dp = 0.003125, cubic/a=1)"},
    {"column a=1.5", 12, 0.0125, 1.91468, 1.8, LADDER " (dp = 0.0125, cubic/a=1.5)"},
    {"column a=1.5", 24, 0.00625, 1.87147, 1.8, LADDER " (dp = 0.00625, cubic/a=1.5)"},
    {"column a=1.5", 48, 0.003125, 1.85039, 1.8, LADDER " (dp = 0.003125, cubic/a=1.5)"},
};
