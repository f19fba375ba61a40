// Precomputed Minkowski-sum tables (paper Sec. 5): every entry contains the exact sum of the two
// tuples for random relative orientations inside its bin (exact containment of the four circles
// of the exact sum), entries are tight, the wrong bin is detectably wrong, and lookups put the
// entry where the agents are.
#include "steer/minkowski_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/swept_tuple.hpp"
#include "matrvo/shape_file.hpp"
#include "matrvo/simulation.hpp"
#include "shape/ctmat_margin.hpp"
#include "steer/velocity_obstacle.hpp"
#include "test_simulation_util.hpp"

namespace matrvo {
namespace {

Ctmat random_ctmat(std::mt19937& rng, int tuples) {
    std::uniform_real_distribution<double> ux(-2.5, 2.5), uy(-0.8, 0.8), ur(0.1, 0.9);
    Ctmat m;
    for (int i = 0; i <= tuples; ++i) m.circles.push_back({Vec2(ux(rng), uy(rng)), ur(rng)});
    for (int i = 0; i < tuples; ++i) m.tuples.push_back({i, i + 1});
    return m;
}

// The four circles of the exact sum B (+) (-A) (paper Sec. 4.2), world frame relative to x_A.
std::vector<Circle> exact_sum(const Ctmat& a, TupleIndex ta, double ha, const Ctmat& b,
                              TupleIndex tb, double hb, const Vec2& rel) {
    std::vector<Circle> out;
    for (int i : {ta.i, ta.j})
        for (int j : {tb.i, tb.j}) {
            const Circle& ca = a.circles[static_cast<size_t>(i)];
            const Circle& cb = b.circles[static_cast<size_t>(j)];
            const Vec2 pa = rotate(ca.c, std::cos(ha), std::sin(ha));
            const Vec2 pb = rotate(cb.c, std::cos(hb), std::sin(hb)) + rel;
            out.push_back({pb - pa, ca.r + cb.r});
        }
    return out;
}

std::vector<Circle> as_vector(const TableHull& h) {
    return {h.circles().begin(), h.circles().end()};
}

TEST(MinkowskiTable, EveryEntryContainsTheExactSumForAnglesInItsBin) {
    std::mt19937 rng(21);
    std::vector<Ctmat> shapes{random_ctmat(rng, 1), random_ctmat(rng, 3), random_ctmat(rng, 2)};
    shapes[0].tuples.push_back({0, 0});  // a one-circle tuple too
    MinkowskiTable table;
    for (const Ctmat& s : shapes) table.add_shape(s);
    ASSERT_EQ(table.bins(), 72);

    std::uniform_real_distribution<double> uf(0.0, 1.0), uh(-10, 10), up(-6, 6);
    std::size_t checked = 0;
    for (int sa = 0; sa < 3; ++sa)
        for (int sb = 0; sb < 3; ++sb)
            for (int ta = 0; ta < static_cast<int>(shapes[sa].tuples.size()); ++ta)
                for (int tb = 0; tb < static_cast<int>(shapes[sb].tuples.size()); ++tb)
                    for (int bin = 0; bin < table.bins(); ++bin) {
                        const int ka = table.kind(sa, ta), kb = table.kind(sb, tb);
                        for (int s = 0; s < 3; ++s) {
                            // Bin edges exactly, then random angles inside.
                            const double f = s == 0 ? 0.0 : uf(rng);
                            const double rel = (bin + f) * table.bin_width();
                            const double ha = uh(rng);
                            const double hb = ha + rel + (s == 2 ? -2 * kTwoPi : 0.0);
                            const Vec2 pos(up(rng), up(rng));
                            TableHull h;
                            table.lookup(ka, ha, kb, hb, pos, h);
                            const auto hull = as_vector(h);
                            for (const Circle& c :
                                 exact_sum(shapes[sa], shapes[sa].tuples[ta], ha, shapes[sb],
                                           shapes[sb].tuples[tb], hb, pos))
                                ASSERT_TRUE(hull_contains_circle(hull, c, 1e-11))
                                    << "kinds " << ka << "," << kb << " bin " << bin;
                            ++checked;
                        }
                    }
    EXPECT_GT(checked, 10000u);
}

TEST(MinkowskiTable, EntriesAreTightAndStoredInHullOrder) {
    std::mt19937 rng(4);
    const Ctmat s = random_ctmat(rng, 2);
    MinkowskiTable table;
    table.add_shape(s);
    // Support of an entry exceeds the exact sum at the bin's middle by at most the rotation of
    // B's far circle by half a bin plus the sagitta (a few centimetres for metre-sized tuples).
    std::uniform_real_distribution<double> uh(-3, 3);
    for (int bin = 0; bin < table.bins(); ++bin) {
        const double rel = (bin + 0.5) * table.bin_width();
        const double ha = uh(rng);
        TableHull h;
        table.lookup(0, ha, 1, ha + rel, Vec2(3, 1), h);
        const auto exact = exact_sum(s, s.tuples[0], ha, s, s.tuples[1], ha + rel, Vec2(3, 1));
        const Circle& c1 = s.circles[1];
        const Circle& c2 = s.circles[2];
        const double rho = (c1.c - c2.c).norm();  // B = tuple (1, 2): only one circle moves
        const double slack = 2 * rho * std::sin(table.bin_width() / 2) + 1e-9;
        for (int k = 0; k < 180; ++k) {
            const Vec2 n(std::cos(k * std::numbers::pi / 90), std::sin(k * std::numbers::pi / 90));
            EXPECT_LE(support(as_vector(h), n), support(exact, n) + slack);
        }
        // The stored normals are the tangent normals between consecutive circles: both circles
        // touch the tangent line with that normal.
        for (int i = 0; i < h.size() && h.size() > 1; ++i) {
            const Vec2& nn = h.normal(i);
            const Circle& c0 = h.circle(i);
            const Circle& c1 = h.circle((i + 1) % h.size());
            EXPECT_NEAR(c0.c.dot(nn) + c0.r, c1.c.dot(nn) + c1.r, 1e-9);
            EXPECT_NEAR(support(as_vector(h), nn), c0.c.dot(nn) + c0.r, 1e-9);
        }
    }
}

// The containment check above can fail: the neighbouring bin's entry misses the exact sum of
// an elongated tuple.
TEST(MinkowskiTable, WrongBinDoesNotContainTheSum) {
    Ctmat bus;
    bus.circles = {{Vec2(-4.5, 0), 1.2}, {Vec2(4.5, 0), 1.2}};
    bus.tuples = {{0, 1}};
    MinkowskiTable table;
    table.add_shape(bus);
    const int bin = 10;
    const double rel = (bin + 0.5) * table.bin_width();
    const auto entry = table.entry_circles(0, 0, bin + 1);
    const std::vector<Circle> wrong(entry.begin(), entry.end());
    // Exact sum in A's frame (h_A = 0) without the pivot translation.
    const Vec2 pivot = bus.circles[0].c;
    const auto exact = exact_sum(bus, bus.tuples[0], 0.0, bus, bus.tuples[0], rel,
                                 -rotate(pivot, std::cos(rel), std::sin(rel)));
    bool all_inside = true;
    for (const Circle& c : exact) all_inside = all_inside && hull_contains_circle(wrong, c, 1e-11);
    EXPECT_FALSE(all_inside);
    const auto right = table.entry_circles(0, 0, bin);
    for (const Circle& c : exact)
        EXPECT_TRUE(
            hull_contains_circle(std::vector<Circle>(right.begin(), right.end()), c, 1e-11));
}

TEST(MinkowskiTable, BinsSharingAndMemory) {
    MinkowskiTableOptions o;
    o.bin = std::numbers::pi / 18;
    MinkowskiTable table(o);
    EXPECT_EQ(table.bins(), 36);
    EXPECT_EQ(table.bin_of(0.0), 0);
    EXPECT_EQ(table.bin_of(-1e-12), 35);
    EXPECT_EQ(table.bin_of(kTwoPi + 0.01), 0);
    EXPECT_EQ(table.bin_of(std::numbers::pi / 18 * 3.5), 3);
    std::mt19937 rng(1);
    table.add_shape(random_ctmat(rng, 2));
    const std::size_t one = table.entry_count();
    EXPECT_EQ(one, 2u * 2u * 36u);
    table.add_shape(random_ctmat(rng, 3));
    EXPECT_EQ(table.kind_count(), 5);
    EXPECT_EQ(table.entry_count(), 5u * 5u * 36u);
    EXPECT_GT(table.memory_bytes(), table.entry_count() * sizeof(Circle));
    EXPECT_THROW(MinkowskiTable(MinkowskiTableOptions{0.0, 1}), std::invalid_argument);
    EXPECT_THROW(table.add_shape(Ctmat{}), std::invalid_argument);
}

}  // namespace
}  // namespace matrvo

