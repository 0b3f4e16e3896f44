#!/usr/bin/env python3
"""Independent reader for a tumble snapshot series (h5py + xml.etree).

Usage: check_snapshots.py <series directory>

Checks the series that tests/io/write_sample_series.cpp writes: the frame
files (particle count, dataset names, shapes, dtypes, attributes, values from
the formulas stated there) and the XDMF index (a temporal collection whose
every DataItem names an existing dataset with the stated dimensions and
type). Prints every problem found and exits 1 if there was any, 0 otherwise.
"""
import os
import sys
import xml.etree.ElementTree as ET

try:
    import h5py
    import numpy as np
except ImportError as e:  # a missing module must fail the test, not skip it
    print(f"FAIL: cannot import h5py/numpy: {e}")
    sys.exit(1)

FRAMES = 4
BASENAME = "particles"
# dataset -> (dtype, components); components 0 means a 1-D array
FIELDS = {
    "position": ("<f8", 3),
    "position_body": ("<f8", 3),
    "velocity": ("<f8", 3),
    "angular_velocity": ("<f8", 3),
    "radius": ("<f8", 0),
    "species": ("<i4", 0),
    "id": ("<i8", 0),
}
# The Polyvertex connectivity (0 .. n-1), named by the Topology, not an Attribute.
DATASETS = dict(FIELDS, vertex_cells=("<i4", 0))
XDMF_TYPES = {"<f8": ("Float", "8"), "<i4": ("Int", "4"), "<i8": ("Int", "8")}

problems = []


def fail(msg):
    problems.append(msg)
    print("FAIL: " + msg)


def expected_frame(k):
    """The formulas of write_sample_series.cpp, evaluated with the same IEEE
    operations in the same order, so equality is exact."""
    n = 40 + 5 * k
    i = np.arange(n)
    di = i.astype(np.float64)
    x = di * 1e-3
    kk = np.full(n, float(k))
    return {
        "n": n,
        "time": 0.1 * (k + 1),
        "revolutions": 0.5 * (0.1 * (k + 1)),
        "step": 1000 * (k + 1),
        "position": np.stack([x + 0.01 * k, 2 * x, 3 * x], axis=1),
        "position_body": np.stack([x, -x, 0.5 * kk], axis=1),
        "velocity": np.stack([np.full(n, 0.1 * k), x, -x], axis=1),
        "angular_velocity": np.stack([di, -di, kk], axis=1),
        "radius": 1e-3 * (1 + i % 3).astype(np.float64),
        "species": (i % 2).astype(np.int32),
        "id": (10**12 + i).astype(np.int64),
        "vertex_cells": i.astype(np.int32),
    }


def check_frame(path, k):
    name = os.path.basename(path)
    exp = expected_frame(k)
    n = exp["n"]
    with h5py.File(path, "r") as f:
        if set(f.keys()) != set(DATASETS):
            fail(f"{name}: datasets {sorted(f.keys())}, expected {sorted(DATASETS)}")
        attrs = dict(f.attrs)
        fmt = attrs.get("format")
        if isinstance(fmt, bytes):
            fmt = fmt.decode()
        if fmt != "tumble snapshot 1":
            fail(f"{name}: attribute format = {fmt!r}")
        for key in ("time", "revolutions"):
            v = attrs.get(key)
            if v is None or np.asarray(v).dtype != np.float64 or float(v) != exp[key]:
                fail(f"{name}: attribute {key} = {v!r}, expected {exp[key]!r} (float64)")
        for key, want in (("step", exp["step"]), ("n", n)):
            v = attrs.get(key)
            if v is None or np.asarray(v).dtype != np.int64 or int(v) != want:
                fail(f"{name}: attribute {key} = {v!r}, expected {want} (int64)")
        for field, (dtype, comps) in DATASETS.items():
            if field not in f:
                continue
            d = f[field]
            shape = (n, comps) if comps else (n,)
            if d.shape != shape:
                fail(f"{name}: dataset '{field}' has shape {d.shape}, expected {shape}")
                continue
            if d.dtype.str != dtype:
                fail(f"{name}: dataset '{field}' has dtype {d.dtype.str}, expected {dtype}")
                continue
            if not np.array_equal(d[()], exp[field]):
                bad = tuple(int(v) for v in np.argwhere(d[()] != exp[field])[0])
                fail(f"{name}: dataset '{field}' differs from its formula first at {bad}")


