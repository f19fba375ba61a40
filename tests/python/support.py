"""What the Python tests share: the paths ctest passes, the CLI, and exact convex overlap."""
import json
import math
import os
import subprocess
import unittest

import numpy as np

ASSETS = os.environ.get("MATRVO_ASSETS_DIR", "")
SANDBOX = os.environ.get("MATRVO_SANDBOX_EXE", "")


def require_cli(case: unittest.TestCase):
    # ctest always sets both; a missing one is a broken setup, not a reason to skip.
    case.assertTrue(os.path.isfile(SANDBOX), f"MATRVO_SANDBOX_EXE={SANDBOX!r} is not a file")
    case.assertTrue(os.path.isdir(ASSETS), f"MATRVO_ASSETS_DIR={ASSETS!r} is not a directory")


def sandbox(*args):
    """Runs the CLI; returns (exit code, stdout, stderr)."""
    p = subprocess.run([SANDBOX, *args], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def sandbox_json(*args):
    code, out, err = sandbox(*args)
    if code != 0:
        raise AssertionError(f"sandbox {' '.join(args)} exited {code}: {err}")
    return json.loads(out)


def cli_error(*args):
    """The message the CLI prints for bad input (after 'error: '), and checks its exit code 2."""
    code, _, err = sandbox(*args)
    if code != 2:
        raise AssertionError(f"sandbox {' '.join(args)} exited {code}, expected 2: {err}")
    line = [l for l in err.splitlines() if l.startswith("error: ")][-1]
    return line[len("error: "):]


def placed(outline, position, heading):
    """A local outline at a pose: rotated by heading about the origin, then translated."""
    c, s = math.cos(heading), math.sin(heading)
    rot = np.array([[c, -s], [s, c]])
    return outline @ rot.T + np.asarray(position)


def convex_overlap(a, b):
    """Exact separating-axis test of two convex polygons ((n, 2) arrays), closed sets: touching
    counts as overlap. Two convex sets are disjoint iff one edge normal separates them."""
    for poly in (a, b):
        edges = np.roll(poly, -1, axis=0) - poly
        normals = np.stack([edges[:, 1], -edges[:, 0]], axis=1)
        pa, pb = a @ normals.T, b @ normals.T
        if np.any(pa.max(axis=0) < pb.min(axis=0)) or np.any(pb.max(axis=0) < pa.min(axis=0)):
            return False
    return True


def signed_area(poly):
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))
