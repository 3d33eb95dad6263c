"""Synthetic DEMs for the cli tests, written through GDAL (imported by the
tests' Python heredocs: sys.path gets $LSPH_SOURCE/tests/cli)."""
from osgeo import gdal, osr


def write_geotiff(path, z, x0, y0, d, epsg=32632):
    """Write z (rows from the north edge y0, columns from the west edge x0,
    square cells of d m) as a north-up float64 GeoTIFF in EPSG:epsg."""
    ny, nx = z.shape
    ds = gdal.GetDriverByName("GTiff").Create(path, nx, ny, 1, gdal.GDT_Float64)
    ds.SetGeoTransform((x0, d, 0, y0, 0, -d))
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(epsg)
    ds.SetProjection(srs.ExportToWkt())
    ds.GetRasterBand(1).WriteArray(z)
    ds = None
