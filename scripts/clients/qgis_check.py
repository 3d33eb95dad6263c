"""Does QGIS place a study's GIS products right? Run with the system Python
that has PyQGIS (QGIS 3.22, Debian's python3-qgis), no display needed:

    QT_QPA_PLATFORM=offscreen /usr/bin/python3 scripts/clients/qgis_check.py \
        --rasters DIR --png OUT.png [--release FILE] [--hillshade FILE] OUTLINE [OUTLINE ...]

DIR holds the GeoTIFFs lsph-post --rasters wrote; OUTLINE is a deposit
outline lsph-post --outline wrote (.geojson or .gpkg). Checked, through
QGIS's own providers (gdal, ogr), each with one ok: or FAIL: line:
  - every raster (deposit_thickness, and max_depth, max_speed, max_pressure,
    arrival_time) loads as a valid layer whose CRS has an EPSG authority id
    (authid() "EPSG:n"), and all five are on the deposit raster's grid
    (CRS, extent, width and height);
  - every outline loads as a valid layer with at least one polygon, its CRS
    has an EPSG authority id, a GeoJSON's is EPSG:4326 (RFC 7946:
    WGS 84 lon/lat), and its extent, taken into the rasters' CRS with
    QgsCoordinateTransform, lies inside the rasters' extent;
  - every outline vertex lies on a deposit_thickness cell that has data (the
    vertices are deposit particles' centres, so the cell under each holds a
    particle: an outline shifted by a CRS mix-up lands on nodata);
  - the release polygon (--release, an input) and the DEM's hillshade
    (--hillshade, a gdaldem hillshade) load valid with an EPSG id, when given;
  - a render (QgsMapSettings, QgsMapRendererParallelJob) in the rasters' CRS
    of the hillshade, deposit_thickness in colour (0 to 10 m, pale yellow
    to dark red), the release (dashed red) and the first
    outline (blue) on top, written to OUT.png: the image is the size asked
    and has pixels of the deposit's colours and of the outline's blue.
Exit status 1 when any check fails, 2 on bad usage.
"""
import argparse
import os
import sys

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
# QGIS computes statistics for the renderers, and GDAL would keep them in
# NAME.tif.aux.xml beside each raster: the study's folder is only read
os.environ["GDAL_PAM_ENABLED"] = "NO"

from qgis.core import (  # noqa: E402
    Qgis, QgsApplication, QgsColorRampShader, QgsCoordinateTransform, QgsFillSymbol,
    QgsMapRendererParallelJob, QgsMapSettings, QgsPointXY,
    QgsProject, QgsRasterLayer, QgsRasterShader, QgsSingleBandGrayRenderer,
    QgsSingleBandPseudoColorRenderer, QgsContrastEnhancement, QgsVectorLayer, QgsWkbTypes)
from qgis.PyQt.QtCore import QSize  # noqa: E402
from qgis.PyQt.QtGui import QColor  # noqa: E402

RASTERS = ("deposit_thickness", "max_depth", "max_speed", "max_pressure", "arrival_time")
OUTLINE_BLUE = QColor(0, 60, 255)
SIZE = QSize(1000, 800)
# the deposit's colour ramp (m): pale yellow to dark red
RAMP = ((0.0, QColor(255, 255, 178)), (2.5, QColor(254, 204, 92)), (5.0, QColor(253, 141, 60)),
        (7.5, QColor(240, 59, 32)), (10.0, QColor(189, 0, 38)))

results = []


def say(ok, what):
    results.append(ok)
    print("%s: %s" % ("ok" if ok else "FAIL", what))
    sys.stdout.flush()


def epsg(layer):
    a = layer.crs().authid() if layer.crs().isValid() else ""
    return a if a.startswith("EPSG:") else None


def raster(path, name):
    lay = QgsRasterLayer(path, name, "gdal")
    if not lay.isValid():
        say(False, "%s: not a valid raster layer (%s)" % (path, lay.error().summary()))
        return None
    if not epsg(lay):
        say(False, "%s: valid, but its CRS has no EPSG authority id (authid %r, %s)" % (
            path, lay.crs().authid(), lay.crs().description() or "no CRS"))
        return None
    say(True, "%s: valid raster, %d x %d cells, %s (%s)" % (
        os.path.basename(path), lay.width(), lay.height(), epsg(lay), lay.crs().description()))
    return lay


