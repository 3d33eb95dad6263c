#!/bin/bash
# The GIS products as clients read them (docs/post.md, "Products"):
#  - a DEM whose CRS is EPSG:31287 (MGI / Austria Lambert) stripped of every
#    AUTHORITY node and written easting first, as a GDAL warp leaves it
#    (EPSG defines this CRS northing first, so GDAL's matching scores the
#    file as it is only 50): lsph-dem2bnd identifies EPSG:31287 and keeps it,
#    and lsph-post's GeoTIFFs and GeoPackage outline name it;
#  - the GeoJSON outline is RFC 7946: no "crs" member, lon/lat inside the
#    scene's box, and its vertices taken back to EPSG:31287 lie within 0.01 m
#    of the GeoPackage's (7 decimals of a degree: at most 0.5e-7 deg off in
#    lon and in lat, 0.56 cm on the meridian, less along the parallel: under
#    0.8 cm in the plane);
#  - max_depth on a 30-degree plane with 10 m cells and dp = 2 m, the
#    release seeded 5 m thick normal to the slope (--normal-thickness) and
#    run 2 steps: the median is the normal thickness. Seed stands
#    round(h / dp) particles in a column of vertical height h = T / cos(30),
#    so the layer it makes is within dp/2 vertically, dp/2 cos(30) = 0.87 m
#    normally, of T; the layer actually seeded, 3 particles = 6 m vertical,
#    is 6 cos(30) = 5.196 m normal, and two steps (speeds under 0.1 m/s for
#    0.004 s) move it by less than 1 mm: checked within 0.01 m. The depth
#    measured at the cell centre's elevation (the definition before) read
#    8.3 m here;
#  - no cell of max_pressure.tif is negative (tension counts as 0; the
#    unit test solver_maxima runs a flow that has tension cells);
#  - a custom CRS that matches no EPSG entry (a transverse Mercator on
#    11.3 E) stays custom, without error, in every product.
set -u
B=${LSPH_BUILD:?}/tools
S=${LSPH_SOURCE:?}
PY=/usr/bin/python3
. "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=1
cd "$T" || exit 1
MAT="$S/data/materials/shuicheng.toml"

"$PY" - <<'PY' || fail=1
import re
import numpy as np
from osgeo import gdal, osr
osr.UseExceptions()
def stripped(epsg_or_proj):
    s = osr.SpatialReference()
    if isinstance(epsg_or_proj, int):
        s.ImportFromEPSG(epsg_or_proj)
    else:
        s.ImportFromProj4(epsg_or_proj)
    # easting first, as GDAL writes a GeoTIFF; then no AUTHORITY anywhere
    s.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    w = s.ExportToWkt()
    w = re.sub(r'AXIS\["[^"]*",NORTH\],AXIS\["[^"]*",EAST\]',
               'AXIS["Easting",EAST],AXIS["Northing",NORTH]', w)
    w = re.sub(r',AUTHORITY\["[^"]*","[^"]*"\]', '', w)
    assert "AUTHORITY" not in w
    return w
def plane(path, wkt, x0, y0, nx, ny, d=10.0, deg=30.0):
    xc = x0 + d * (np.arange(nx) + 0.5)
    z = 500 + (x0 + d * nx - xc) * np.tan(np.radians(deg))
    ds = gdal.GetDriverByName("GTiff").Create(path, nx, ny, 1, gdal.GDT_Float64)
    ds.SetGeoTransform((x0, d, 0, y0, 0, -d))
    ds.SetProjection(wkt)
    ds.GetRasterBand(1).WriteArray(np.tile(z, (ny, 1)))
    ds = None
plane("austria.tif", stripped(31287), 400000.0, 400120.0, 24, 12)
plane("custom.tif", stripped("+proj=tmerc +lat_0=0 +lon_0=11.3 +k=1 +x_0=0 +y_0=0 "
                             "+ellps=GRS80 +units=m +no_defs"), 20000.0, 5200080.0, 12, 8)
