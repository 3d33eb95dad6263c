#!/usr/bin/env bash
# The two raw Tyrol paths to rest (docs/validation.md, "The raw Tyrol
# paths"): Kontertal (avaKot.asc + relKot.shp) and Wolfsgrube (avaWog.asc +
# relWog.shp), Land Tirol open data (CC BY 4.0, ATTRIBUTION.md beside them).
# For each path, spacing and material the raw chain with no smoothing
# anywhere: the 5 m .asc straight into lsph-dem2bnd with --reach,
# lsph-seed of the mapped release 15 m thick, lsph-run --until-rest
# --max-time 150 --snapshot-every 5 --rheology elastoplastic (the ground
# guard and the terrain hold on, as by default). Then an independent check
# in Python: every snapshot and the final state against the raw DEM,
# sampled bilinearly between cell centres (GDAL reads the .asc itself) at
# each particle's absolute_position.
#
#   scripts/tyrol-paths.sh [OUTDIR] [TIROL]
#
# OUTDIR defaults to out/tyrol-paths, TIROL to $LSPH_TIROL or
# ../shared/data/tirol. Overrides: TYROL_PATHS ("kot wog"), TYROL_SPACINGS
# ("10 5"; 2.5 costs about 16 times 5), TYROL_MATERIALS ("shuicheng
# dry-granular-30", names in data/materials/), TYROL_THICKNESS (15),
# TYROL_CAP (150), TYROL_THREADS (2), LSPH_BUILD (build).
# A run whose files are already in OUTDIR (NAME.run.h5 or its checkpoint,
# and NAME.time) is
# not run again, only checked (TYROL_RERUN=1 runs it again).
#
# Writes OUTDIR/tyrol-paths.csv, one row per run. The check's tolerance:
# a particle counts as below the surface when its centre is more than
# 1 cm (TYROL_TOL) below the bilinear DEM (the seed puts the centres dp/2
# above it); below_half_dp counts those more than dp/2 below (the ground
# guard's limit); min_dz_dp is the smallest (z - surface)/dp over all
# checked states and particles. Particles outside the DEM's valid cells
# (nodata or off the raster) cannot be checked and are counted apart
# (off_dem, at the state with the most). A run stopped by a signal keeps
# only its checkpoint (NAME.run.h5.ckpt): its snapshots so far are checked
# and the row says so.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/tyrol-paths}
tirol=${2:-${LSPH_TIROL:-../shared/data/tirol}}
say() { printf 'tyrol-paths: %s\n' "$*" >&2; }
bin=${LSPH_BUILD:-build}/tools
paths=${TYROL_PATHS:-kot wog}
spacings=${TYROL_SPACINGS:-10 5}
materials=${TYROL_MATERIALS:-shuicheng dry-granular-30}
thickness=${TYROL_THICKNESS:-15}
cap=${TYROL_CAP:-150}
threads=${TYROL_THREADS:-2}
tol=${TYROL_TOL:-0.01}
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
mkdir -p "$out"
rows=$out/rows.tsv
touch "$rows"

for p in $paths; do
  case $p in
    kot) dem=$tirol/avaKot.asc release=$tirol/relKot.shp ;;
    wog) dem=$tirol/avaWog.asc release=$tirol/relWog.shp ;;
    *) say "unknown path $p (kot or wog)"; exit 1 ;;
  esac
  [ -f "$dem" ] && [ -f "$release" ] || { say "need $dem and $release"; exit 1; }
  for dp in $spacings; do
    for m in $materials; do
      mat=data/materials/$m.toml
      tag=$p-dp$dp-$m
      if [ "${TYROL_RERUN:-0}" != 1 ] && { [ -f "$out/$tag.run.h5" ] || [ -f "$out/$tag.run.h5.ckpt" ]; } && [ -s "$out/$tag.time" ]; then
        say "$tag: already run, checking only"
      else
        say "$tag: dem2bnd, seed, run ($(date -u +%H:%M:%S))"
        "$bin/lsph-dem2bnd" "$dem" -q -s "$dp" --reach "$release" --reach-thickness "$thickness" \
          -o "$out/$tag.bnd.h5"
        # 15 m at dp = 10 m is two particles, 20 m: +33% of the described
        # volume, above the seed's default tolerance of 5%; allowed there
        # (the seeded volume is in the table)
        seedtol=$(awk -v d="$dp" -v t="$thickness" 'BEGIN { n = int(t / d + 0.5); if (n < 1) n = 1
          e = 100 * (n * d - t) / t; if (e < 0) e = -e; print (e > 5 ? int(e) + 5 : 5) }')
        "$bin/lsph-seed" "$out/$tag.bnd.h5" -q --release "$release" --thickness "$thickness" \
          --tolerance "$seedtol" --material "$mat" -o "$out/$tag.seeded.h5"
        rm -f "$out/$tag.run.h5"
        /usr/bin/time -f '%e %U %M' -o "$out/$tag.time" \
          "$bin/lsph-run" "$out/$tag.seeded.h5" -q -j "$threads" --until-rest --max-time "$cap" \
          --snapshot-every 5 --rheology elastoplastic -o "$out/$tag.run.h5" \
          2> "$out/$tag.run.log" || say "$tag: lsph-run exit $?: $(grep -v '^Command' "$out/$tag.run.log" | tail -n 1)"
        say "$tag: done, $(tail -n 1 "$out/$tag.time") (wall s, user s, peak KB)"
      fi
      # a run stopped by a signal (SIGINT/SIGTERM) leaves no run file, only
      # its checkpoint with the snapshots so far: those are checked
      runfile=$out/$tag.run.h5
      [ -f "$runfile" ] || runfile=$out/$tag.run.h5.ckpt
      [ -f "$runfile" ] || { say "$tag: no run file"; continue; }
      "$bin/lsph-post" "$runfile" -q --json > "$out/$tag.json" 2>> "$out/$tag.run.log" || true
      grep -q "^$tag	" "$rows" || printf '%s\t%s\t%s\t%s\t%s\n' "$tag" "$p" "$dp" "$m" "$dem" >> "$rows"
    done
  done