namespace matrvo {
namespace {

// The same containment on the shipped outlines' CTMATs (whatever their tuple count).
TEST(MinkowskiTable, ShippedShapesContainExactSums) {
    std::vector<Ctmat> shapes;
    for (const char* name : {"sedan", "bus", "pedestrian", "l_robot"})
        shapes.push_back(make_shape_model(load_shape_file(std::string(MATRVO_ASSETS_DIR) +
                                                          "/shapes/" + name + ".json"))
                             .ctmat);
    MinkowskiTable table;
    for (const Ctmat& s : shapes) table.add_shape(s);
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> uh(-std::numbers::pi, std::numbers::pi), up(-15, 15);
    for (int trial = 0; trial < 4000; ++trial) {
        const int sa = trial % 4, sb = (trial / 4) % 4;
        const int ta = static_cast<int>(rng() % shapes[sa].tuples.size());
        const int tb = static_cast<int>(rng() % shapes[sb].tuples.size());
        const double ha = uh(rng), hb = uh(rng);
        const Vec2 pos(up(rng), up(rng));
        TableHull h;
        table.lookup(table.kind(sa, ta), ha, table.kind(sb, tb), hb, pos, h);
        const auto hull = as_vector(h);
        for (const Circle& c : exact_sum(shapes[sa], shapes[sa].tuples[ta], ha, shapes[sb],
                                         shapes[sb].tuples[tb], hb, pos))
            ASSERT_TRUE(hull_contains_circle(hull, c, 1e-10)) << "trial " << trial;
    }
}

}  // namespace
}  // namespace matrvo

