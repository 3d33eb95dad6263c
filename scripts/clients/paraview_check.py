"""Does ParaView show a run's XDMF sidecar? Run with pvpython, offscreen (no
display needed):

    pvpython --force-offscreen-rendering scripts/clients/paraview_check.py \
        RUN.h5.xmf [RUN2.h5.xmf ...]

Each sidecar is opened with every XDMF reader ParaView has (XDMFReader, the
XDMF 2 one; Xdmf3ReaderS and Xdmf3ReaderT), and its run file (the .xmf's
name without .xmf) is read with h5py for what the readers must show:
  - the time steps are strictly increasing and are the run's distinct state
    times: the snapshots', and /run/final's when it is later than the last;
  - at every step the fluid block has N points and N cells (vertices), N the
    rows of /fluid, and the point arrays velocity, density, pressure, id,
    mass and material (and deviatoric_stress and yield_ratio when the states
    hold the elasto-plastic stress);
  - its points are the state's positions plus the root's origin (3D; in 2D
    only the elevation's) within 1e-6 m, bounds and every point, and id is
    0..N-1;
  - the boundary block has the rows of /boundary as points and cells, at
    /boundary/position plus the origin within 1e-6 m;
  - on a run with a terrain grid (/terrain/elevation, the grid lsph-post's
    GeoTIFFs are written on), the surface layer's points as Xdmf3ReaderS
    shows them lie between the DEM's surface at their (x, y) and one spacing
    below it: ParaView's coordinates are the GeoTIFFs' frame (a 50 m shift
    of the grid fails it: 3.0-3.1 dp below, on the terrain run).
Each 3D run with a boundary is also rendered at its last time step (read by
Xdmf3ReaderS) into paraview-NAME.png beside its sidecar (NAME: the sidecar's
name up to ".run.h5.xmf"): the boundary particles as small grey points, the
fluid's as larger points coloured by the velocity's magnitude with a legend,
the camera looking down at 40 degrees from the south-south-west at the whole
boundary. The PNG is read back (vtkPNGReader) and the render fails when fewer
than 5% of its pixels differ from the background (the terrain covers far
more) or fewer than 100 pixels outside the legend are coloured (not grey:
the fluid; 360 points of 9 px would give up to 29000).
Prints one line per reader and sidecar, and one per render; exit status 1
when any check fails.
"""
import os
import sys

import h5py
import numpy as np
from paraview import servermanager
import paraview.simple as pv
from vtkmodules.util.numpy_support import vtk_to_numpy

READERS = ("XDMFReader", "Xdmf3ReaderS", "Xdmf3ReaderT")
FLUID_ARRAYS = ("velocity", "density", "pressure", "id", "mass", "material")
STRESS_ARRAYS = ("deviatoric_stress", "yield_ratio")
TOL = 1e-6  # m


def expected(h5path):
    """The run's distinct states (time, group) and what the blocks must hold."""
    f = h5py.File(h5path, "r")
    dim = int(f.attrs["dim"])
    origin = np.array(f.attrs["origin"], dtype=float)
    add = origin if dim == 3 else np.array([0.0, 0.0, origin[2]])
    states = [("/run/snapshots/" + k) for k in sorted(f["/run/snapshots"])]
    if "/run/final" in f:
        states.append("/run/final")
    steps = []
    for g in states:
        t = float(f[g].attrs["time"])
        if not steps or t > steps[-1][0]:
            steps.append((t, g))
    n = f["/fluid/position"].shape[0]
    want = {
        "dim": dim,
        "n": n,
        "steps": [t for t, _ in steps],
        "points": {t: f[g]["position"][()] + add for t, g in steps},
        "stress": {t: "deviatoric_stress" in f[g] for t, g in steps},
        "mass": f["/fluid/mass"][()],
        "material": f["/fluid/material"][()],
        "nb": f["/boundary/position"].shape[0],
        "boundary": f["/boundary/position"][()] + add,
    }
    return want


def leaves(d):
    """The data sets of a composite output (multiblock, multipiece), or d."""
    if not d.IsA("vtkCompositeDataSet"):
        return [d]
    out = []
    it = d.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        out.append(it.GetCurrentDataObject())
        it.GoToNextItem()
    return out


def arrays(ds):
    pd = ds.GetPointData()
    return {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i)) for i in range(pd.GetNumberOfArrays())}


def points(ds):
    return vtk_to_numpy(ds.GetPoints().GetData()).astype(float) if ds.GetPoints() else np.zeros((0, 3))


