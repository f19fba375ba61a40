"""matrvo.Simulation: a ring of 20 convex agents crosses without touching, arrays match the
per-agent getters, removed handles raise."""
import math
import unittest

import numpy as np

import matrvo
from support import convex_overlap, placed

# Convex outlines, so that the separating-axis test of support.py is exact.
RECT = [[-1.0, -0.5], [1.0, -0.5], [1.0, 0.5], [-1.0, 0.5]]
TRIANGLE = [[-0.6, -0.5], [0.9, 0.0], [-0.6, 0.5]]
HEXAGON = [[0.6 * math.cos(k * math.pi / 3), 0.6 * math.sin(k * math.pi / 3)] for k in range(6)]
SQUARE = [[-0.4, -0.4], [0.4, -0.4], [0.4, 0.4], [-0.4, 0.4]]


class SeparatingAxisCheck(unittest.TestCase):
    """The overlap test the ring relies on, on hand-made cases."""

    def test_known_cases(self):
        sq = np.array(SQUARE)
        self.assertTrue(convex_overlap(sq, sq + [0.79, 0.0]))
        self.assertTrue(convex_overlap(sq, sq + [0.8, 0.0]))  # touching edges
        self.assertFalse(convex_overlap(sq, sq + [0.81, 0.0]))
        # Corner to corner along the diagonal: disjoint although the bounding discs overlap.
        self.assertFalse(convex_overlap(sq, sq + [0.81, 0.81]))
        # A square turned 45 degrees, its corner poking 1 cm into the other's right edge.
        d = placed(sq, (0.4 + 0.4 * math.sqrt(2) - 0.01, 0.0), math.pi / 4)
        self.assertTrue(convex_overlap(sq, d))
        d = placed(sq, (0.4 + 0.4 * math.sqrt(2) + 0.01, 0.0), math.pi / 4)
        self.assertFalse(convex_overlap(sq, d))


def ring(sim, shapes, count, radius):
    """count agents evenly on a circle, each facing and heading for the antipodal point."""
    ids, goals = [], []
    for k in range(count):
        a = 2 * math.pi * k / count
        p = radius * np.array([math.cos(a), math.sin(a)])
        ids.append(sim.add_agent(shapes[k % len(shapes)], p, heading=a + math.pi, goal=-p,
                                 max_speed=2.0, pref_speed=1.5, goal_radius=0.5))
        goals.append(-p)
    return ids, np.array(goals)


def first_overlap(sim, ids, outlines, reach):
    """The first pair of agents whose placed outlines overlap, or None. Pairs whose bounding
    discs are apart cannot overlap; the rest get the exact test."""
    pos, head = sim.positions(), sim.headings()
    n = len(ids)
    for i in range(n):
        for j in range(i + 1, n):
            if np.linalg.norm(pos[i] - pos[j]) > reach[i] + reach[j]:
                continue
            if convex_overlap(placed(outlines[i], pos[i], head[i]),
                              placed(outlines[j], pos[j], head[j])):
                return i, j
    return None


class Ring(unittest.TestCase):
    def run_ring(self, method):
        shapes = [matrvo.Shape(v, name=n) for n, v in
                  (("rect", RECT), ("triangle", TRIANGLE), ("hexagon", HEXAGON), ("square", SQUARE))]
        sim = matrvo.Simulation(method=method)
        ids, goals = ring(sim, shapes, 20, 12.0)
        self.assertEqual(sim.agents(), ids)
        outlines = [sim.shape(i).outline for i in ids]
        reach = [float(np.max(np.linalg.norm(o, axis=1))) for o in outlines]
        dt = 0.1
        steps = 0
        while steps < 1500:
            sim.step(dt)
            steps += 1
            hit = first_overlap(sim, ids, outlines, reach)
            self.assertIsNone(hit, f"{method}: outlines of agents {hit} overlap at step {steps}")
            if np.all(np.linalg.norm(sim.positions() - goals, axis=1) <= 0.5):
                break
        dist = np.linalg.norm(sim.positions() - goals, axis=1)
        self.assertTrue(np.all(dist <= 0.5), f"{method}: not at goal after {steps} steps: {dist}")
        self.assertTrue(all(sim.reached_goal(i) for i in ids))
        # Straight across is 24 m at 1.5 m/s, 16 s: the detour costs time but not minutes.
        self.assertGreater(steps * dt, 24.0 / 2.0)
        self.assertAlmostEqual(sim.time, steps * dt, places=9)
        return steps

    def test_matrvo_ring_reaches_goals_without_overlap(self):
        self.run_ring("matrvo")

    def test_matrvo_pre_ring_reaches_goals_without_overlap(self):
        self.run_ring("matrvo-pre")


