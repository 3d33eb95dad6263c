"""The structure of a run's XDMF sidecar, without ParaView (tests/cli/xdmf.sh;
scripts/clients/paraview_check.py opens it in ParaView's readers):

    python3 xdmf_structure.py RUN.h5.xmf [RUN.h5]

Parses the .xmf with xml.etree and reads the run file with h5py:
  - one temporal collection; each of its steps a spatial collection with a
    time, the times strictly increasing and equal to the run's distinct state
    times (the snapshots', and /run/final's when later than the last);
  - each step holds a `fluid` grid and, when /boundary has rows, a `boundary`
    grid, each a Polyvertex topology of N elements with a connectivity
    DataItem of N entries that holds 0..N-1;
  - the fluid's geometry is the step's state position plus the root's origin
    (in 2D only the elevation's), the boundary's /boundary/position plus it;
  - the fluid's point attributes include velocity, density, pressure, id,
    mass and material, and deviatoric_stress and yield_ratio when its state
    holds the stress; the boundary's normal, kind and id;
  - every DataItem names the run file and a dataset that exists there with
    the stated dimensions and number type.
Prints "ok: ..." or "FAIL: ..." with what is wrong; exit status 1 on failure.
"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

FLUID = ("velocity", "density", "pressure", "id", "mass", "material")
STRESS = ("deviatoric_stress", "yield_ratio")
BOUNDARY = ("normal", "kind", "id")
TYPES = {("Float", 8): "f8", ("Float", 4): "f4", ("Int", 8): "i8", ("Int", 4): "i4",
         ("UChar", 1): "u1"}


def states(f):
    out = [("/run/snapshots/" + k) for k in sorted(f["/run/snapshots"])]
    if "/run/final" in f:
        out.append("/run/final")
    return [(float(f[g].attrs["time"]), g) for g in out]


def main(xmf, h5path):
    bad = []
    f = h5py.File(h5path, "r")
    base = os.path.basename(h5path)
    dim = int(f.attrs["dim"])
    origin = np.array(f.attrs["origin"], dtype=float)
    add = origin if dim == 3 else np.array([0.0, 0.0, origin[2]])
    n = f["/fluid/position"].shape[0]
    nb = f["/boundary/position"].shape[0] if "/boundary/position" in f else 0
    want = []
    for t, g in states(f):
        if not want or t > want[-1][0]:
            want.append((t, g))

    def data(item, where):
        """The dataset a DataItem names, checked against its attributes."""
        if item.get("Format") != "HDF":
            bad.append("%s: DataItem Format %s, not HDF" % (where, item.get("Format")))
            return None
        fname, _, path = (item.text or "").strip().partition(":")
        if fname != base:
            bad.append("%s: DataItem names file %r, not %r" % (where, fname, base))
            return None
        if path not in f or not isinstance(f[path], h5py.Dataset):
            bad.append("%s: no dataset %s in %s" % (where, path, base))
            return None
        d = f[path]
        dims = tuple(int(x) for x in item.get("Dimensions", "").split())
        if dims != d.shape:
            bad.append("%s: %s Dimensions %s, the dataset has %s" % (where, path, dims, d.shape))
        t = TYPES.get((item.get("NumberType", "Float"), int(item.get("Precision", "4"))))
        if t is None or np.dtype(t) != d.dtype.newbyteorder("="):
            bad.append("%s: %s NumberType %s Precision %s, the dataset is %s" % (
                where, path, item.get("NumberType"), item.get("Precision"), d.dtype))
        return d[()]

    def grid(g, name, rows, where):
        topo = g.find("Topology")
        if topo is None or topo.get("TopologyType") != "Polyvertex":
            bad.append("%s: %s has no Polyvertex topology" % (where, name))
            return {}
        if topo.get("NumberOfElements") != str(rows):
            bad.append("%s: %s NumberOfElements %s, expected %d" % (
                where, name, topo.get("NumberOfElements"), rows))
        conn = topo.find("DataItem")
        if conn is None:
            bad.append("%s: %s topology has no connectivity" % (where, name))
        else:
            c = data(conn, where + " " + name + " connectivity")
            if c is not None and not np.array_equal(c, np.arange(rows)):
                bad.append("%s: %s connectivity is not 0..%d" % (where, name, rows - 1))
        geo = g.find("Geometry")
        if geo is None or geo.get("GeometryType") != "XYZ" or geo.find("DataItem") is None:
            bad.append("%s: %s has no XYZ geometry" % (where, name))
            pts = None
        else:
            pts = data(geo.find("DataItem"), where + " " + name + " geometry")
        attrs = {}
        for a in g.findall("Attribute"):
            if a.get("Center") != "Node":
                bad.append("%s: %s attribute %s is not point data" % (where, name, a.get("Name")))
            it = a.find("DataItem")
            v = data(it, "%s %s attribute %s" % (where, name, a.get("Name"))) if it is not None else None
            if v is not None and v.shape[0] != rows:
                bad.append("%s: %s attribute %s has %d rows, not %d" % (
                    where, name, a.get("Name"), v.shape[0], rows))
            attrs[a.get("Name")] = v
        attrs[None] = pts
        return attrs

    root = ET.parse(xmf).getroot()
    top = root.findall("Domain/Grid")
    if len(top) != 1 or top[0].get("CollectionType") != "Temporal":
        bad.append("the Domain holds %d grids, not one temporal collection" % len(top))
        return bad, 0
    steps = top[0].findall("Grid")
    times = []
    for s in steps:
        tm = s.find("Time")
        times.append(float(tm.get("Value")) if tm is not None else float("nan"))
    if any(not (b > a) for a, b in zip(times, times[1:])) or any(np.isnan(times)):
        bad.append("times not strictly increasing: %s" % times)
    if len(times) != len(want) or any(a != t for a, (t, _) in zip(times, want)):
        bad.append("times %s, expected the distinct state times %s" % (times, [t for t, _ in want]))
    for s, (t, g) in zip(steps, want):
        where = "t = %.6g s" % t
        if s.get("GridType") != "Collection" or s.get("CollectionType") != "Spatial":
            bad.append("%s: the step is not a spatial collection" % where)
        grids = {x.get("Name"): x for x in s.findall("Grid")}
        if "fluid" not in grids:
            bad.append("%s: no fluid grid" % where)
        else:
            a = grid(grids["fluid"], "fluid", n, where)
            need = FLUID + (STRESS if "deviatoric_stress" in f[g] else ())
            missing = [x for x in need if x not in a]
            if missing:
                bad.append("%s: fluid lacks %s" % (where, ", ".join(missing)))
            p = a.get(None)
            if p is not None and p.shape == (n, 3) and \
                    not np.allclose(p, f[g]["position"][()] + add, rtol=0, atol=1e-6):
                bad.append("%s: fluid geometry is not %s/position plus the origin" % (where, g))
        if nb and "boundary" not in grids:
            bad.append("%s: no boundary grid" % where)
        elif nb:
            a = grid(grids["boundary"], "boundary", nb, where)
            missing = [x for x in BOUNDARY if x not in a]
            if missing:
                bad.append("%s: boundary lacks %s" % (where, ", ".join(missing)))
            p = a.get(None)
            if p is not None and p.shape == (nb, 3) and \
                    not np.allclose(p, f["/boundary/position"][()] + add, rtol=0, atol=1e-6):
                bad.append("%s: boundary geometry is not /boundary/position plus the origin" % where)
    return bad, len(steps)


if __name__ == "__main__":
    xmf = sys.argv[1]
    h5 = sys.argv[2] if len(sys.argv) > 2 else xmf[:-4]
    bad, nsteps = main(xmf, h5)
    if bad:
        print("FAIL: %s: %s" % (os.path.basename(xmf), "; ".join(bad[:5])))
        sys.exit(1)
    print("ok: %s: %d time steps, distinct and increasing, fluid and boundary grids with "
          "connectivity, absolute coordinates, every DataItem in the run file" % (
              os.path.basename(xmf), nsteps))