done

/usr/bin/python3 - "$out" "$rows" "$tol" <<'PY'
import csv, json, os, sys
import h5py, numpy as np
from osgeo import gdal

out, rows, tol = sys.argv[1], sys.argv[2], float(sys.argv[3])

def surface(dem):
    """Bilinear sampler of the raw DEM between cell centres; NaN off the
    valid cells (nodata or outside the raster)."""
    ds = gdal.Open(dem)
    b = ds.GetRasterBand(1)
    a = b.ReadAsArray().astype(float)
    nd = b.GetNoDataValue()
    if nd is not None:
        a[a == nd] = np.nan
    x0, dx, _, y0, _, dy = ds.GetGeoTransform()
    ny, nx = a.shape
    def f(x, y):
        c = (x - x0) / dx - 0.5          # column, cell centres at integers
        r = (y - y0) / dy - 0.5
        i, j = np.floor(r).astype(int), np.floor(c).astype(int)
        ok = (i >= 0) & (j >= 0) & (i < ny - 1) & (j < nx - 1)
        z = np.full(x.shape, np.nan)
        ii, jj, fr, fc = i[ok], j[ok], r[ok] - i[ok], c[ok] - j[ok]
        z[ok] = (a[ii, jj] * (1 - fr) * (1 - fc) + a[ii, jj + 1] * (1 - fr) * fc
                 + a[ii + 1, jj] * fr * (1 - fc) + a[ii + 1, jj + 1] * fr * fc)
        return z
    return f

fields = ["path", "spacing_m", "material", "fluid_particles", "seeded_volume_m3", "described_volume_m3", "status", "end_time_s",
          "steps", "runout_m", "fall_height_m", "terrain_held", "terrain_held_steps", "run_attr_terrain_held",
          "states_checked", "below_surface", "below_half_dp", "min_dz_dp", "off_dem_max",
          "run_wall_s", "run_user_s", "run_peak_mb"]
with open(rows) as fr, open(f"{out}/tyrol-paths.csv", "w", newline="") as g:
    w = csv.DictWriter(g, fieldnames=fields)
    w.writeheader()
    for line in fr:
        tag, path, dp, mat, dem = line.rstrip("\n").split("\t")
        dp = float(dp)
        f = surface(dem)
        r = {"path": path, "spacing_m": dp, "material": mat}
        name = f"{out}/{tag}.run.h5"
        interrupted = not os.path.exists(name)
        with h5py.File(name + ".ckpt" if interrupted else name, "r") as h:
            run = h["run"]
            if interrupted:
                ck = run["checkpoint"].attrs
                r["status"] = f"interrupted at t = {float(ck['time']):.2f} s (checkpoint)"
                r["end_time_s"] = round(float(ck["time"]), 2)
                r["steps"] = int(ck["steps"])
            else:
                s = run.attrs["status"]
                r["status"] = (s.decode() if isinstance(s, bytes) else str(s))
                r["end_time_s"] = round(float(run.attrs["end_time"]), 2)
                r["steps"] = int(run.attrs["steps"])
            th = (run["checkpoint"].attrs if interrupted else run.attrs).get("terrain_held")
            r["run_attr_terrain_held"] = "" if th is None else " ".join(f"{float(v):.0f}" for v in np.ravel(th))
            r["fluid_particles"] = h["fluid/position"].shape[0]
            for k in ["seeded_volume", "described_volume"]:
                found = []
                h.visititems(lambda n, o: found.append(o.attrs[k]) if k in o.attrs else None)
                r[k + "_m3"] = round(float(found[0])) if found else ""
            states = [run["snapshots"][k] for k in sorted(run["snapshots"])] if "snapshots" in run else []
            if "final" in run:
                states.append(run["final"])
            below = below_half = offmax = 0
            mindz = np.inf
            for st in states:
                # a checkpoint's snapshots may lack absolute_position:
                # position plus the root's origin is the same
                xyz = (st["absolute_position"][()] if "absolute_position" in st
                       else st["position"][()] + h.attrs["origin"])
                zs = f(xyz[:, 0], xyz[:, 1])
                ok = np.isfinite(zs)
                dz = xyz[ok, 2] - zs[ok]
                offmax = max(offmax, int((~ok).sum()))
                below += int((dz < -tol).sum())
                below_half += int((dz < -dp / 2).sum())
                if dz.size:
                    mindz = min(mindz, float(dz.min()) / dp)
            r.update(states_checked=len(states), below_surface=below, below_half_dp=below_half,
                     min_dz_dp=round(mindz, 3), off_dem_max=offmax)
        with open(f"{out}/{tag}.json") as j:
            try:
                p = json.load(j)
            except ValueError:
                p = {}
        for k in ["runout_m", "fall_height_m", "terrain_held", "terrain_held_steps"]:
            v = p.get(k)
            r[k] = "" if v is None else (round(v, 1) if isinstance(v, float) else v)
        with open(f"{out}/{tag}.time") as t:
            last = t.read().split()[-3:]
        r["run_wall_s"], r["run_user_s"], r["run_peak_mb"] = float(last[0]), float(last[1]), round(float(last[2]) / 1024, 1)
        w.writerow(r)
        print(",".join(str(r[k]) for k in fields))
PY
say "table: $out/tyrol-paths.csv"