# the file's own CRS has no code, and GDAL alone does not match it
for f in ("austria.tif", "custom.tif"):
    s = osr.SpatialReference(gdal.Open(f).GetProjection())
    assert s.GetAuthorityCode(None) is None, f
    best = max([c for _, c in s.FindMatches()] or [0])
    print(f"{f}: no authority code, GDAL's best match as it is: {best} %")
    assert best < 90, f
PY
cat > austria.geojson <<'GJ'
{ "type": "FeatureCollection",
  "crs": { "type": "name", "properties": { "name": "urn:ogc:def:crs:EPSG::31287" } },
  "features": [ { "type": "Feature", "properties": {},
    "geometry": { "type": "Polygon", "coordinates": [[ [400060, 400030], [400140, 400030],
      [400140, 400090], [400060, 400090], [400060, 400030] ]] } } ] }
GJ
"$B/lsph-dem2bnd" austria.tif -s 2 -o a_t.h5 2> dem2bnd.err || fail=1
check "dem2bnd says the CRS it identified" "grep -q 'EPSG:31287' dem2bnd.err"
"$B/lsph-seed" a_t.h5 -q --release austria.geojson --thickness 5 --normal-thickness \
  --material "$MAT" -o a_s.h5 &&
  "$B/lsph-run" a_s.h5 -q -j 1 --max-steps 2 -o a_r.h5 &&
  "$B/lsph-post" a_r.h5 -q --rasters a_rasters --outline a.gpkg > /dev/null &&
  "$B/lsph-post" a_r.h5 -q --outline a.geojson > /dev/null || fail=1

# the custom CRS: the same chain, a release in the DEM's CRS (GeoPackage)
"$PY" - <<'PY' || fail=1
from osgeo import gdal, ogr, osr
srs = osr.SpatialReference(gdal.Open("custom.tif").GetProjection())
ds = ogr.GetDriverByName("GPKG").CreateDataSource("custom_release.gpkg")
lyr = ds.CreateLayer("release", srs, ogr.wkbPolygon)
f = ogr.Feature(lyr.GetLayerDefn())
f.SetGeometry(ogr.CreateGeometryFromWkt(
    "POLYGON ((20040 5200020, 20080 5200020, 20080 5200060, 20040 5200060, 20040 5200020))"))
lyr.CreateFeature(f)
ds = None
PY
"$B/lsph-dem2bnd" custom.tif -q -s 2 -o c_t.h5 &&
  "$B/lsph-seed" c_t.h5 -q --release custom_release.gpkg --thickness 4 --material "$MAT" \
    -o c_s.h5 &&
  "$B/lsph-run" c_s.h5 -q -j 1 --max-steps 1 -o c_r.h5 &&
  "$B/lsph-post" c_r.h5 -q --rasters c_rasters --outline c.gpkg > /dev/null &&
  "$B/lsph-post" c_r.h5 -q --outline c.geojson > /dev/null || fail=1