def vector(path, name):
    lay = QgsVectorLayer(path, name, "ogr")
    if not lay.isValid():
        say(False, "%s: not a valid vector layer" % path)
        return None
    if not epsg(lay):
        say(False, "%s: valid, but its CRS has no EPSG authority id (authid %r)" % (
            path, lay.crs().authid()))
        return None
    if lay.featureCount() < 1 or lay.geometryType() != QgsWkbTypes.PolygonGeometry:
        say(False, "%s: %d features of geometry type %d, expected polygons" % (
            path, lay.featureCount(), lay.geometryType()))
        return None
    return lay


def inside(lay, ref, path):
    """lay's extent, in ref's CRS, inside ref's extent."""
    tr = QgsCoordinateTransform(lay.crs(), ref.crs(), QgsProject.instance())
    e = tr.transformBoundingBox(lay.extent())
    r = ref.extent()
    ok = r.contains(e)
    say(ok, "%s: extent in %s %.1f..%.1f E, %.1f..%.1f N %s the rasters' %.1f..%.1f E, "
        "%.1f..%.1f N" % (os.path.basename(path), ref.crs().authid(), e.xMinimum(),
                          e.xMaximum(), e.yMinimum(), e.yMaximum(),
                          "inside" if ok else "NOT inside", r.xMinimum(), r.xMaximum(),
                          r.yMinimum(), r.yMaximum()))
    return e


def on_data(lay, dep, path):
    """Every vertex of lay, taken into dep's CRS, on a cell of dep with data."""
    tr = QgsCoordinateTransform(lay.crs(), dep.crs(), QgsProject.instance())
    prov = dep.dataProvider()
    n = miss = 0
    first = None
    for f in lay.getFeatures():
        for v in f.geometry().vertices():
            p = tr.transform(QgsPointXY(v.x(), v.y()))
            val, ok = prov.sample(p, 1)
            n += 1
            if not ok or val != val:  # nodata: not ok, or NaN
                miss += 1
                first = first or p
    ok = n > 0 and miss == 0
    say(ok, "%s: %d of %d outline vertices on deposit_thickness cells with data%s" % (
        os.path.basename(path), n - miss, n,
        "" if ok else " (first off at %.2f E, %.2f N)" % (first.x(), first.y()) if first else ""))


def pseudocolor(lay):
    sh = QgsColorRampShader(RAMP[0][0], RAMP[-1][0])
    sh.setColorRampType(QgsColorRampShader.Interpolated)
    sh.setColorRampItemList([QgsColorRampShader.ColorRampItem(v, c, "%g m" % v) for v, c in RAMP])
    rs = QgsRasterShader()
    rs.setRasterShaderFunction(sh)
    r = QgsSingleBandPseudoColorRenderer(lay.dataProvider(), 1, rs)
    r.setOpacity(0.9)
    lay.setRenderer(r)


def grey(lay, lo, hi, opacity, gradient):
    r = QgsSingleBandGrayRenderer(lay.dataProvider(), 1)
    ce = QgsContrastEnhancement(lay.dataProvider().dataType(1))
    ce.setContrastEnhancementAlgorithm(QgsContrastEnhancement.StretchToMinimumMaximum)
    ce.setMinimumValue(lo)
    ce.setMaximumValue(hi)
    r.setContrastEnhancement(ce)
    r.setGradient(gradient)
    r.setOpacity(opacity)
    lay.setRenderer(r)


