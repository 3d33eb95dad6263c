#!/bin/bash
# scripts/stability.sh --quick (docs/stability.md): the smoke run of every
# part of the stability study, and the claims of the study that its coarse
# cases can check:
#  - time step: every scene completes with the default eq-28 factors and with
#    all three factors at twice the defaults (the full study finds a margin
#    of 2.8 with the default integrator, pec, and of 4 with pc);
#  - rheology: plain Bingham with a shear-rate floor of 1e-9 is stopped by
#    the time-step collapse guard, the Cross model (mu0 = 1e3 mu_B) completes;
#  - terrain: with the terrain hold (docs/solver.md, "Terrain that holds")
#    every slope completes, one boundary layer and three, 40 and 80 degrees,
#    smooth and rough (without it one layer leaks on the 40 degree slopes
#    and the 80 degree slope at one layer, docs/stability.md);
#  - pairing: Wendland C2 at h = 1.3 dp leaves no particle of the resting
#    tank closer than dp/2 to a neighbour;
#  - the report (with its margins table) and the six charts are written.
# Skipped under the sanitizers (a few hundred runs; the programs' own tests
# run there).
set -u
[ "${LSPH_SANITIZED:-0}" = 1 ] && { echo "skipped under the sanitizers"; exit 77; }
SRC=${LSPH_SOURCE:?}
. "$(dirname "$0")/common.sh"

"$SRC/scripts/stability.sh" --quick --out "$T/st" -j 2 >"$T/log" 2>&1; rc=$?
check "stability.sh --quick exits 0" "[ $rc -eq 0 ]"
[ $rc -eq 0 ] || tail -20 "$T/log"

# rows FILE 'AWK CONDITION': how many rows of a CSV table match; c["NAME"] is
# the column of NAME in its header
rows() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } '"$2"' { n++ } END { print n + 0 }' "$1"
}

ts=$T/st/timestep.csv
check "time step: every default run completes" \
  "[ \$(rows '$ts' '\$c[\"factor_over_default\"] == 1 && \$c[\"outcome\"] != \"completed\"') -eq 0 ] && [ \$(rows '$ts' '\$c[\"factor_over_default\"] == 1') -ge 4 ]"
check "time step: all factors at 2x the defaults complete in every scene" \
  "[ \$(rows '$ts' '\$c[\"sweep\"] == \"all\" && \$c[\"value\"] == 2 && \$c[\"outcome\"] != \"completed\"') -eq 0 ] && [ \$(rows '$ts' '\$c[\"sweep\"] == \"all\" && \$c[\"value\"] == 2') -ge 3 ]"

rh=$T/st/rheology-column.csv
check "rheology: plain Bingham (floor 1e-9) stops on the time-step collapse guard" \
  "[ \$(rows '$rh' '\$c[\"model\"] == \"bingham\" && \$c[\"parameter\"] == \"1e-9\" && \$c[\"cause\"] == \"dt-collapse\"') -eq 1 ]"
check "rheology: the Cross model (mu0 = 1e3 mu_B) completes" \
  "[ \$(rows '$rh' '\$c[\"model\"] == \"cross\" && \$c[\"parameter\"] == \"1e3\" && \$c[\"outcome\"] == \"completed\"') -eq 1 ]"

tr=$T/st/terrain.csv
check "terrain: one boundary layer holds on the 40 and 80 degree slopes (the terrain hold)" \
  "[ \$(rows '$tr' '\$c[\"layers\"] == 1 && \$c[\"outcome\"] == \"completed\"') -ge 5 ] && [ \$(rows '$tr' '\$c[\"layers\"] == 1 && \$c[\"outcome\"] != \"completed\"') -eq 0 ]"
check "terrain: three layers hold on the 40 degree slopes, smooth and rough" \
  "[ \$(rows '$tr' '\$c[\"angle_deg\"] == 40 && \$c[\"layers\"] == 3 && \$c[\"outcome\"] == \"completed\"') -ge 3 ] && [ \$(rows '$tr' '\$c[\"angle_deg\"] == 40 && \$c[\"layers\"] == 3 && \$c[\"outcome\"] != \"completed\"') -eq 0 ]"

pr=$T/st/pairing.csv
check "pairing: Wendland at h = 1.3 dp leaves the resting tank unpaired" \
  "[ \$(rows '$pr' '\$c[\"scene\"] == \"tank\" && \$c[\"kernel\"] == \"wendland\" && \$c[\"h_factor\"] == 1.3 && \$c[\"share_below_half\"] == 0') -eq 1 ]"

check "report with the margins table" "grep -q -i 'margin' '$T/st/report.md'"
check "six charts" "[ \$(ls '$T/st/charts/'*.png 2>/dev/null | wc -l) -eq 6 ]"
exit $fail
