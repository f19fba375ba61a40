// The neighbour grid against exhaustive search: same neighbours, same order, on random scenes of
// varying density, radii and range, including duplicates and clusters.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "steer/neighbour_grid.hpp"

namespace matrvo {
namespace {

struct Scene {
    std::vector<Vec2> centres;
    std::vector<double> radii;
};

Scene random_scene(std::mt19937& rng, std::size_t n, double extent, double r_max, bool cluster) {
    std::uniform_real_distribution<double> u(0.0, extent), ur(0.05, r_max);
    std::normal_distribution<double> g(extent / 2, extent / 20);
    Scene s;
    for (std::size_t i = 0; i < n; ++i) {
        s.centres.emplace_back(cluster && i % 2 ? g(rng) : u(rng),
                               cluster && i % 2 ? g(rng) : u(rng));
        s.radii.push_back(ur(rng));
    }
    return s;
}

void expect_same_as_brute_force(const NeighbourGrid& grid, std::size_t n, double range,
                                std::size_t k) {
    std::vector<Neighbour> a(k), b(k);
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::size_t na = grid.query(i, range, a);
        const std::size_t nb = grid.query_brute_force(i, range, b);
        ASSERT_EQ(na, nb) << "agent " << i;
        for (std::size_t j = 0; j < na; ++j) {
            ASSERT_EQ(a[j].index, b[j].index) << "agent " << i << " rank " << j;
            ASSERT_EQ(a[j].gap, b[j].gap);
        }
    }
}

TEST(NeighbourGrid, MatchesBruteForceOnRandomScenes) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 40; ++trial) {
        const std::size_t n = 1 + trial * 13;
        const double extent = 5.0 + trial * 3.0;
        const double r_max = trial % 3 == 0 ? 6.0 : 1.0;  // some scenes with long vehicles
        Scene s = random_scene(rng, n, extent, r_max, trial % 4 == 1);
        NeighbourGrid grid;
        const double cell = trial % 5 == 0 ? 0.5 : 0.0;  // explicit tiny cells and automatic
        grid.build(s.centres, s.radii, cell);
        const double range = 0.5 + (trial % 7) * 2.0;
        const std::size_t k = 1 + trial % 12;
        expect_same_as_brute_force(grid, n, range, k);
    }
}

TEST(NeighbourGrid, DuplicatesAndCollinearPointsKeepAStableOrder) {
    Scene s;
    for (int i = 0; i < 50; ++i) {
        s.centres.emplace_back((i % 10) * 1.0, 0.0);  // every point five times
        s.radii.push_back(0.3);
    }
    NeighbourGrid grid;
    grid.build(s.centres, s.radii);
    expect_same_as_brute_force(grid, s.centres.size(), 3.0, 7);
    std::vector<Neighbour> out(4);
    const std::size_t n = grid.query(0, 3.0, out);
    ASSERT_EQ(n, 4u);
    // Agents 10, 20, 30, 40 coincide with agent 0: gap -0.6, ordered by index.
    EXPECT_EQ(out[0].index, 10u);
    EXPECT_EQ(out[3].index, 40u);
    EXPECT_DOUBLE_EQ(out[0].gap, -0.6);
}

TEST(NeighbourGrid, GapUsesBoundingDiscExtent) {
    // A long bus (radius 6) 10 m away has a 3.5 m gap to a pedestrian (radius 0.5): within 4 m.
    Scene s{{Vec2(0, 0), Vec2(10, 0), Vec2(0, 4.6)}, {0.5, 6.0, 0.3}};
    NeighbourGrid grid;
    grid.build(s.centres, s.radii);
    std::vector<Neighbour> out(5);
    const std::size_t n = grid.query(0, 4.0, out);
    ASSERT_EQ(n, 2u);
    EXPECT_EQ(out[0].index, 1u);  // gap 3.5
    EXPECT_NEAR(out[0].gap, 3.5, 1e-12);
    EXPECT_EQ(out[1].index, 2u);             // gap 3.8
    EXPECT_EQ(grid.query(0, 3.5, out), 0u);  // strict: gap < range
}

TEST(NeighbourGrid, SparseFarApartScene) {
    // Two clusters 1e5 m apart: the cell cap must keep the grid small and queries correct.
    Scene s;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 10.0);
    for (int i = 0; i < 200; ++i) {
        const double off = i % 2 ? 1e5 : 0.0;
        s.centres.emplace_back(off + u(rng), u(rng));
        s.radii.push_back(0.4);
    }
    NeighbourGrid grid;
    grid.build(s.centres, s.radii);
    expect_same_as_brute_force(grid, s.centres.size(), 2.0, 10);
}

TEST(NeighbourGrid, ExactTiesOnCellEdgesFarFromTheOriginAndDegenerateQueries) {
    // The query skips whole rows and cells by their distance to the query point: a unit lattice
    // puts centres exactly on cell edges (cell 1) and many gaps exactly equal, so that ties fall
    // on the skip bound and k cuts tie groups; a far offset makes the cell geometry round.
    for (const double offset : {0.0, 1e6, 1e7 + 0.1}) {
        Scene s;
        for (int i = 0; i < 144; ++i) {
            s.centres.emplace_back(offset + i % 12, offset / 3 + i / 12);
            s.radii.push_back(0.5);
        }
        for (const double cell : {0.0, 0.5, 1.0, 2.0}) {
            NeighbourGrid grid;
            grid.build(s.centres, s.radii, cell);
            // 0 and 1 are gaps of the lattice (strict: excluded), sqrt(2) - 1 nearly so.
            for (const double range : {0.0, 0.5, 1.0, std::sqrt(2.0) - 1.0, 2.0, 1e9})
                for (std::size_t k = 1; k <= 12; ++k)
                    expect_same_as_brute_force(grid, s.centres.size(), range, k);
        }
    }
    NeighbourGrid one;
    const std::vector<Vec2> centre{Vec2(3, 4)};
    const std::vector<double> radius{0.5};
    one.build(centre, radius);
    std::vector<Neighbour> out(3);
    EXPECT_EQ(one.query(0, 10.0, out), 0u);
    NeighbourGrid two;
    const std::vector<Vec2> centres{Vec2(0, 0), Vec2(0, 0.5)};
    const std::vector<double> radii{0.5, 0.5};
    two.build(centres, radii);
    // Overlapping discs, gap -0.5: a negative range still finds them, strictly.
    EXPECT_EQ(two.query(0, -0.4, out), 1u);
    EXPECT_EQ(two.query(0, -0.5, out), 0u);
    EXPECT_EQ(two.query(0, -2.0, out), 0u);  // below -(r_a + r_b): nothing can be that close
}

}  // namespace
}  // namespace matrvo
