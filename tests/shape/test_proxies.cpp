// Minimum enclosing disc and ellipse: containment without tolerance, minimality against brute
// force and known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include "geometry/circumcircle.hpp"
#include "matrvo/polygon.hpp"
#include "matrvo/shape_file.hpp"
#include "shape/proxies.hpp"
#include "test_ctmat_shapes.hpp"

namespace matrvo {
namespace {

constexpr double kPi = std::numbers::pi;

bool ellipse_contains(const Ellipse& e, const Vec2& p) {
    const Vec2 q = rotate(p - e.c, std::cos(e.angle), -std::sin(e.angle));
    return (q.x() / e.a) * (q.x() / e.a) + (q.y() / e.b) * (q.y() / e.b) <= 1.0;
}

// Brute force: the smallest disc through 2 or 3 of the points that holds all of them.
double brute_min_disc(const std::vector<Vec2>& p) {
    double best = INFINITY;
    auto holds = [&](const Circle& c) {
        for (const Vec2& q : p)
            if ((q - c.c).norm() > c.r * (1 + 1e-12)) return false;
        return true;
    };
    for (std::size_t i = 0; i < p.size(); ++i) {
        for (std::size_t j = i + 1; j < p.size(); ++j) {
            Circle c{0.5 * (p[i] + p[j]), 0.5 * (p[i] - p[j]).norm()};
            if (holds(c)) best = std::min(best, c.r);
            for (std::size_t k = j + 1; k < p.size(); ++k) {
                if (auto cc = circumcircle(p[i], p[j], p[k]); cc && holds(*cc))
                    best = std::min(best, cc->r);
            }
        }
    }
    return best;
}

TEST(Proxies, DiscContainsAndIsMinimal) {
    std::mt19937_64 rng(21);
    for (int n = 0; n < 100; ++n) {
        const Polygon p = n % 2 ? testshapes::random_star(rng, 5 + n % 10)
                                : testshapes::random_untangled(rng, 5 + n % 8);
        const Circle d = min_enclosing_disc(p);
        for (const Vec2& v : p) EXPECT_LE((v - d.c).norm(), d.r) << n;
        EXPECT_NEAR(d.r, brute_min_disc(p), 1e-9 * d.r) << n;
    }
}

TEST(Proxies, KnownAnswers) {
    const Polygon r = testshapes::rectangle(4.5, 1.8);
    const Circle d = min_enclosing_disc(r);
    EXPECT_NEAR(d.r, 0.5 * std::hypot(4.5, 1.8), 1e-9);
    // The minimum ellipse of a rectangle is the axis-aligned one through the corners with
    // semi-axes w / sqrt(2), h / sqrt(2) (area ratio pi / 2).
    const Ellipse e = min_enclosing_ellipse(r);
    EXPECT_NEAR(e.a, 4.5 / std::sqrt(2.0), 1e-6);
    EXPECT_NEAR(e.b, 1.8 / std::sqrt(2.0), 1e-6);
    EXPECT_NEAR(std::sin(e.angle), 0.0, 1e-6);
    // Triangle: the Steiner circumellipse, area 4 pi / (3 sqrt 3) times the triangle's.
    const Polygon t = testshapes::triangle();
    const Ellipse et = min_enclosing_ellipse(t);
    EXPECT_NEAR(kPi * et.a * et.b / area(t), 4 * kPi / (3 * std::sqrt(3.0)), 1e-6);
}

TEST(Proxies, EllipseContainsIsTightAndBeatsOtherEllipses) {
    std::mt19937_64 rng(22);
    for (int n = 0; n < 100; ++n) {
        const Polygon p = n % 2 ? testshapes::random_convex(rng, 4 + n % 12)
                                : testshapes::random_untangled(rng, 5 + n % 8);
        const Ellipse e = min_enclosing_ellipse(p);
        ASSERT_GE(e.a, e.b);
        double worst = 0.0;
        for (const Vec2& v : p) {
            EXPECT_TRUE(ellipse_contains(e, v)) << n;
            const Vec2 q = rotate(v - e.c, std::cos(e.angle), -std::sin(e.angle));
            worst = std::max(worst, std::hypot(q.x() / e.a, q.y() / e.b));
        }
        EXPECT_GT(worst, 1.0 - 1e-9) << n;  // touches the outline: not needlessly large
        // No larger than the disc (an ellipse too) and than random enclosing ellipses.
        const Circle d = min_enclosing_disc(p);
        EXPECT_LE(e.a * e.b, d.r * d.r * (1 + 1e-9)) << n;
        for (int k = 0; k < 20; ++k) {
            Ellipse f = e;
            f.angle += std::uniform_real_distribution<double>(-0.3, 0.3)(rng);
            f.a *= std::uniform_real_distribution<double>(0.8, 1.2)(rng);
            f.b *= std::uniform_real_distribution<double>(0.8, 1.2)(rng);
            double s = 0.0;
            for (const Vec2& v : p) {
                const Vec2 q = rotate(v - f.c, std::cos(f.angle), -std::sin(f.angle));
                s = std::max(s, std::hypot(q.x() / f.a, q.y() / f.b));
            }
            EXPECT_GE(f.a * f.b * s * s, e.a * e.b * (1 - 1e-9)) << n;  // scaled to enclose
        }
    }
}

}  // namespace
}  // namespace matrvo

namespace matrvo {
namespace {

// The minimum enclosing disc and ellipse of an outline are the same bits however many other
// shapes were built before and in whichever process: their randomised construction draws on a
// generator of its own with a fixed seed (CGAL's default one is shared and seeded from the
// clock, which made ERVO's trajectories change from run to run).
TEST(Proxies, DiscAndEllipseDoNotDependOnWhatWasBuiltBefore) {
    std::vector<Polygon> outlines;
    for (const auto& entry :
         std::filesystem::directory_iterator(std::filesystem::path(MATRVO_ASSETS_DIR) / "shapes"))
        outlines.push_back(load_shape_file(entry.path()).vertices);
    for (const auto& [name, outline] : testshapes::hand_shapes()) outlines.push_back(outline);
    ASSERT_GT(outlines.size(), 10u);
    std::vector<Ellipse> first_e;
    std::vector<Circle> first_d;
    for (const Polygon& o : outlines) {
        first_e.push_back(min_enclosing_ellipse(o));
        first_d.push_back(min_enclosing_disc(o));
    }
    // Again in reverse order, each after all the others were built once more.
    for (std::size_t k = outlines.size(); k-- > 0;) {
        const Ellipse e = min_enclosing_ellipse(outlines[k]);
        const Circle d = min_enclosing_disc(outlines[k]);
        EXPECT_EQ(e.c, first_e[k].c) << k;
        EXPECT_EQ(e.a, first_e[k].a) << k;
        EXPECT_EQ(e.b, first_e[k].b) << k;
        EXPECT_EQ(e.angle, first_e[k].angle) << k;
        EXPECT_EQ(d.c, first_d[k].c) << k;
        EXPECT_EQ(d.r, first_d[k].r) << k;
    }
}

}  // namespace
}  // namespace matrvo