def check_points(name, got, want, bad):
    if got.shape != want.shape:
        bad.append("%s: %s points, expected %s" % (name, got.shape, want.shape))
        return
    if got.shape[0] == 0:
        return
    db = np.abs(np.r_[got.min(0) - want.min(0), got.max(0) - want.max(0)]).max()
    dp = np.abs(got - want).max()
    if not (db <= TOL and dp <= TOL):
        bad.append("%s: bounds off by %.3g m, points by %.3g m" % (name, db, dp))


def open_reader(kind, xmf):
    if kind == "XDMFReader":
        return pv.XDMFReader(FileNames=[xmf])
    return getattr(pv, kind)(FileName=[xmf])


def check(kind, xmf, want):
    bad = []
    r = open_reader(kind, xmf)
    r.UpdatePipelineInformation()
    tv = r.TimestepValues
    times = [float(t) for t in tv] if hasattr(tv, "__len__") else [float(tv)]
    if any(b <= a for a, b in zip(times, times[1:])):
        bad.append("times not strictly increasing: %s" % times)
    if len(times) != len(want["steps"]) or any(
            abs(a - b) > 1e-12 * max(1.0, abs(b)) for a, b in zip(times, want["steps"])):
        bad.append("times %s, expected the states' %s" % (times, want["steps"]))
    n, nb = want["n"], want["nb"]
    for t in want["steps"]:
        r.UpdatePipeline(t)
        ls = leaves(servermanager.Fetch(r))
        fl = [d for d in ls if d.GetPointData().HasArray("velocity")]
        bd = [d for d in ls if d.GetPointData().HasArray("kind")]
        at = "t = %.6g s" % t
        if len(bd) != (1 if nb else 0):
            bad.append("%s: %d boundary blocks, expected %d" % (at, len(bd), 1 if nb else 0))
        if len(fl) != 1:
            bad.append("%s: %d fluid blocks" % (at, len(fl)))
            continue
        d = fl[0]
        if d.GetNumberOfPoints() != n or d.GetNumberOfCells() != n:
            bad.append("%s: fluid %d points, %d cells, expected %d" % (
                at, d.GetNumberOfPoints(), d.GetNumberOfCells(), n))
        a = arrays(d)
        need = FLUID_ARRAYS + (STRESS_ARRAYS if want["stress"][t] else ())
        missing = [x for x in need if x not in a]
        if missing:
            bad.append("%s: no point array %s" % (at, ", ".join(missing)))
        check_points(at + " fluid", points(d), want["points"][t], bad)
        if "id" in a and not np.array_equal(a["id"].ravel(), np.arange(n)):
            bad.append("%s: id is not 0..N-1" % at)
        if "mass" in a and not np.array_equal(a["mass"].ravel(), want["mass"]):
            bad.append("%s: mass differs from /fluid/mass" % at)
        if "material" in a and not np.array_equal(a["material"].ravel(), want["material"]):
            bad.append("%s: material differs from /fluid/material" % at)
        if nb and len(bd) == 1:
            b = bd[0]
            if b.GetNumberOfPoints() != nb or b.GetNumberOfCells() != nb:
                bad.append("%s: boundary %d points, %d cells, expected %d" % (
                    at, b.GetNumberOfPoints(), b.GetNumberOfCells(), nb))
            check_points(at + " boundary", points(b), want["boundary"], bad)
    pv.Delete(r)
    return times, bad


BACKGROUND = (1.0, 1.0, 1.0)
SIZE = (1200, 800)
LEGEND_X = 0.86  # the legend's left edge, as a fraction of the width
MIN_BACKGROUND_OFF = 0.05  # of the pixels
MIN_FLUID = 100  # coloured pixels outside the legend


def producer(ds):
    """A pipeline source holding the VTK data set ds (builtin session)."""
    tp = pv.PVTrivialProducer()
    tp.GetClientSideObject().SetOutput(ds)
    tp.UpdatePipeline()
    return tp