out=$("$PY" - <<'PY'
import glob, json, math
import h5py
import numpy as np
from osgeo import gdal, ogr, osr
osr.UseExceptions()
bad = []
def code(s):
    return s.GetAuthorityCode(None) if s is not None else None
def say(ok, what):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        bad.append(what)
def attr(f, path, name):
    v = f[path].attrs[name]
    return v.decode() if isinstance(v, bytes) else str(v)

# 1. EPSG:31287 identified and kept
f = h5py.File("a_t.h5", "r")
for path in ("/", "/terrain/elevation"):
    c = code(osr.SpatialReference(attr(f, path, "crs_wkt")))
    say(c == "31287", f"terrain file {path} crs_wkt is EPSG:{c}")
tifs = sorted(glob.glob("a_rasters/*.tif"))
say(len(tifs) == 5, f"{len(tifs)} rasters")
for t in tifs:
    c = code(osr.SpatialReference(gdal.Open(t).GetProjection()))
    say(c == "31287", f"{t} is EPSG:{c}")
gp = ogr.Open("a.gpkg")
c = code(gp.GetLayer(0).GetSpatialRef())
say(c == "31287", f"a.gpkg is EPSG:{c}")

# 2. RFC 7946 GeoJSON against the GeoPackage
gj = json.load(open("a.geojson"))
say("crs" not in gj, "a.geojson has no crs member")
ll = [tuple(p) for ft in gj["features"] for ring in ft["geometry"]["coordinates"] for p in ring]
lon = [p[0] for p in ll]
lat = [p[1] for p in ll]
# the release's corners in lon/lat: 13.3341-13.3352 E, 47.4996-47.5002 N
say(13.333 < min(lon) and max(lon) < 13.336 and 47.499 < min(lat) and max(lat) < 47.501,
    f"a.geojson in lon/lat: {min(lon):.6f}..{max(lon):.6f} E, {min(lat):.6f}..{max(lat):.6f} N")
wgs, mgi = osr.SpatialReference(), osr.SpatialReference()
wgs.ImportFromEPSG(4326)
mgi.ImportFromEPSG(31287)
for s in (wgs, mgi):
    s.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
back = np.array([p[:2] for p in osr.CoordinateTransformation(wgs, mgi).TransformPoints(ll)])
exact = []
lyr = gp.GetLayer(0)
for ft in lyr:
    g = ft.GetGeometryRef()
    for r in range(g.GetGeometryCount()):
        exact += g.GetGeometryRef(r).GetPoints()
exact = np.array([p[:2] for p in exact])
dist = np.sqrt(((back[:, None, :] - exact[None, :, :]) ** 2).sum(axis=2)).min(axis=1)
say(len(back) == len(exact) and dist.max() <= 0.01,
    f"a.geojson's {len(back)} vertices back in EPSG:31287 within {dist.max():.4f} m "
    f"of the GeoPackage's {len(exact)} (tolerance 0.01 m)")

# 3. raster semantics
a = gdal.Open("a_rasters/max_depth.tif").ReadAsArray()
d = a[a != -9999]
T, dp, cos = 5.0, 2.0, math.cos(math.radians(30))
seeded = round(T / cos / dp) * dp * cos
med = float(np.median(d))
say(abs(med - T) <= dp / 2 * cos,
    f"max_depth median {med:.4f} m vs the normal thickness {T} m (tolerance dp/2 cos 30 = "
    f"{dp / 2 * cos:.3f} m, the seed's rounding)")
say(abs(med - seeded) <= 0.01,
    f"max_depth median {med:.4f} m vs the seeded layer's normal thickness {seeded:.4f} m "
    f"(tolerance 0.01 m) over {d.size} cells")
for prefix in ("a", "c"):
    p = gdal.Open(prefix + "_rasters/max_pressure.tif").ReadAsArray()
    p = p[p != -9999]
    say(p.size > 0 and p.min() >= 0, f"{prefix}: max_pressure.tif over {p.size} cells, "
        f"lowest {p.min():.6g} Pa")

# 4. the custom CRS stays custom
dem = osr.SpatialReference(gdal.Open("custom.tif").GetProjection())
for t in sorted(glob.glob("c_rasters/*.tif")):
    s = osr.SpatialReference(gdal.Open(t).GetProjection())
    say(code(s) is None and s.IsSame(dem), f"{t}: custom CRS kept (code {code(s)})")
cg = ogr.Open("c.gpkg")  # kept open: the layer's CRS belongs to it
c = cg.GetLayer(0).GetSpatialRef()
say(c is not None and code(c) is None and c.IsSame(dem), "c.gpkg: custom CRS kept")
cj = json.load(open("c.geojson"))
lon = [p[0] for ft in cj["features"] for ring in ft["geometry"]["coordinates"] for p in ring]
say("crs" not in cj and all(11.5 < x < 11.6 for x in lon),
    f"c.geojson: RFC 7946, lon {min(lon):.4f}..{max(lon):.4f}")
print("bad" if bad else "good")
PY
)
echo "$out"
check "the products' CRS, GeoJSON and raster semantics" "[ '${out##*$'\n'}' = good ]"
exit $fail