// ---- matrvo-pre inside the simulation ----
namespace matrvo {
namespace {

// Head-on (lanes 1 m apart) and crossing encounters steered with matrvo-pre: both reach their
// goals and their exact outlines never touch.
TEST(MatrvoPre, EncountersReachGoalsWithoutExactOverlap) {
    const std::pair<const char*, const char*> pairs[] = {
        {"sedan", "sedan"}, {"bus", "bicycle"}, {"l_robot", "forklift"}};
    for (const auto& [na, nb] : pairs)
        for (int crossing = 0; crossing < 2; ++crossing) {
            SimParams p;
            p.method = Method::matrvo_pre;
            p.neighbour_dist = 15.0;
            Simulation sim(p);
            AgentDef a, b;
            a.shape = test::shape(na);
            b.shape = test::shape(nb);
            const double s = a.shape->disc.r + b.shape->disc.r + 8.0;
            a.position = Vec2(-s, crossing ? 0.0 : 0.5);
            a.goal = Vec2(s, crossing ? 0.0 : 0.5);
            b.position = crossing ? Vec2(0, -s - 1.0) : Vec2(s, -0.5);
            b.heading = crossing ? std::numbers::pi / 2 : std::numbers::pi;
            b.goal = crossing ? Vec2(0, s) : Vec2(-s, -0.5);
            a.goal_radius = b.goal_radius = 0.3;
            const AgentId ia = sim.add_agent(a), ib = sim.add_agent(b);
            for (int step = 0; step < 4000; ++step) {
                sim.step(0.05);
                ASSERT_FALSE(test::outlines_overlap(sim, ia, ib))
                    << na << "/" << nb << " crossing " << crossing << " t=" << sim.time();
                if (sim.reached_goal(ia) && sim.reached_goal(ib)) break;
            }
            EXPECT_TRUE(sim.reached_goal(ia) && sim.reached_goal(ib))
                << na << "/" << nb << " crossing " << crossing;
        }
}

// The table's half-planes are the exact ones up to the bin's conservativeness: with the same
// state, matrvo-pre gives one line per tuple pair like matrvo, each within a few centimetres
// per second of it (relative velocity space) for metre-sized tuples.
TEST(MatrvoPre, LinesMatchMatrvoUpToTheBin) {
    EXPECT_EQ(method_name(Method::matrvo_pre), "matrvo-pre");
    EXPECT_EQ(parse_method("matrvo-pre"), Method::matrvo_pre);
    SimParams p;
    p.method = Method::matrvo;
    Simulation sim(p);
    AgentDef a, b;
    a.shape = test::shape("sedan");
    b.shape = test::shape("bus");
    a.position = Vec2(0, 0);
    a.velocity = Vec2(1, 0);
    b.position = Vec2(9, 3);
    b.heading = 2.0;
    b.velocity = Vec2(-1, 0);
    const AgentId ia = sim.add_agent(a);
    sim.add_agent(b);
    const auto exact = sim.constraints(ia, 0.1);
    p.method = Method::matrvo_pre;
    sim.set_params(p);
    const auto pre = sim.constraints(ia, 0.1);
    ASSERT_EQ(exact.size(), pre.size());
    ASSERT_GT(exact.size(), 0u);
    // Directions within half a 5 degree bin (1 - cos 2.5 deg = 9.5e-4), offsets within 3 cm/s
    // (measured: at most 0.46 degrees and 5 mm/s for this pair).
    for (std::size_t i = 0; i < exact.size(); ++i) {
        EXPECT_NEAR(exact[i].direction.dot(pre[i].direction), 1.0,
                    1 - std::cos(2.5 * std::numbers::pi / 180));
        // Signed offset of the lines' points across the exact line.
        EXPECT_NEAR(cross(exact[i].direction, pre[i].point - exact[i].point), 0.0, 0.03);
    }
}

}  // namespace
}  // namespace matrvo