def check_xdmf(directory):
    path = os.path.join(directory, BASENAME + ".xdmf")
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        fail(f"{path}: not readable XML: {e}")
        return
    collection = root.find("Domain/Grid")
    if collection is None or collection.get("CollectionType") != "Temporal":
        fail(f"{path}: no temporal collection under Domain")
        return
    grids = collection.findall("Grid")
    if len(grids) != FRAMES:
        fail(f"{path}: {len(grids)} grids, expected {FRAMES}")
    for k, grid in enumerate(grids):
        exp = expected_frame(k)
        where = f"{os.path.basename(path)} grid {k}"
        time = grid.find("Time")
        if time is None or float(time.get("Value", "nan")) != exp["time"]:
            fail(f"{where}: time {None if time is None else time.get('Value')}, expected {exp['time']!r}")
        topo = grid.find("Topology")
        if (topo is None or topo.get("TopologyType") != "Polyvertex" or topo.get("NumberOfElements") != str(exp["n"])
                or topo.get("NodesPerElement") != "1"):
            fail(f"{where}: topology is not a Polyvertex of {exp['n']} one-node cells")
        connectivity = topo.find("DataItem") if topo is not None else None
        geometry = grid.find("Geometry")
        if geometry is None or geometry.get("GeometryType") != "XYZ":
            fail(f"{where}: no XYZ geometry")
        named = {"position": geometry.find("DataItem") if geometry is not None else None,
                 "vertex_cells": connectivity}
        for attribute in grid.findall("Attribute"):
            comps = FIELDS.get(attribute.get("Name"), (None, None))[1]
            want_type = "Vector" if comps == 3 else "Scalar"
            if attribute.get("AttributeType") != want_type or attribute.get("Center") != "Node":
                fail(f"{where}: attribute {attribute.get('Name')} is not a {want_type} on nodes")
            named[attribute.get("Name")] = attribute.find("DataItem")
        if set(named) != set(DATASETS):
            fail(f"{where}: describes {sorted(named)}, expected {sorted(DATASETS)}")
        for field, item in named.items():
            if item is None or field not in DATASETS:
                fail(f"{where}: '{field}' has no DataItem or is unknown")
                continue
            file_name, _, dataset = item.text.strip().partition(":/")
            if file_name != f"{BASENAME}_{k:06d}.h5":
                fail(f"{where}: '{field}' points to {file_name}, expected {BASENAME}_{k:06d}.h5")
            h5_path = os.path.join(directory, file_name)
            if item.get("Format") != "HDF" or not os.path.isfile(h5_path):
                fail(f"{where}: '{field}' names missing file {file_name}")
                continue
            with h5py.File(h5_path, "r") as f:
                if dataset not in f:
                    fail(f"{where}: dataset {file_name}:/{dataset} does not exist")
                    continue
                d = f[dataset]
                dims = tuple(int(v) for v in item.get("Dimensions", "").split())
                if dims != d.shape:
                    fail(f"{where}: {file_name}:/{dataset} stated {dims}, stored {d.shape}")
                if (item.get("NumberType"), item.get("Precision")) != XDMF_TYPES.get(d.dtype.str):
                    fail(f"{where}: {file_name}:/{dataset} stated {item.get('NumberType')}"
                         f"/{item.get('Precision')}, stored {d.dtype.str}")


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    directory = sys.argv[1]
    if not os.path.isdir(directory):
        fail(f"{directory}: no such directory")
        return 1
    frame_files = sorted(
        os.path.join(directory, f)
        for f in os.listdir(directory)
        if f.startswith(BASENAME + "_") and f.endswith(".h5")
    )
    if len(frame_files) != FRAMES:
        fail(f"{directory}: {len(frame_files)} frame files, expected {FRAMES}")
    leftovers = [f for f in os.listdir(directory) if ".tmp-" in f]
    if leftovers:
        fail(f"{directory}: temporaries left behind: {leftovers}")
    for k, path in enumerate(frame_files[:FRAMES]):
        if os.path.basename(path) != f"{BASENAME}_{k:06d}.h5":
            fail(f"{path}: expected frame file {BASENAME}_{k:06d}.h5")
            continue
        check_frame(path, k)
    check_xdmf(directory)
    if problems:
        print(f"{len(problems)} problem(s) in {directory}")
        return 1
    print(f"OK: {len(frame_files)} frames and the XDMF index in {directory}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
