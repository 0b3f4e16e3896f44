"""Shared helpers of the cli tests (tests/cli/*.py).

Every test script is called as

    <python with h5py> <script>.py <path to tumble> <work dir>

It deletes and recreates its work dir, runs `tumble` as a user would
(subprocess, real files), and records every failed check instead of stopping
at the first, so one run reports everything that is wrong. `finish()` exits 1
if any check failed (CTest then reports the test as failed), 0 otherwise.
"""
import hashlib
import struct
import zlib
import os
import shlex
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
CASES = os.path.join(HERE, "cases")
REPO = os.path.dirname(os.path.dirname(HERE))
TINY_BLENDER = os.path.join(CASES, "tiny_blender.toml")

_failures = []

# The suite runs tumble on one OpenMP thread. CI machines have 2 cores,
# often shared: under oversubscription the spinning barriers of a 2-thread
# run make a 3 s blender run take 40 s. Results do not depend on the thread
# count (deterministic accumulation; tests threads_1/threads_2 check that).
DEFAULT_GLOBAL_ARGS = ("--threads", "1")


def check(condition, message, quiet=False):
    """Records a failed check (and prints it); returns the condition. quiet:
    print only a failure (checks repeated for every row of a table)."""
    if condition:
        if not quiet:
            print("ok:   " + message)
    else:
        print("FAIL: " + message)
        _failures.append(message)
    return bool(condition)


def fatal(message):
    """A failure after which the rest of the script cannot run."""
    check(False, message)
    finish()


def finish():
    if _failures:
        print(f"\n{len(_failures)} check(s) failed:")
        for f in _failures:
            print("  - " + f)
        sys.exit(1)
    print("\nall checks passed")
    sys.exit(0)


class Context:
    def __init__(self):
        if len(sys.argv) != 3:
            print(f"usage: {sys.argv[0]} <tumble executable> <work dir>")
            sys.exit(2)
        self.tumble = os.path.abspath(sys.argv[1])
        self.work = os.path.abspath(sys.argv[2])
        if not os.access(self.tumble, os.X_OK):
            fatal(f"{self.tumble} is not an executable")
        shutil.rmtree(self.work, ignore_errors=True)
        os.makedirs(self.work)
        # Voxelised grids are a pure function of the geometry (keyed by its
        # parameters), so all cli tests share one cache next to their work
        # dirs; writes into it are atomic, so parallel tests are safe.
        self.grid_cache = os.path.join(os.path.dirname(self.work), "grid-cache")
        os.makedirs(self.grid_cache, exist_ok=True)

    def path(self, *parts):
        return os.path.join(self.work, *parts)

    def tumble_cmd(self, args, global_args=None):
        return [self.tumble, *(DEFAULT_GLOBAL_ARGS if global_args is None else global_args), *args]

    def run(self, args, cwd=None, global_args=None, timeout=600, show=True):
        """Runs tumble; returns (returncode, stdout, stderr)."""
        cmd = self.tumble_cmd(args, global_args)
        start = time.monotonic()
        p = subprocess.run(cmd, cwd=cwd or self.work, capture_output=True, text=True, timeout=timeout)
        took = time.monotonic() - start
        if show:
            print(f"$ {shlex.join(cmd)}   # rc {p.returncode}, {took:.1f} s")
            for name, text in (("stdout", p.stdout), ("stderr", p.stderr)):
                lines = text.strip().splitlines()
                if lines:
                    tail = lines[-15:]
                    print(f"  [{name}{', last 15 lines' if len(lines) > 15 else ''}]")
                    for line in tail:
                        print("    " + line)
        return p.returncode, p.stdout, p.stderr

    def blender_args(self):
        """--set options every blender run of the suite gets."""
        return ["--set", f"grid.cache_dir={self.grid_cache}"]

    def run_blender(self, out_dir, extra=(), case=TINY_BLENDER, expect_rc=0, what="blender run"):
        rc, out, err = self.run(["run", case, "--out", out_dir, "--quiet", *self.blender_args(), *extra])
        if not check(rc == expect_rc, f"{what}: exit code {rc} (expected {expect_rc})"):
            fatal(f"{what} failed; cannot check its outputs")
        return out, err


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 16), b""):
            h.update(block)
    return h.hexdigest()


def tree_hashes(root):
    """{relative path: sha256 or 'dir'} of everything under root."""
    out = {}
    for dirpath, dirnames, filenames in os.walk(root):
        for d in dirnames:
            out[os.path.relpath(os.path.join(dirpath, d), root)] = "dir"
        for f in filenames:
            p = os.path.join(dirpath, f)
            out[os.path.relpath(p, root)] = sha256(p)
    return out


