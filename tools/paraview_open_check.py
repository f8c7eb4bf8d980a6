"""Opens GeoSPH's particles.xdmf with each of ParaView's XDMF readers and checks what they show.

Run with pvpython (Debian: apt-get install paraview python3-paraview python3-h5py):

    pvpython tools/paraview_open_check.py RUN/particles.xdmf[:NAME,NAME...] ...

For every file and each reader (XDMFReader, the legacy one; Xdmf3ReaderS and Xdmf3ReaderT), at the
first and the last time of the file: the reader reports one time per snapshot; its points are the
snapshot's particles (count and positions, read from the HDF5 snapshot with h5py); every point
lies in a cell, and ExtractSurface (what a representation draws) keeps every point: a grid
of points without cells, which the Xdmf3 readers make of a Polyvertex topology without
connectivity, is drawn as nothing; every dataset the file's Attributes name, and the NAMEs given
after the file, is a point array with the snapshot's values and its number of components (a
Tensor6 dataset is 6 components, or 9 in the legacy reader, which makes the full tensor).

Each reader opens each file in a child pvpython, so a reader that crashes is named too. Exits 1
with one 'FAIL reader file: what' line per problem.
"""
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

READERS = ("XDMFReader", "Xdmf3ReaderS", "Xdmf3ReaderT")
TENSOR6_AS_9 = (0, 1, 2, 1, 3, 4, 2, 4, 5)  # xx xy xz yy yz zz into a row-major 3 x 3


def snapshots(xmf):
    """The file's grids: (time, HDF5 file, {attribute name: (dataset, type)})."""
    out = []
    base = os.path.dirname(os.path.abspath(xmf))
    for grid in ET.parse(xmf).getroot().iter("Grid"):
        if grid.get("GridType", "Uniform") != "Uniform":
            continue
        geo = grid.find("Geometry/DataItem")
        h5, _, _ = geo.text.strip().partition(":")
        attrs = {}
        for a in grid.findall("Attribute"):
            item = a.find("DataItem")
            attrs[a.get("Name")] = (item.text.strip().partition(":")[2].lstrip("/"),
                                    a.get("AttributeType", "Scalar"))
        out.append((float(grid.find("Time").get("Value")), os.path.join(base, h5), attrs))
    return out