def render(xmf, png):
    """Render the run's last state into png; (problems, width, height,
    pixels off the background, coloured pixels outside the legend, time)."""
    r = pv.Xdmf3ReaderS(FileName=[xmf])
    r.UpdatePipelineInformation()
    tv = r.TimestepValues
    t = float(tv[-1]) if hasattr(tv, "__len__") else float(tv)
    r.UpdatePipeline(t)
    ls = leaves(servermanager.Fetch(r))
    fl = [d for d in ls if d.GetPointData().HasArray("velocity")]
    bd = [d for d in ls if d.GetPointData().HasArray("kind")]
    if len(fl) != 1 or len(bd) != 1:
        pv.Delete(r)
        return ["%d fluid and %d boundary blocks at t = %.6g s" % (len(fl), len(bd), t)], 0, 0, 0, 0, t
    view = pv.CreateView("RenderView")
    view.ViewSize = list(SIZE)
    view.Background = list(BACKGROUND)
    view.OrientationAxesVisibility = 0
    try:  # ParaView 5.10 on: the background is the palette's unless told
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    b = pv.Show(producer(bd[0]), view)
    b.SetRepresentationType("Points")
    pv.ColorBy(b, None)
    b.AmbientColor = b.DiffuseColor = [0.55, 0.55, 0.55]
    b.PointSize = 3.0
    f = pv.Show(producer(fl[0]), view)
    f.SetRepresentationType("Points")
    f.PointSize = 9.0
    f.RenderPointsAsSpheres = 1
    pv.ColorBy(f, ("POINTS", "velocity", "Magnitude"))
    f.RescaleTransferFunctionToDataRange(True, False)
    lut = pv.GetColorTransferFunction("velocity")
    lut.ApplyPreset("Turbo", True) or lut.ApplyPreset("Jet", True)
    f.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title = "speed (m/s)"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
    bar.WindowLocation = "Any Location"
    bar.Position = [LEGEND_X + 0.02, 0.15]
    bar.ScalarBarLength = 0.7
    pv.Render(view)  # the first render resets the camera: set it after
    # the camera: at the boundary's centre, looking down at 40 degrees from
    # the south-south-west, far enough back for the whole boundary
    p = points(bd[0])
    lo, hi = p.min(0), p.max(0)
    c = 0.5 * (lo + hi)
    span = float(np.linalg.norm(hi - lo))
    el, az = np.radians(40.0), np.radians(200.0)
    d = np.array([np.cos(el) * np.sin(az), np.cos(el) * np.cos(az), np.sin(el)])
    view.CameraFocalPoint = list(c)
    view.CameraPosition = list(c + 1.45 * span * d)
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    view.CameraParallelProjection = 0
    pv.Render(view)
    pv.SaveScreenshot(png, view, ImageResolution=list(SIZE),
                      OverrideColorPalette="WhiteBackground", TransparentBackground=0)
    pv.Delete(view)
    pv.Delete(r)
    if not os.path.isfile(png) or os.path.getsize(png) == 0:
        return ["SaveScreenshot wrote no %s" % png], 0, 0, 0, 0, t
    return ([],) + count(png) + (t,)