class Arrays(unittest.TestCase):
    def setUp(self):
        self.shape = matrvo.Shape(RECT, name="rect")
        self.sim = matrvo.Simulation()
        self.ids = [self.sim.add_agent(self.shape, (3.0 * k, 0.5 * k), heading=0.1 * k,
                                       velocity=(0.2, -0.1 * k), goal=(3.0 * k, 20.0))
                    for k in range(5)]

    def assert_rows_match(self):
        sim = self.sim
        ids = sim.agents()
        pos, vel, head = sim.positions(), sim.velocities(), sim.headings()
        n = len(ids)
        self.assertEqual(len(sim), n)
        self.assertEqual((pos.shape, vel.shape, head.shape), ((n, 2), (n, 2), (n,)))
        for a in (pos, vel, head):
            self.assertEqual(a.dtype, np.float64)
        for k, i in enumerate(ids):
            self.assertEqual(tuple(pos[k]), sim.position(i))
            self.assertEqual(tuple(vel[k]), sim.velocity(i))
            self.assertEqual(head[k], sim.heading(i))

    def test_initial_state(self):
        self.assert_rows_match()
        self.assertEqual(self.sim.position(self.ids[2]), (6.0, 1.0))
        self.assertEqual(self.sim.velocity(self.ids[3]), (0.2, -0.1 * 3))
        self.assertEqual(self.sim.goal(self.ids[4]), (12.0, 20.0))

    def test_after_steps_and_removal(self):
        for _ in range(10):
            self.sim.step(0.1)
        self.assert_rows_match()
        self.sim.remove_agent(self.ids[1])
        self.assertEqual(self.sim.agents(), [self.ids[0]] + self.ids[2:])
        self.assert_rows_match()

    def test_integration_moves_by_the_new_velocity(self):
        sim = self.sim
        sim.compute_velocities(0.1)
        before = sim.positions()
        v = np.array([sim.new_velocity(i) for i in sim.agents()])
        sim.integrate(0.1)
        np.testing.assert_allclose(sim.positions(), before + 0.1 * v, rtol=0, atol=1e-12)


class Handles(unittest.TestCase):
    def setUp(self):
        self.sim = matrvo.Simulation()
        self.shape = matrvo.Shape(SQUARE)
        self.a = self.sim.add_agent(self.shape, (0.0, 0.0), goal=(5.0, 0.0))
        self.b = self.sim.add_agent(self.shape, (3.0, 3.0))

    def test_removed_handle_raises(self):
        sim, a = self.sim, self.a
        sim.remove_agent(a)
        self.assertFalse(sim.valid(a))
        self.assertTrue(sim.valid(self.b))
        calls = [lambda: sim.position(a), lambda: sim.velocity(a), lambda: sim.heading(a),
                 lambda: sim.goal(a), lambda: sim.set_goal(a, (1.0, 1.0)),
                 lambda: sim.set_state(a, (0, 0), 0.0, (0, 0)), lambda: sim.remove_agent(a),
                 lambda: sim.shape(a), lambda: sim.reached_goal(a)]
        for call in calls:
            with self.assertRaisesRegex(ValueError, "stale AgentId"):
                call()
        sim.step(0.1)  # the others carry on
        self.assertEqual(sim.agents(), [self.b])

    def test_reused_slot_does_not_revive_the_old_handle(self):
        self.sim.remove_agent(self.a)
        c = self.sim.add_agent(self.shape, (-3.0, 0.0))
        self.assertEqual(c.index, self.a.index)  # the freed slot
        self.assertNotEqual(c, self.a)
        self.assertNotEqual(hash(c), hash(self.a))
        self.assertEqual(self.sim.position(c), (-3.0, 0.0))
        with self.assertRaises(ValueError):
            self.sim.position(self.a)

    def test_bad_agent_values(self):
        with self.assertRaisesRegex(ValueError, "AgentDef: max_speed must be > 0"):
            self.sim.add_agent(self.shape, (0.0, 0.0), max_speed=-1.0)
        with self.assertRaisesRegex(ValueError, "AgentDef: position is not finite"):
            self.sim.add_agent(self.shape, (float("nan"), 0.0))
        with self.assertRaisesRegex(TypeError, "unexpected keyword argument 'max_sped'"):
            self.sim.add_agent(self.shape, (0.0, 0.0), max_sped=1.0)
        with self.assertRaisesRegex(ValueError, "unknown heading_policy"):
            self.sim.add_agent(self.shape, (0.0, 0.0), heading_policy="spin")
        with self.assertRaisesRegex(ValueError, "dt must be > 0"):
            self.sim.step(0.0)
        self.assertEqual(len(self.sim), 2)

    def test_params(self):
        with self.assertRaisesRegex(ValueError, "unknown method 'rvo'"):
            matrvo.Simulation(method="rvo")
        p = matrvo.SimParams()
        p.method = "orca"
        p.tau = 5.0
        p.liveness.enabled = False
        sim = matrvo.Simulation(p)
        self.assertEqual((sim.params.method, sim.params.tau, sim.params.liveness.enabled),
                         ("orca", 5.0, False))
        p.tau = -1.0
        with self.assertRaisesRegex(ValueError, "tau must be > 0"):
            sim.params = p

    def test_bad_obstacle(self):
        with self.assertRaisesRegex(matrvo.InputError, "not simple"):
            self.sim.add_obstacle([[0, 0], [1, 1], [1, 0], [0, 1]])
        o = self.sim.add_obstacle([[10, 10], [12, 10], [11, 12]])
        self.sim.remove_obstacle(o)
        with self.assertRaises(ValueError):
            self.sim.remove_obstacle(o)


if __name__ == "__main__":
    unittest.main()
