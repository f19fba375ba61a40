"""matrvo.Shape: validation with the engine's messages, CTMAT, proxies and area ratios."""
import json
import math
import os
import tempfile
import unittest

import numpy as np

import matrvo
from support import ASSETS, cli_error, require_cli, sandbox_json, signed_area

RECT = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]
BOW_TIE = [[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]
TWO = [[0.0, 0.0], [1.0, 0.0]]


def tuple_contains(c1, c2, p):
    """Whether p lies in the hull of discs c1, c2 (x, y, r): the union over t of the discs
    D((1-t) c1 + t c2, (1-t) r1 + t r2). r(t) - |p - c(t)| is concave in t, so a ternary
    search finds its maximum."""
    a, b = np.asarray(c1, float), np.asarray(c2, float)

    def slack(t):
        c = (1 - t) * a + t * b
        return c[2] - math.hypot(p[0] - c[0], p[1] - c[1])

    lo, hi = 0.0, 1.0
    for _ in range(100):
        m1, m2 = lo + (hi - lo) / 3, hi - (hi - lo) / 3
        if slack(m1) < slack(m2):
            lo = m1
        else:
            hi = m2
    return max(slack(0.0), slack(1.0), slack(lo)) >= -1e-9


class ShapeFromVertices(unittest.TestCase):
    def test_rectangle_known_answers(self):
        s = matrvo.Shape(RECT, name="plank")
        self.assertEqual(s.name, "plank")
        self.assertAlmostEqual(s.area, 2.0, places=12)
        # Minimum enclosing disc of a 2 x 1 rectangle: its centre, half the diagonal.
        x, y, r = s.disc
        self.assertAlmostEqual(x, 1.0, places=9)
        self.assertAlmostEqual(y, 0.5, places=9)
        self.assertAlmostEqual(r, math.sqrt(1.25), places=9)
        # Minimum enclosing ellipse of a w x h rectangle: semi-axes w/sqrt2, h/sqrt2, so the
        # ratio is pi/2; the disc's is pi * 1.25 / 2.
        ratio = s.area_ratio
        self.assertEqual(set(ratio), {"ctmat", "disc", "ellipse"})
        self.assertAlmostEqual(ratio["disc"], math.pi * 1.25 / 2.0, places=9)
        self.assertAlmostEqual(ratio["ellipse"], math.pi / 2.0, places=6)
        # The union contains the outline, so its area is at least the outline's (up to the
        # 1e-4 error of the scanline area); it is far tighter than the disc.
        self.assertGreater(ratio["ctmat"], 1.0 - 1e-4)
        self.assertLess(ratio["ctmat"], ratio["ellipse"])
        self.assertAlmostEqual(ratio["ctmat"], s.ctmat_area / s.area, places=12)

    def test_clockwise_input_is_stored_counter_clockwise(self):
        s = matrvo.Shape(RECT[::-1])
        self.assertEqual(s.outline.shape, (4, 2))
        self.assertEqual(s.outline.dtype, np.float64)
        self.assertGreater(signed_area(s.outline), 0.0)

    def test_arrays_describe_the_ctmat(self):
        s = matrvo.Shape(RECT, max_tuples=3)
        self.assertEqual(s.circles.ndim, 2)
        self.assertEqual(s.circles.shape[1], 3)
        self.assertEqual(s.circles.dtype, np.float64)
        self.assertTrue(np.all(s.circles[:, 2] > 0))
        t = s.tuples
        self.assertEqual(t.shape[1], 2)
        self.assertTrue(np.issubdtype(t.dtype, np.integer))
        self.assertGreaterEqual(len(t), 1)
        self.assertLessEqual(len(t), 3)
        self.assertTrue(np.all((t >= 0) & (t < len(s.circles))))

    def test_tuples_cover_the_outline(self):
        # Theorem 1, checked here from the arrays alone: every sampled boundary point lies in
        # some tuple.
        s = matrvo.Shape([[0, 0], [3, 0], [3, 0.6], [1, 0.6], [1, 2], [0, 2]], name="L")
        circles = s.circles
        poly = s.outline
        for k in range(len(poly)):
            p, q = poly[k], poly[(k + 1) % len(poly)]
            for u in np.linspace(0.0, 1.0, 41):
                pt = (1 - u) * p + u * q
                self.assertTrue(any(tuple_contains(circles[i], circles[j], pt) for i, j in s.tuples),
                                f"boundary point {pt} outside every tuple")
        self.assertTrue(s.covers_boundary(1e-9))

    def test_mass_and_density(self):
        self.assertAlmostEqual(matrvo.Shape(RECT, density=3.0).mass, 6.0, places=12)
        self.assertEqual(matrvo.Shape(RECT, mass=80.0).mass, 80.0)
        with self.assertRaisesRegex(matrvo.InputError, "give either mass or density, not both"):
            matrvo.Shape(RECT, mass=1.0, density=1.0)


class BadVertices(unittest.TestCase):
    def cli_message(self, vertices):
        """What `sandbox ctmat` says about a file holding these vertices, with the file's name
        replaced by <input> (the name the module gives data passed from Python)."""
        require_cli(self)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "bad.json")
            with open(path, "w") as f:
                json.dump({"name": "bad", "vertices": vertices}, f)
            msg = cli_error("ctmat", path)
            self.assertTrue(msg.startswith(path + ": "), msg)
            with self.assertRaises(matrvo.InputError) as cm:
                matrvo.load_shape(path)
            self.assertEqual(str(cm.exception), msg)
            self.assertEqual(cm.exception.file, path)
            return "<input>" + msg[len(path):]

    def assert_refused(self, vertices, field, reason_part):
        with self.assertRaises(ValueError) as cm:
            matrvo.Shape(vertices, name="bad")
        e = cm.exception
        self.assertIsInstance(e, matrvo.InputError)
        self.assertEqual(e.file, "")
        self.assertEqual(e.field, field)
        self.assertIn(reason_part, e.reason)
        self.assertEqual(str(e), f"<input>: {field}: {e.reason}")
        return str(e)

    def test_self_intersecting(self):
        msg = self.assert_refused(BOW_TIE, "/vertices/2", "not simple")
        self.assertEqual(msg, self.cli_message(BOW_TIE))

    def test_fewer_than_three(self):
        msg = self.assert_refused(TWO, "/vertices", "at least 3 vertices, got 2")
        self.assertEqual(msg, self.cli_message(TWO))

    def test_nan_and_infinity(self):
        # A JSON file cannot hold NaN, so the known message of the engine's number check.
        nan = [[0.0, 0.0], [float("nan"), 0.0], [1.0, 1.0]]
        self.assertEqual(self.assert_refused(nan, "/vertices/1/0", "not finite"),
                         "<input>: /vertices/1/0: number is not finite")
        inf = [[0.0, 0.0], [1.0, 0.0], [1.0, float("inf")]]
        self.assert_refused(inf, "/vertices/2/1", "not finite")

    def test_pair_of_three_numbers(self):
        bad = [[0.0, 0.0], [1.0, 0.0, 5.0], [1.0, 1.0]]
        msg = self.assert_refused(bad, "/vertices/1", "expected an [x, y] pair")
        self.assertEqual(msg, self.cli_message(bad))

    def test_bad_ctmat_option(self):
        with self.assertRaisesRegex(matrvo.InputError, "phi: must be > 0"):
            matrvo.Shape(RECT, phi=0.0)
        with self.assertRaisesRegex(matrvo.InputError, "max_tuples"):
            matrvo.Shape(RECT, max_tuples=-1)


