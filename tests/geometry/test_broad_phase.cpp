// BroadPhase (sort and sweep over bounding discs) against all pairs: the same pair set, exactly,
// on random scenes of very different extents, with touching and overlapping discs, duplicates,
// shared sweep bounds and one object reused across calls of any size.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "matrvo/broad_phase.hpp"

namespace matrvo {
namespace {

using Pairs = std::vector<std::pair<int, int>>;

// Every pair i < j whose discs come within `margin`: the definition, by exhaustive search. The
// reach is summed in the same order for (i, j) and (j, i) (addition commutes exactly).
Pairs brute_force(const std::vector<Vec2>& c, const std::vector<double>& r, double margin) {
    Pairs out;
    const int n = static_cast<int>(c.size());
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
            const double reach = r[i] + r[j] + margin;
            if ((c[i] - c[j]).squaredNorm() <= reach * reach) out.emplace_back(i, j);
        }
    return out;
}

struct Scene {
    std::vector<Vec2> centres;
    std::vector<double> radii;
};

// The pairs whose discs are further than rounding from touching (|distance - reach| above a few
// ulps of the coordinates): the ones the sweep must find whatever the rounding of its bounds.
Pairs without_ties(const Scene& s, const Pairs& pairs, double margin) {
    Pairs out;
    for (const auto& [i, j] : pairs) {
        const double reach = s.radii[i] + s.radii[j] + margin;
        const double scale = std::abs(s.centres[i].x()) + std::abs(s.centres[j].x()) +
                             std::abs(s.centres[i].y()) + std::abs(s.centres[j].y()) + reach;
        if (reach - (s.centres[i] - s.centres[j]).norm() > 1e-13 * scale) out.emplace_back(i, j);
    }
    return out;
}

// The pairs only one side has, with their discs, at full precision.
std::string describe_difference(const Scene& s, const Pairs& got, const Pairs& want) {
    Pairs missing, extra;
    std::set_difference(want.begin(), want.end(), got.begin(), got.end(),
                        std::back_inserter(missing));
    std::set_difference(got.begin(), got.end(), want.begin(), want.end(),
                        std::back_inserter(extra));
    std::ostringstream o;
    o.precision(17);
    auto disc = [&](int i) {
        o << i << " (" << s.centres[i].x() << ", " << s.centres[i].y() << ") r " << s.radii[i];
    };
    for (const auto& [label, list] : {std::pair{"missing ", &missing}, std::pair{"extra ", &extra}})
        for (const auto& [i, j] : *list) {
            o << label;
            disc(i);
            o << " / ";
            disc(j);
            o << "\n";
        }
    return o.str();
}

// n discs in a square of side `extent`, radii log-uniform in [r_min, r_max]; then a share of
// them replaced by exact duplicates of earlier discs, by discs touching an earlier one (centre
// at distance r_a + r_b along a random axis-aligned or diagonal direction) and by discs with the
// same left bound x - r as an earlier one.
Scene random_scene(std::mt19937& rng, int n, double extent, double r_min, double r_max) {
    std::uniform_real_distribution<double> pos(-0.5 * extent, 0.5 * extent);
    std::uniform_real_distribution<double> logr(std::log(r_min), std::log(r_max));
    std::uniform_int_distribution<int> kind(0, 9);
    Scene s;
    for (int i = 0; i < n; ++i) {
        Vec2 c(pos(rng), pos(rng));
        double r = std::exp(logr(rng));
        if (i > 0) {
            const std::size_t k =
                std::uniform_int_distribution<std::size_t>(0, s.centres.size() - 1)(rng);
            const Vec2 ck = s.centres[k];
            const double rk = s.radii[k];
            switch (kind(rng)) {
                case 0:  // duplicate
                    c = ck;
                    r = rk;
                    break;
                case 1:  // touching along x (exactly representable when the sums are)
                    c = ck + Vec2(rk + r, 0.0);
                    break;
                case 2:  // touching along y
                    c = ck - Vec2(0.0, rk + r);
                    break;
                case 3:  // same left bound of the sweep
                    c = Vec2(ck.x() - rk + r, c.y());
                    break;
                case 4:  // concentric, different radius
                    c = ck;
                    break;
                default:
                    break;
            }
        }
        s.centres.push_back(c);
        s.radii.push_back(r);
    }
    return s;
}

TEST(BroadPhase, MatchesAllPairsOnRandomScenes) {
    BroadPhase bp;  // one object for every call: its buffer grows and shrinks
    Pairs got;
    struct Case {
        int n;
        double extent, r_min, r_max;
    };
    // Sparse and dense, tiny and huge discs, and a mix spanning four orders of magnitude.
    const Case cases[] = {{0, 10, 1, 1},        {1, 10, 1, 1},        {2, 1, 0.5, 0.5},
                          {7, 5, 0.1, 3},       {60, 100, 0.05, 0.5}, {300, 40, 0.2, 2.0},
                          {500, 200, 0.01, 30}, {200, 1e4, 0.5, 5e3}, {1000, 300, 0.3, 1.5},
                          {50, 1, 0.001, 100}};
    int nonempty = 0;
    for (unsigned seed : {1u, 2u, 3u, 17u, 4242u})
        for (const Case& cs : cases)
            for (double margin : {0.0, 0.5, 10.0}) {
                std::mt19937 rng(seed);
                const Scene s = random_scene(rng, cs.n, cs.extent, cs.r_min, cs.r_max);
                got.assign(3, {-1, -1});  // pairs() clears what was there
                bp.pairs(s.centres, s.radii, margin, got);
                const Pairs want = brute_force(s.centres, s.radii, margin);
                const Pairs strict = without_ties(s, want, margin);
                // Exactly the brute-force pairs, touching ones included (and so every pair whose
                // discs do not merely touch).
                ASSERT_TRUE(got == want &&
                            std::includes(got.begin(), got.end(), strict.begin(), strict.end()))
                    << "seed " << seed << " n " << cs.n << " extent " << cs.extent << " margin "
                    << margin << "\n"
                    << describe_difference(s, got, want);
                nonempty += want.empty() ? 0 : 1;
            }
    EXPECT_GT(nonempty, 100);  // most scenes have pairs to find
}

// Discs that touch along the sweep axis, built as x_b = x_a + r_a + r_b, are a pair by the
// definition (squared distance <= squared reach, both rounded the same way). The sweep stops at
// the first disc whose left bound x_b - r_b exceeds x_a + r_a + margin; rounded, that bound can
// exceed it by one ulp, and the pair is lost. Seed 1 of the random scenes has such a case.
// The sweep's stop test allows for that rounding (it decides nothing the squared test does not
// decide again).
TEST(BroadPhase, DiscsTouchingAlongTheSweepAxisArePairs) {
    const double xa = -4.8029572010983417, ra = 0.25877943130495173, rb = 1.0229332504646047;
    const double xb = xa + (ra + rb);
    const std::vector<Vec2> c{Vec2(xa, 4.5421669395398823), Vec2(xb, 4.5421669395398823)};
    const std::vector<double> r{ra, rb};
    ASSERT_EQ(brute_force(c, r, 0.0), (Pairs{{0, 1}}));  // the definition says: a pair
    BroadPhase bp;
    Pairs got;
    bp.pairs(c, r, 0.0, got);
    EXPECT_EQ(got, (Pairs{{0, 1}}));
}

// Hand-made answers: touching discs count (<=), a gap of one ulp does not, the margin adds to
// the reach, duplicates pair with each other, and a huge disc reaches everything it covers even
// though its sweep interval starts far to the left of the others.
TEST(BroadPhase, KnownAnswers) {
    BroadPhase bp;
    Pairs got;
    // 0 and 1 touch (centres 2 apart, radii 1 + 1); 2 is one ulp further from 1 than touching.
    const double just_over = std::nextafter(5.0, 10.0);
    bp.pairs({Vec2(0, 0), Vec2(2, 0), Vec2(just_over, 0)}, {1, 1, 2}, 0.0, got);
    EXPECT_EQ(got, (Pairs{{0, 1}}));
    // A margin of 0.5 brings 2 within reach of 1 (gap 1 ulp) but 0 and 2 stay apart (gap 2).
    bp.pairs({Vec2(0, 0), Vec2(2, 0), Vec2(just_over, 0)}, {1, 1, 2}, 0.5, got);
    EXPECT_EQ(got, (Pairs{{0, 1}, {1, 2}}));
    // Three identical discs: all three pairs.
    bp.pairs({Vec2(3, 3), Vec2(3, 3), Vec2(3, 3)}, {0.5, 0.5, 0.5}, 0.0, got);
    EXPECT_EQ(got, (Pairs{{0, 1}, {0, 2}, {1, 2}}));
    // A disc of radius 100 at x = 0 reaches the small ones at x = 90 and x = -50, not the one at
    // x = 102 (radius 1: gap 1); the small ones are too far apart for each other.
    bp.pairs({Vec2(90, 0), Vec2(0, 0), Vec2(102, 0), Vec2(-50, 0)}, {1, 100, 1, 1}, 0.0, got);
    EXPECT_EQ(got, (Pairs{{0, 1}, {1, 3}}));
    // Overlapping sweep intervals but far apart in y: no pair.
    bp.pairs({Vec2(0, 0), Vec2(0.5, 10)}, {1, 1}, 0.0, got);
    EXPECT_TRUE(got.empty());
    // Discs touching diagonally: centres (0, 0) and (3, 4), radii 2 + 3 = 5 = distance.
    bp.pairs({Vec2(3, 4), Vec2(0, 0)}, {3, 2}, 0.0, got);
    EXPECT_EQ(got, (Pairs{{0, 1}}));
}

}  // namespace
}  // namespace matrvo