def read_csv(path):
    """(header list, rows as list of lists of strings) of a tumble CSV."""
    with open(path) as f:
        lines = [line.rstrip("\n") for line in f if line.strip()]
    if not lines:
        return [], []
    header = lines[0].split(",")
    return header, [line.split(",") for line in lines[1:]]


def csv_columns(path):
    """{column: list of strings} of a tumble CSV."""
    header, rows = read_csv(path)
    return {name: [r[i] for r in rows] for i, name in enumerate(header)}


PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def is_png(path):
    try:
        with open(path, "rb") as f:
            return f.read(8) == PNG_SIGNATURE
    except OSError:
        return False


def png_pixels(path):
    """(width, height, rows of RGB(A) bytes) of an 8-bit RGB or RGBA PNG,
    decoded here (zlib and the five PNG filters) so the check needs no
    imaging library."""
    data = open(path, "rb").read()
    if data[:8] != PNG_SIGNATURE:
        return None
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                return None
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, rows, prev = zlib.decompress(idat), width * bpp, [], bytearray(width * bpp)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, bpp, rows


def count_colour(decoded, rgb, tol=0):
    """Pixels of png_pixels output within tol of the colour rgb in each channel."""
    width, height, bpp, rows = decoded
    count = 0
    for row in rows:
        for x in range(0, width * bpp, bpp):
            if all(abs(row[x + c] - rgb[c]) <= tol for c in range(3)):
                count += 1
    return count


def import_h5py():
    try:
        import h5py  # noqa: F401
        import numpy  # noqa: F401
    except ImportError as e:  # a missing module must fail the test, not skip it
        fatal(f"cannot import h5py/numpy ({e}); install python3-h5py or set TUMBLE_H5PY_PYTHON")
    import h5py
    import numpy
    return h5py, numpy


SEAL_MAGIC = b"tumble sealed hdf5 1\n"


def reseal(path):
    """Rewrites tumble's whole-file seal (src/io/file_seal.hpp: the 512-byte
    HDF5 user block holding the CRC-32 of the rest) after h5py changed the
    content, as a tool that knows the format would; the tests that change a
    checkpoint on purpose call it so that the checks behind the seal are
    reached. A file without a seal is left as it is."""
    import zlib
    with open(path, "r+b") as f:
        if not f.read(512).startswith(SEAL_MAGIC):
            return
        rest = f.read()
        block = SEAL_MAGIC + b"crc32 %08x\nbytes %d\n" % (zlib.crc32(rest) & 0xFFFFFFFF, 512 + len(rest))
        f.seek(0)
        f.write(block.ljust(512, b"\0"))


def attr_text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def lacey(keys, species, min_particles):
    """The Lacey index as src/analysis/mixing_indices.hpp defines it,
    computed independently: keys is one row of integer cell coordinates per
    particle, species 0 (A) or 1 (B). Returns (M, cells_used, n_mean)."""
    import numpy as np
    n = len(species)
    p = float(np.count_nonzero(species == 0)) / n
    _, inverse = np.unique(keys, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    counts = np.bincount(inverse)
    a = np.bincount(inverse, weights=(species == 0).astype(float))
    used = counts >= min_particles
    c = a[used] / counts[used]
    s2 = float(np.sum(counts[used] * (c - p) ** 2) / np.sum(counts[used]))
    n_mean = float(np.sum(counts[used])) / int(np.count_nonzero(used))
    s0 = p * (1 - p)
    return (s0 - s2) / (s0 - s0 / n_mean), int(np.count_nonzero(used)), n_mean


# The tote's default dimensions (docs/case-format.md [blender]); the cli
# cases leave them at their defaults.
TOTE_BIN_WIDTH, TOTE_BIN_HEIGHT, TOTE_HOPPER_HEIGHT = 0.250, 0.155, 0.150


def analysis_geometry(case):
    """(axis, centre, grid origin) of the mixing analysis of a blender case
    with the default tote: the axis turned axis_offset_deg about z from x,
    the centre on the axis at bin_height/2, the 3-D grid's origin at the
    lower corner of the tote's bounding box."""
    import math
    import numpy as np
    a = math.radians(float(case["blender"].get("axis_offset_deg", 30.0)))
    axis = np.array([math.cos(a), math.sin(a), 0.0])
    centre = np.array([0.0, 0.0, 0.5 * TOTE_BIN_HEIGHT])
    origin = np.array([-0.5 * TOTE_BIN_WIDTH, -0.5 * TOTE_BIN_WIDTH, -TOTE_HOPPER_HEIGHT])
    return axis, centre, origin