def render(png, layers, crs, extent):
    ms = QgsMapSettings()
    ms.setLayers(layers)  # top first
    ms.setDestinationCrs(crs)
    ms.setOutputSize(SIZE)
    ms.setBackgroundColor(QColor(255, 255, 255))
    ms.setExtent(extent)
    job = QgsMapRendererParallelJob(ms)
    job.start()
    job.waitForFinished()
    img = job.renderedImage()
    saved = img.save(png, "png")
    if not saved or img.isNull() or img.width() != SIZE.width() or img.height() != SIZE.height():
        say(False, "%s: render not written (%s, %d x %d)" % (png, saved, img.width(), img.height()))
        return
    blue = ramp = 0
    for y in range(0, img.height(), 2):
        for x in range(0, img.width(), 2):
            c = QColor(img.pixel(x, y))
            r, g, b = c.red(), c.green(), c.blue()
            if b > 180 and r < 80 and g < 120:
                blue += 1
            elif r > 150 and b < 120 and r - b > 80:
                ramp += 1
    ok = blue > 50 and ramp > 200
    say(ok, "%s: %d x %d render, %d outline-blue and %d deposit-coloured pixels (of every "
        "4th; need > 50 and > 200)" % (png, img.width(), img.height(), blue, ramp))


def checks(a):
    """Every check; the layers live only in here, so that they are gone
    before QgsApplication.exitQgis() (after it, their destructors crash)."""
    lay = {}
    for name in RASTERS:
        path = os.path.join(a.rasters, name + ".tif")
        if not os.path.exists(path):
            say(False, "%s: missing" % path)
            continue
        lay[name] = raster(path, name)
    dep = lay.get("deposit_thickness")
    if dep:
        for name in RASTERS[1:]:
            o = lay.get(name)
            if o is None:
                continue
            same = (o.crs() == dep.crs() and o.extent() == dep.extent()
                    and o.width() == dep.width() and o.height() == dep.height())
            say(same, "%s: %s deposit_thickness's grid" % (name, "on" if same else "NOT on"))

    outl = []
    for path in a.outlines:
        o = vector(path, os.path.basename(path))
        if o is None:
            continue
        gj = path.lower().endswith((".geojson", ".json"))
        if gj and epsg(o) != "EPSG:4326":
            say(False, "%s: a GeoJSON in %s, not RFC 7946's EPSG:4326 (WGS 84 lon/lat)" % (
                path, epsg(o)))
            continue
        say(True, "%s: valid, %d polygon features, %s%s" % (
            os.path.basename(path), o.featureCount(), epsg(o),
            " (RFC 7946 lon/lat)" if gj else ""))
        if dep:
            outl.append((o, inside(o, dep, path)))
            on_data(o, dep, path)
    rel = vector(a.release, "release") if a.release else None
    if rel:
        say(True, "%s: valid release polygon, %s" % (os.path.basename(a.release), epsg(rel)))
    shade = raster(a.hillshade, "hillshade") if a.hillshade else None

    if dep and outl:
        pseudocolor(dep)
        under = []
        if shade:
            grey(shade, 0.0, 255.0, 1.0, QgsSingleBandGrayRenderer.BlackToWhite)
            under.append(shade)
        o, e = outl[0]
        sym = QgsFillSymbol.createSimple({"color": "0,0,0,0", "outline_color": "0,60,255,255",
                                          "outline_width": "0.7"})
        o.renderer().setSymbol(sym)
        top = [o]
        if rel:
            rel.renderer().setSymbol(QgsFillSymbol.createSimple(
                {"color": "0,0,0,0", "outline_color": "200,0,0,255", "outline_width": "0.5",
                 "outline_style": "dash"}))
            tr = QgsCoordinateTransform(rel.crs(), dep.crs(), QgsProject.instance())
            e.combineExtentWith(tr.transformBoundingBox(rel.extent()))
            top.append(rel)
        e = e.buffered(0.15 * max(e.width(), e.height()))
        render(a.png, top + [dep] + under, dep.crs(), e)
    else:
        say(False, "no render: %s" % ("no valid outline" if dep else
                                      "deposit_thickness did not load"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rasters", required=True)
    ap.add_argument("--png", required=True)
    ap.add_argument("--release")
    ap.add_argument("--hillshade")
    ap.add_argument("outlines", nargs="+")
    a = ap.parse_args()

    QgsApplication.setPrefixPath("/usr", True)
    app = QgsApplication([], False)
    app.initQgis()
    print("QGIS %s" % Qgis.QGIS_VERSION)
    checks(a)
    app.exitQgis()
    bad = results.count(False)
    print("%s: %d checks, %d failed" % ("ok" if not bad else "FAIL", len(results), bad))
    return 1 if bad or not results else 0


if __name__ == "__main__":
    sys.exit(main())