def count(png):
    """(width, height, pixels off the background, coloured pixels left of
    the legend) of the PNG written."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    rd = vtkPNGReader()
    rd.SetFileName(png)
    rd.Update()
    im = rd.GetOutput()
    w, h, _ = im.GetDimensions()
    a = vtk_to_numpy(im.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3].astype(int)
    bg = np.array([round(255 * x) for x in BACKGROUND])
    off = int((np.abs(a - bg).max(2) > 8).sum())
    coloured = (a.max(2) - a.min(2)) > 40  # grey has equal channels
    fluid = int(coloured[:, : int(LEGEND_X * w)].sum())
    return w, h, off, fluid


def surface(h5path):
    """The terrain grid of a run file (the one lsph-post's GeoTIFFs are
    written on: /terrain/elevation with its geotransform) as a function
    z(x, y), bilinear between cell centres; None without a grid."""
    f = h5py.File(h5path, "r")
    if "/terrain/elevation" not in f:
        return None
    z = f["/terrain/elevation"][()]
    gt = f["/terrain/elevation"].attrs["geotransform"]

    def at(x, y):
        c = (x - gt[0]) / gt[1] - 0.5
        r = (y - gt[3]) / gt[5] - 0.5
        c0, r0 = np.floor(c).astype(int), np.floor(r).astype(int)
        inside = (c0 >= 0) & (r0 >= 0) & (c0 + 1 < z.shape[1]) & (r0 + 1 < z.shape[0])
        c0, r0 = np.clip(c0, 0, z.shape[1] - 2), np.clip(r0, 0, z.shape[0] - 2)
        fc, fr = c - c0, r - r0
        v = (z[r0, c0] * (1 - fc) * (1 - fr) + z[r0, c0 + 1] * fc * (1 - fr) +
             z[r0 + 1, c0] * (1 - fc) * fr + z[r0 + 1, c0 + 1] * fc * fr)
        return np.where(inside, v, np.nan)
    return at, float(f.attrs["spacing"])


def check_frame(xmf, h5path):
    """ParaView's terrain points in the GeoTIFFs' frame: the surface layer's
    points, as Xdmf3ReaderS shows them, lie between the DEM surface at their
    (x, y) and one spacing below it (dem2bnd puts that layer dp/2 under the
    surface, along the normal). A missing origin would put them hundreds of
    metres off. Returns (bad, checked points, largest distance in dp)."""
    s = surface(h5path)
    if s is None:
        return None
    at, dp = s
    r = open_reader("Xdmf3ReaderS", xmf)
    r.UpdatePipelineInformation()
    r.UpdatePipeline(float(r.TimestepValues[0]) if hasattr(r.TimestepValues, "__len__")
                     else float(r.TimestepValues))
    bd = [d for d in leaves(servermanager.Fetch(r)) if d.GetPointData().HasArray("kind")]
    pv.Delete(r)
    if len(bd) != 1:
        return ["%d boundary blocks" % len(bd)], 0, float("nan")
    p, layer = points(bd[0]), arrays(bd[0])["layer"]
    p = p[layer == 0]
    below = at(p[:, 0], p[:, 1]) - p[:, 2]
    ok = np.isfinite(below)
    if ok.sum() == 0:
        return ["no surface-layer point over the grid"], 0, float("nan")
    below = below[ok] / dp
    bad = [] if (below.min() >= 0 and below.max() <= 1) else [
        "surface-layer points %.3g..%.3g dp below the DEM, expected 0..1" % (below.min(), below.max())]
    return bad, int(ok.sum()), float(below.max())


def main(argv):
    if len(argv) < 2:
        sys.stderr.write(__doc__)
        return 2
    fail = 0
    for xmf in argv[1:]:
        # the XDMF 3 readers resolve the HDF5 file's name against the .xmf's
        # folder and need one in the path ("./run.h5.xmf", not "run.h5.xmf")
        xmf = os.path.abspath(xmf)
        want = expected(xmf[:-4] if xmf.endswith(".xmf") else xmf)
        for kind in READERS:
            times, bad = check(kind, xmf, want)
            stress = " with stress" if any(want["stress"].values()) else ""
            if bad:
                fail = 1
                print("FAIL: %s %s: %s" % (kind, os.path.basename(xmf), "; ".join(bad[:6])))
            else:
                print("ok: %s %s: %d time steps (%.6g..%.6g s), %d fluid points and cells%s, "
                      "%d boundary points, coordinates with the origin within %g m" % (
                          kind, os.path.basename(xmf), len(times), times[0], times[-1],
                          want["n"], stress, want["nb"], TOL))
        frame = check_frame(xmf, xmf[:-4] if xmf.endswith(".xmf") else xmf)
        if frame is not None:
            bad, nchecked, worst = frame
            if bad:
                fail = 1
                print("FAIL: %s in the GeoTIFFs' frame: %s" % (os.path.basename(xmf), "; ".join(bad)))
            else:
                print("ok: %s in the GeoTIFFs' frame: %d surface-layer points between the DEM "
                      "(/terrain/elevation, bilinear) and 1 dp below it (the deepest %.3g dp)" % (
                          os.path.basename(xmf), nchecked, worst))
        if want["dim"] == 3 and want["nb"]:
            name = os.path.basename(xmf)
            stem = (name[: -len(".run.h5.xmf")] if name.endswith(".run.h5.xmf") else
                    name[: -len(".h5.xmf")] if name.endswith(".h5.xmf") else name)
            png = os.path.join(os.path.dirname(xmf), "paraview-%s.png" % stem)
            bad, w, h, off, fluid, t = render(xmf, png)
            if not bad and off < MIN_BACKGROUND_OFF * w * h:
                bad.append("%d pixels off the background, fewer than %g%% of %dx%d" % (
                    off, 100 * MIN_BACKGROUND_OFF, w, h))
            if not bad and fluid < MIN_FLUID:
                bad.append("%d coloured (fluid) pixels outside the legend, fewer than %d" % (
                    fluid, MIN_FLUID))
            if bad:
                fail = 1
                print("FAIL: render %s into %s: %s" % (name, png, "; ".join(bad)))
            else:
                print("ok: rendered %s at t = %.6g s into %s (%dx%d, %d non-background pixels, "
                      "%d coloured fluid pixels)" % (name, t, png, w, h, off, fluid))
    return fail


if __name__ == "__main__":
    sys.exit(main(sys.argv))
