"""Does ParaView show a run's XDMF sidecar? Run with pvpython (no display
needed: the check reads, it renders nothing):

    pvpython scripts/clients/paraview_check.py RUN.h5.xmf [RUN2.h5.xmf ...]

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
    /boundary/position plus the origin within 1e-6 m.
Prints one line per reader and sidecar; exit status 1 when any check fails.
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
    return fail


if __name__ == "__main__":
    sys.exit(main(sys.argv))