def check(reader_name, xmf, required):
    """Every problem the reader shows with the file, and what it showed, as strings."""
    import numpy as np
    try:
        import h5py
    except ImportError:
        return ["h5py is missing from pvpython's Python (apt-get install python3-h5py)"], []
    from paraview import simple, servermanager
    from vtk.numpy_interface import dataset_adapter as dsa

    grids = snapshots(xmf)
    if not grids:
        return ["the file lists no snapshot"], []
    path = os.path.abspath(xmf)  # the Xdmf3 readers resolve the HDF5 files against its folder
    if reader_name == "XDMFReader":
        reader = simple.XDMFReader(FileNames=[path])
    else:
        reader = getattr(simple, reader_name)(FileName=[path])
    surface = simple.ExtractSurface(Input=reader)
    times = list(reader.TimestepValues or [])
    problems, seen = [], []
    if len(times) != len(grids):
        problems.append(f"{len(times)} times, the file has {len(grids)} snapshots")
    for k in sorted({0, len(grids) - 1}):
        t, h5, attrs = grids[k]
        at = f"t = {t:g} ({os.path.basename(h5)})"
        with h5py.File(h5, "r") as f:
            x = f["position"][()]
            n = x.shape[0]
            names = dict(attrs)
            for name in required:
                names.setdefault(name, (name, "Scalar"))
            data = {name: f[ds][()] if ds in f else None for name, (ds, _) in names.items()}
        reader.UpdatePipeline(t)
        grid = servermanager.Fetch(reader)
        if grid.IsA("vtkMultiBlockDataSet") or grid.IsA("vtkCompositeDataSet"):
            problems.append(f"{at}: a composite data set ({grid.GetClassName()}), not one grid")
            continue
        w = dsa.WrapDataObject(grid)
        points = grid.GetNumberOfPoints()
        if points != n:
            problems.append(f"{at}: {points} points, the snapshot has {n} particles")
        elif n and not np.allclose(w.Points, x, rtol=1e-6, atol=1e-9):
            problems.append(f"{at}: the points are not the snapshot's positions")
        used = 0
        if grid.GetNumberOfCells() and grid.IsA("vtkUnstructuredGrid"):
            cells = grid.GetCells().GetConnectivityArray()
            used = np.unique(dsa.vtkDataArrayToVTKArray(cells)).size
        if used != n:
            problems.append(f"{at}: {grid.GetNumberOfCells()} cells holding {used} of the "
                            f"{n} particles (points without a cell are not drawn)")
        seen.append(f"t = {t:g}: {points} points, {grid.GetNumberOfCells()} cells, "
                    f"{len(w.PointData.keys())} arrays")
        surface.UpdatePipeline(t)
        drawn = surface.GetDataInformation().GetNumberOfPoints()
        if drawn != n:
            problems.append(f"{at}: ExtractSurface keeps {drawn} of the {n} particles")
        for name, (ds, kind) in sorted(names.items()):
            want = data[name]
            if want is None:
                problems.append(f"{at}: the snapshot lacks dataset '{ds}' (array '{name}')")
                continue
            if name not in w.PointData.keys():
                problems.append(f"{at}: no point array '{name}'")
                continue
            got = np.asarray(w.PointData[name]).reshape(n, -1)
            cols = 1 if want.ndim == 1 else want.shape[1]
            want = want.reshape(n, cols)
            if cols == 6 and got.shape[1] == 9 and reader_name == "XDMFReader":
                want = want[:, TENSOR6_AS_9]
            if got.shape[1] != want.shape[1]:
                problems.append(f"{at}: array '{name}' has {got.shape[1]} components, "
                                f"the dataset {cols}")
            elif not np.allclose(got, want, rtol=1e-6, atol=0):
                problems.append(f"{at}: array '{name}' differs from the dataset")
    simple.Delete(surface)
    simple.Delete(reader)
    return problems, seen


def child(reader_name, xmf, required):
    try:
        problems, seen = check(reader_name, xmf, required)
    except Exception as e:  # a reader error is a failure of this reader, not of the check
        problems, seen = [f"{type(e).__name__}: {e}"], []
    for p in problems:
        print(f"FAIL {reader_name} {xmf}: {p}", flush=True)
    if not problems:
        print(f"ok   {reader_name} {xmf}: " + "; ".join(seen), flush=True)
    return 1 if problems else 0


def main(argv):
    if len(argv) >= 4 and argv[0] == "--child":
        return child(argv[1], argv[2], [s for s in argv[3][len("need="):].split(",") if s])
    if not argv or argv[0].startswith("-"):
        print(__doc__)
        return 2
    pvpython = os.environ.get("PVPYTHON", "pvpython")
    failed = 0
    for arg in argv:
        xmf, required = arg, ""
        head, sep, tail = arg.rpartition(":")
        if sep and "/" not in tail and head.endswith((".xdmf", ".xmf")):
            xmf, required = head, tail
        if not os.path.isfile(xmf):
            print(f"FAIL {xmf}: no such file")
            failed += 1
            continue
        for reader_name in READERS:
            # (never an empty argument: pvpython crashes decoding one)
            cmd = [pvpython, os.path.abspath(__file__), "--child", reader_name, xmf,
                   "need=" + required]
            r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            lines = [s for s in r.stdout.splitlines() if s.startswith(("FAIL ", "ok   "))]
            print("\n".join(lines), flush=True)
            if r.returncode != 0 and not any(s.startswith("FAIL ") for s in lines):
                tail_out = "\n  ".join(r.stdout.splitlines()[-8:])
                print(f"FAIL {reader_name} {xmf}: pvpython exited with status {r.returncode} "
                      f"(a crash of the reader?); its last lines:\n  {tail_out}", flush=True)
            failed += r.returncode != 0
    if failed:
        print(f"paraview_open_check: {failed} reader/file pairs failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