class ShippedShapes(unittest.TestCase):
    def assert_ellipse_close(self, mine, cli):
        # CGAL's Min_ellipse_2 picks its support points with the process's shared random
        # generator, so the rounded ellipse depends on the shapes built before it in the same
        # process (last bits only): equal to 1e-12, not bit for bit.
        self.assertEqual(set(mine["ellipse"]), set(cli["ellipse"]))
        for k, v in cli["ellipse"].items():
            self.assertAlmostEqual(mine["ellipse"][k], v, delta=1e-12 * max(1.0, abs(v)), msg=k)
        self.assertAlmostEqual(mine["area_ratio"]["ellipse"], cli["area_ratio"]["ellipse"],
                               delta=1e-12)
        for d in (mine, cli):
            del d["ellipse"], d["area_ratio"]["ellipse"]

    def test_to_dict_is_the_cli_document(self):
        require_cli(self)
        path = os.path.join(ASSETS, "shapes", "sedan.json")
        cli = sandbox_json("ctmat", path, "--json")["shapes"][0]
        self.assertIn("build_ms", cli)  # timing: the only key the module leaves out
        del cli["build_ms"]
        mine = matrvo.load_shape(path).to_dict()
        self.assertEqual(set(mine), set(cli))
        self.assert_ellipse_close(mine, cli)
        self.assertEqual(mine, cli)

    def test_max_tuples_matches_the_cli(self):
        require_cli(self)
        path = os.path.join(ASSETS, "shapes", "bus.json")
        cli = sandbox_json("ctmat", path, "--json", "--max-tuples", "4")["shapes"][0]
        mine = matrvo.load_shape(path, max_tuples=4)
        self.assertEqual(mine.tuples.tolist(), cli["tuples"])
        self.assertLessEqual(len(cli["tuples"]), 4)
        self.assertEqual(mine.area_ratio["ctmat"], cli["area_ratio"]["ctmat"])
        self.assertEqual(mine.area_ratio["disc"], cli["area_ratio"]["disc"])


if __name__ == "__main__":
    unittest.main()