namespace matrvo {
namespace {

// Random poses of two multi-tuple agents a few metres apart.
struct PrePair {
    AgentDef a, b;
};

PrePair random_pre_pair(std::mt19937& rng, int trial) {
    std::uniform_real_distribution<double> ang(-std::numbers::pi, std::numbers::pi), off(-1.0, 1.0);
    PrePair p;
    p.a.shape = test::shape(trial % 2 ? "sedan" : "l_robot");
    p.b.shape = test::shape(trial % 3 ? "sedan" : "bus");
    p.a.heading = ang(rng);
    p.b.heading = ang(rng);
    const double d = p.a.shape->disc.r + p.b.shape->disc.r + 1.0 + 2.0 * (off(rng) + 1.0);
    const double dir = ang(rng);
    const Vec2 u(std::cos(dir), std::sin(dir));
    p.a.position = Vec2(off(rng), off(rng));
    p.b.position = p.a.position + d * u;
    p.a.velocity = u * 1.5 + Vec2(off(rng), off(rng));
    p.b.velocity = -u * 1.5 + Vec2(off(rng), off(rng));
    return p;
}

Vec2 line_normal(const HalfPlane& l) {
    return perp(l.direction);
}  // into the permitted side

// ORCA's guarantee (and Theorem 2) needs both agents of a pair to build their lines from the same
// velocity obstacle: A's line for tuple pair (i, j) and B's for (j, i) have opposite normals and
// opposite velocity changes u. The table's entry for (A, B) is a different over-approximation
// than the point reflection of its entry for (B, A) (the swept tuple is always the second
// agent's), so matrvo-pre must look the pair up once, in an order both agents agree on.
TEST(MatrvoPre, BothAgentsOfAPairUseTheSameVelocityObstacle) {
    std::mt19937 rng(11);
    for (Method m : {Method::matrvo, Method::matrvo_pre}) {
        for (int trial = 0; trial < 200; ++trial) {
            const PrePair pp = random_pre_pair(rng, trial);
            SimParams p;
            p.method = m;
            p.neighbour_dist = 30.0;
            p.tau = 10.0;  // long enough that no tuple pair is skipped
            Simulation sim(p);
            const AgentId ia = sim.add_agent(pp.a), ib = sim.add_agent(pp.b);
            const auto la = sim.constraints(ia, 0.1), lb = sim.constraints(ib, 0.1);
            const std::size_t na = pp.a.shape->ctmat.tuples.size();
            const std::size_t nb = pp.b.shape->ctmat.tuples.size();
            ASSERT_EQ(la.size(), na * nb) << method_name(m) << " trial " << trial;
            ASSERT_EQ(lb.size(), na * nb) << method_name(m) << " trial " << trial;
            for (std::size_t i = 0; i < na; ++i)
                for (std::size_t j = 0; j < nb; ++j) {
                    const HalfPlane& x = la[i * nb + j];
                    const HalfPlane& y = lb[j * na + i];
                    EXPECT_NEAR(line_normal(x).dot(line_normal(y)), -1.0, 1e-9)
                        << method_name(m) << " trial " << trial << " pair " << i << "," << j;
                    // Equal responsibilities: u_A = 2 (point_A - v_A) = -u_B.
                    const Vec2 sum = (x.point - pp.a.velocity) + (y.point - pp.b.velocity);
                    EXPECT_LT(sum.norm(), 1e-9)
                        << method_name(m) << " trial " << trial << " pair " << i << "," << j;
                }
        }
    }
}

// What matrvo-pre's lines do guarantee at any pose: the table's sum contains the exact one, so
// each line, taken with A's full share of u, supports a velocity obstacle that contains the exact
// one, and no relative velocity that the exact sum forbids within the horizon is permitted. (The
// lines need not be close to matrvo's: when the relative velocity is near the obstacle's axis
// the nearest boundary point of the bigger obstacle can lie on the other leg.) Checked where the
// table's sum is clear of the origin; the collision case uses M / dt instead.
TEST(MatrvoPre, LinesSupportAnObstacleContainingTheExactOne) {
    std::mt19937 rng(11);
    using ShapePair = std::pair<const ShapeModel*, const ShapeModel*>;
    std::map<ShapePair, std::unique_ptr<MinkowskiTable>> tables;
    int checked = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const PrePair pp = random_pre_pair(rng, trial);
        SimParams p;
        p.method = Method::matrvo_pre;
        p.neighbour_dist = 30.0;
        p.tau = 10.0;  // long enough that no tuple pair is skipped
        Simulation sim(p);
        const AgentId ia = sim.add_agent(pp.a);
        sim.add_agent(pp.b);
        const auto lines = sim.constraints(ia, 0.1);
        const Ctmat ca = inflated(pp.a.shape->ctmat, ctmat_steering_margin(p, pp.a.max_speed));
        const Ctmat cb = inflated(pp.b.shape->ctmat, ctmat_steering_margin(p, pp.b.max_speed));
        ASSERT_EQ(lines.size(), ca.tuples.size() * cb.tuples.size()) << "trial " << trial;
        // The same table as the simulation's (shapes registered in kind order) to tell the
        // collision case; one per shape combination, they take a while to build.
        const bool same = pp.a.shape == pp.b.shape;
        std::unique_ptr<MinkowskiTable>& t = tables[{pp.a.shape.get(), pp.b.shape.get()}];
        if (!t) {
            t = std::make_unique<MinkowskiTable>();
            t->add_shape(ca);
            if (!same) t->add_shape(cb);
        }
        const MinkowskiTable& table = *t;
        const int sb = same ? 0 : 1;
        const Vec2 rel = pp.b.position - pp.a.position;
        const Vec2 v_rel = pp.a.velocity - pp.b.velocity;
        for (std::size_t i = 0; i < ca.tuples.size(); ++i)
            for (std::size_t j = 0; j < cb.tuples.size(); ++j) {
                TableHull h;
                table.lookup(table.kind(0, static_cast<int>(i)), pp.a.heading,
                             table.kind(sb, static_cast<int>(j)), pp.b.heading, rel, h);
                if (origin_depth(h.circles()) > -1e-9) continue;  // the collision case
                const HalfPlane& l = lines[i * cb.tuples.size() + j];
                const auto exact =
                    exact_sum(ca, ca.tuples[i], pp.a.heading, cb, cb.tuples[j], pp.b.heading, rel);
                // Permitted: (x - q) . n >= 0 in relative velocities, q = v_rel + u with A's
                // share 0.5 of u. The exact VO^tau = union of s M for s >= 1 / tau lies on the
                // other side iff h_M(n) <= 0 and h_M(n) / tau <= q . n.
                const Vec2 n = line_normal(l);
                const Vec2 q = v_rel + 2.0 * (l.point - pp.a.velocity);
                const double hm = support(exact, n);
                EXPECT_LE(hm, 1e-9) << "trial " << trial << " pair " << i << "," << j;
                EXPECT_LE(hm / p.tau, q.dot(n) + 1e-9)
                    << "trial " << trial << " pair " << i << "," << j;
                ++checked;
            }
    }
    EXPECT_GT(checked, 1000);
}

// The collision case must not come from the table: its entry is swept over the bin, so it can
// contain the origin while the tuples are apart, and then the M / dt line demands leaving the
// entry within one step, far more than avoiding the exact sum within the horizon; in the
// antipodal crowds that made programs infeasible and let outlines touch. Where the entry contains
// the origin, matrvo-pre's line is matrvo's (exact sum, collision case only if the tuples do
// overlap), for both agents.
TEST(MatrvoPre, WhereTheEntryContainsTheOriginTheLineIsExact) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> ang(-std::numbers::pi, std::numbers::pi), uf(0.0, 1.0),
        uv(-2.0, 2.0);
    using ShapePair = std::pair<const ShapeModel*, const ShapeModel*>;
    std::map<ShapePair, std::unique_ptr<MinkowskiTable>> tables;
    int entry_only = 0, both = 0;
    for (int trial = 0; trial < 600; ++trial) {
        AgentDef a, b;
        a.shape = test::shape(trial % 2 ? "sedan" : "bus");
        b.shape = test::shape(trial % 3 ? "bus" : "sedan");
        a.heading = ang(rng);
        b.heading = ang(rng);
        // Bounding discs overlapping by up to half the smaller one: tuples near each other.
        const double dir = ang(rng);
        const double reach = a.shape->disc.r + b.shape->disc.r;
        const double d = reach - uf(rng) * std::min(a.shape->disc.r, b.shape->disc.r);
        b.position = d * Vec2(std::cos(dir), std::sin(dir));
        a.velocity = Vec2(uv(rng), uv(rng));
        b.velocity = Vec2(uv(rng), uv(rng));
        SimParams p;
        p.neighbour_dist = 30.0;
        p.tau = 10.0;                        // long enough that no tuple pair is skipped
        std::vector<HalfPlane> lines[2][2];  // [method][agent]
        for (int m = 0; m < 2; ++m) {
            p.method = m ? Method::matrvo_pre : Method::matrvo;
            Simulation sim(p);
            const AgentId ia = sim.add_agent(a), ib = sim.add_agent(b);
            lines[m][0] = sim.constraints(ia, 0.1);
            lines[m][1] = sim.constraints(ib, 0.1);
        }
        const Ctmat ca = inflated(a.shape->ctmat, ctmat_steering_margin(p, a.max_speed));
        const Ctmat cb = inflated(b.shape->ctmat, ctmat_steering_margin(p, b.max_speed));
        const std::size_t na = ca.tuples.size(), nb = cb.tuples.size();
        ASSERT_EQ(lines[1][0].size(), na * nb);
        ASSERT_EQ(lines[1][1].size(), na * nb);
        const bool same = a.shape == b.shape;
        std::unique_ptr<MinkowskiTable>& t = tables[{a.shape.get(), b.shape.get()}];
        if (!t) {
            t = std::make_unique<MinkowskiTable>();
            t->add_shape(ca);
            if (!same) t->add_shape(cb);
        }
        const int sb = same ? 0 : 1;
        for (std::size_t i = 0; i < na; ++i)
            for (std::size_t j = 0; j < nb; ++j) {
                // The entry of the agent that comes first by position (a at the origin),
                // which is the one both agents use.
                const bool a_first =
                    std::pair(0.0, 0.0) < std::pair(b.position.x(), b.position.y());
                TableHull h;
                if (a_first)
                    t->lookup(t->kind(0, static_cast<int>(i)), a.heading,
                              t->kind(sb, static_cast<int>(j)), b.heading, b.position, h);
                else
                    t->lookup(t->kind(sb, static_cast<int>(j)), b.heading,
                              t->kind(0, static_cast<int>(i)), a.heading, -b.position, h);
                if (origin_depth(h.circles()) < 1e-9) continue;
                const auto exact =
                    exact_sum(ca, ca.tuples[i], a.heading, cb, cb.tuples[j], b.heading, b.position);
                (origin_depth(exact) > 0.0 ? both : entry_only) += 1;
                for (int k = 0; k < 2; ++k) {
                    const std::size_t at = k == 0 ? i * nb + j : j * na + i;
                    const HalfPlane& x = lines[0][k][at];
                    const HalfPlane& y = lines[1][k][at];
                    EXPECT_NEAR(x.direction.dot(y.direction), 1.0, 1e-12)
                        << "trial " << trial << " pair " << i << "," << j << " agent " << k;
                    EXPECT_LT((x.point - y.point).norm(), 1e-12)
                        << "trial " << trial << " pair " << i << "," << j << " agent " << k;
                }
            }
    }
    // The case that matters, tuples apart but the entry over the origin, is common.
    EXPECT_GT(entry_only, 20);
    EXPECT_GT(both, 50) << entry_only;
}

}  // namespace
}  // namespace matrvo

