# A landslide study as Make rules: each stage a rule, each product a file.
# Copy this file beside your data and change the variables, or override them
# on the command line. From the lsph source tree (the default scene):
#
#   make -f data/Makefile            the 3D study into out/make/
#   make -f data/Makefile -j2 sweep  the paper's 2D sensitivity cases (Table 2)
#
# The variables' defaults come from data/scene.env (the default scene).
here := $(dir $(lastword $(MAKEFILE_LIST)))
include $(here)scene.env

# the programs: build/tools/ in the source tree; set LSPH= when installed
LSPH ?= $(here)../build/tools/
OUT ?= out/make
export OMP_WAIT_POLICY ?= passive
RUN_OPTIONS ?= --until-rest --max-time 150 --snapshot-every 5 --rheology $(RHEOLOGY)

# 2D profile for the sensitivity sweep: a line down the flow path (output
# CRS), the source's stretch along it (m), spacing, simulated time. The
# profile runs down the east flank (data/east-flank.geojson, the release of
# the sweep's recorded results in data/README.md), not the 3D study's source
PROFILE ?= 748200,4045425,751800,4045425
PROFILE_SOURCE ?= 150,550
PROFILE_SPACING ?= 5
SWEEP_TIME ?= 90
# the sweep's rheology: the paper's Cross model (elastoplastic: the same
# cases with the elasto-plastic model, docs/validation.md, rung 8)
SWEEP_RHEOLOGY ?= cross

.PHONY: all sweep clean
.DELETE_ON_ERROR:
.SECONDARY:

all: $(OUT)/summary.json

$(OUT)/terrain.h5: $(DEM) $(RELEASE)
	@mkdir -p $(OUT)
	$(LSPH)lsph-dem2bnd $(DEM) --t_srs $(CRS) --reach $(RELEASE) --reach-thickness $(THICKNESS) \
	  -s $(SPACING) -o $@

$(OUT)/seeded.h5: $(OUT)/terrain.h5 $(RELEASE) $(MATERIAL)
	$(LSPH)lsph-seed $< --release $(RELEASE) --thickness $(THICKNESS) --material $(MATERIAL) -o $@

$(OUT)/run.h5: $(OUT)/seeded.h5
	$(LSPH)lsph-run $< $(RUN_OPTIONS) -o $@

$(OUT)/summary.json: $(OUT)/run.h5
	$(LSPH)lsph-post $< --json --rasters $(OUT)/rasters --outline $(OUT)/deposit.geojson \
	  --plots $(OUT)/plots --series $(OUT)/series.tsv > $@

$(DEM):
	$(here)../scripts/default-scene.sh $@

# ---- the paper's 2D sensitivity study (Table 2, eq 30) -----------------
# case: friction angle (deg), cohesion (Pa), Bingham viscosity (Pa s),
# boundary friction (1) or free slip (0)
CASE_1 := 30 30000 255 1
CASE_2 := 30 30000 255 0
CASE_3 := 30 0     255 1
CASE_4 := 30 15000 255 1
CASE_5 := 20 30000 255 1
CASE_6 := 10 30000 255 1
CASE_7 := 30 30000 155 1
CASE_8 := 30 30000 55  1
CASES := 1 2 3 4 5 6 7 8
SW := $(OUT)/sweep
case_field = $(word $(2),$(CASE_$(1)))

sweep: $(SW)/table2.tsv
	@cat $<

$(SW)/profile.h5: $(DEM)
	@mkdir -p $(SW)
	$(LSPH)lsph-dem2bnd $(DEM) --t_srs $(CRS) --profile $(PROFILE) -s $(PROFILE_SPACING) -q -o $@

$(SW)/case%.seeded.h5: $(SW)/profile.h5
	$(LSPH)lsph-seed $< -q --release-range $(PROFILE_SOURCE) --thickness $(THICKNESS) \
	  --material-name case$* --density 2150 --friction-angle $(call case_field,$*,1) \
	  --cohesion $(call case_field,$*,2) --viscosity $(call case_field,$*,3) -o $@

$(SW)/case%.run.h5: $(SW)/case%.seeded.h5
	$(LSPH)lsph-run $< -q --time $(SWEEP_TIME) --series-every 0.5 --rheology $(SWEEP_RHEOLOGY) \
	  $(if $(filter 0,$(call case_field,$*,4)),--free-slip) -o $@

$(SW)/case%.series.tsv: $(SW)/case%.run.h5
	$(LSPH)lsph-post $< -q --series $@ > /dev/null

# eq (30): eps_j = sqrt(sum (v_j - v_1)^2 / sum v_1^2) over the mean speed
# (sqrt(2 KE / M)) sampled every 5 s from 5 s to 90 s (N = 18), each case
# against case 1; the paper's values beside it.
$(SW)/table2.tsv: $(foreach c,$(CASES),$(SW)/case$(c).series.tsv)
	@for c in $(CASES); do \
	  awk -v c=$$c 'FNR == 1 { f++ } /^#/ { next } \
	    { i = int($$1 / 5 + 0.5); d = $$1 - 5 * i; if (d < 0) d = -d; \
	      if (i >= 1 && i <= 18 && (!((f, i) in best) || d < best[f, i])) { best[f, i] = d; v[f, i] = $$8 } } \
	    END { for (i = 1; i <= 18; i++) { d = v[2, i] - v[1, i]; s += d * d; r += v[1, i] ^ 2 } \
	          printf "%d\t%.4f\n", c, (r > 0 ? sqrt(s / r) : 0) }' \
	    $(SW)/case1.series.tsv $(SW)/case$$c.series.tsv; \
	done | awk 'BEGIN { split("0 0.4411 0.1828 0.1089 0.2928 0.6119 0.0133 0.0530", p, " "); \
	    print "# case\tphi_deg\tc_Pa\tmu_B_Pa_s\tfriction\teps_v\tpaper_eps_v" } \
	  { split("$(CASE_1)|$(CASE_2)|$(CASE_3)|$(CASE_4)|$(CASE_5)|$(CASE_6)|$(CASE_7)|$(CASE_8)", k, "|"); \
	    split(k[$$1], a, " "); printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\n", $$1, a[1], a[2], a[3], a[4], $$2, p[$$1] }' > $@

clean:
	rm -rf $(OUT)