namespace matrvo {
namespace {

// A looked-up entry is a valid circle hull: the VO half-plane from its stored normals equals the
// one from the same circles with their hull rebuilt from scratch.
TEST(MinkowskiTable, LookedUpNormalsAreTheHullsOwn) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> ang(-std::numbers::pi, std::numbers::pi), up(-8, 8),
        uv(-2, 2);
    const ShapeModel& sedan = *test::shape("sedan");
    const ShapeModel& bus = *test::shape("bus");
    MinkowskiTable table;
    table.add_shape(sedan.ctmat);
    table.add_shape(bus.ctmat);
    int checked = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        const int sa = trial % 2, sb = (trial / 2) % 2;
        const Ctmat& ca = sa ? bus.ctmat : sedan.ctmat;
        const Ctmat& cb = sb ? bus.ctmat : sedan.ctmat;
        const int ta = static_cast<int>(rng() % ca.tuples.size());
        const int tb = static_cast<int>(rng() % cb.tuples.size());
        const double ha = ang(rng), hb = ang(rng);
        const Vec2 pos(up(rng), up(rng));
        TableHull h;
        table.lookup(table.kind(sa, ta), ha, table.kind(sb, tb), hb, pos, h);
        CircleHull rebuilt;
        ASSERT_TRUE(circle_hull(h.circles(), rebuilt));
        VoQuery q;
        q.v_a = Vec2(uv(rng), uv(rng));
        q.v_b = Vec2(uv(rng), uv(rng));
        const HalfPlane x = hull_half_plane(h.view(), q);
        const HalfPlane y = hull_half_plane(rebuilt.view(), q);
        EXPECT_NEAR(x.direction.dot(y.direction), 1.0, 1e-6) << "trial " << trial;
        EXPECT_NEAR(cross(y.direction, x.point - y.point), 0.0, 1e-6) << "trial " << trial;
        ++checked;
    }
    EXPECT_EQ(checked, 2000);
}

}  // namespace
}  // namespace matrvo
