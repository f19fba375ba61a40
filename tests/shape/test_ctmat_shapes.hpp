#pragma once
// Hand-made and random simple polygons for the CTMAT tests, plus the containment check used by
// all of them (Theorem 1: boundary exactly, interior on a dense sample grid).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "matrvo/ctmat_measure.hpp"
#include "matrvo/polygon.hpp"
#include "matrvo/shape_model.hpp"
#include "matrvo/tuple.hpp"
#include "matrvo/types.hpp"

namespace matrvo::testshapes {

inline Polygon rectangle(double w, double h) {
    return {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}};
}

// Rectangle with rounded corners (radius rc, `seg` segments per corner).
inline Polygon rounded_rectangle(double w, double h, double rc, int seg) {
    Polygon p;
    const double cx[4] = {w / 2 - rc, -w / 2 + rc, -w / 2 + rc, w / 2 - rc};
    const double cy[4] = {h / 2 - rc, h / 2 - rc, -h / 2 + rc, -h / 2 + rc};
    for (int q = 0; q < 4; ++q) {
        for (int k = 0; k <= seg; ++k) {
            const double a = std::numbers::pi / 2 * (q + static_cast<double>(k) / seg);
            p.emplace_back(cx[q] + rc * std::cos(a), cy[q] + rc * std::sin(a));
        }
    }
    return p;
}

inline Polygon sedan() {
    return rounded_rectangle(4.5, 1.8, 0.35, 4);
}
inline Polygon triangle() {
    return {{0, 0}, {2, 0}, {0.5, 1.2}};
}
inline Polygon sliver() {
    return {{0, 0}, {3, 0.0}, {3, 0.05}, {0, 0.04}};
}
inline Polygon l_shape() {
    return {{0, 0}, {2, 0}, {2, 0.6}, {0.6, 0.6}, {0.6, 1.8}, {0, 1.8}};
}
inline Polygon u_shape() {
    return {{0, 0}, {2, 0}, {2, 2}, {1.5, 2}, {1.5, 0.5}, {0.5, 0.5}, {0.5, 2}, {0, 2}};
}
inline Polygon plus_shape() {
    const double a = 0.3, b = 1.2;
    return {{a, -a}, {b, -a}, {b, a},   {a, a},   {a, b},   {-a, b},
            {-a, a}, {-b, a}, {-b, -a}, {-a, -a}, {-a, -b}, {a, -b}};
}

inline std::vector<std::pair<std::string, Polygon>> hand_shapes() {
    return {{"rectangle", rectangle(2.0, 1.0)},
            {"square", rectangle(1.0, 1.0)},
            {"triangle", triangle()},
            {"sliver", sliver()},
            {"L", l_shape()},
            {"U", u_shape()},
            {"plus", plus_shape()},
            {"sedan", sedan()}};
}

inline double uniform(std::mt19937_64& rng, double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Convex: points on a randomly stretched and rotated ellipse at sorted random angles.
inline Polygon random_convex(std::mt19937_64& rng, int n) {
    std::vector<double> ang(n);
    for (double& a : ang) a = uniform(rng, 0, 2 * std::numbers::pi);
    std::sort(ang.begin(), ang.end());
    const double ax = uniform(rng, 0.5, 3.0), by = uniform(rng, 0.2, 1.5),
                 rot = uniform(rng, 0, 3.2);
    Polygon p;
    for (double a : ang)
        p.push_back(rotate(Vec2(ax * std::cos(a), by * std::sin(a)), std::cos(rot), std::sin(rot)));
    return convex_hull(p);
}

// Star-shaped about the origin: sorted angles, random radii.
inline Polygon random_star(std::mt19937_64& rng, int n) {
    Polygon p;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * (i + uniform(rng, 0.1, 0.9)) / n;
        const double r = uniform(rng, 0.25, 1.5);
        p.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    return p;
}

// General non-convex: random points untangled by 2-opt moves (reversing the chain between two
// crossing edges strictly shortens the tour, so this terminates with a simple polygon).
inline Polygon random_untangled(std::mt19937_64& rng, int n) {
    Polygon p;
    const double sx = uniform(rng, 1.0, 4.0), sy = uniform(rng, 0.5, 2.0);
    for (int i = 0; i < n; ++i) p.emplace_back(uniform(rng, 0, sx), uniform(rng, 0, sy));
    for (int guard = 0; guard < 10000; ++guard) {
        const auto bad = find_self_intersection(p);
        if (!bad) break;
        int i = bad->first, j = bad->second;
        if (i > j) std::swap(i, j);
        if (j == i + 1 || (i == 0 && j == n - 1)) {  // adjacent fold: jitter a vertex
            p[(i + 1) % n] += Vec2(uniform(rng, -0.01, 0.01), uniform(rng, -0.01, 0.01));
            continue;
        }
        std::reverse(p.begin() + i + 1, p.begin() + j + 1);
    }
    if (signed_area(p) < 0) std::reverse(p.begin(), p.end());
    return p;
}

// Theorem 1 check. Boundary: exact (interval cover of every edge, tolerance tol). Interior: every
// point of a grid inside the polygon is within tol of some tuple.
inline bool contains_polygon(const Ctmat& ct, const Polygon& poly, double tol, int grid = 60) {
    if (!ctmat_covers_boundary(ct, poly, tol)) return false;
    const std::vector<Tuple> tuples = ctmat_tuples(ct);
    const Box2 box = bounding_box(poly);
    for (int i = 0; i <= grid; ++i) {
        for (int j = 0; j <= grid; ++j) {
            const Vec2 q = box.min + Vec2(box.size().x() * i / grid, box.size().y() * j / grid);
            if (!contains_point(poly, q)) continue;
            bool in = false;
            for (const Tuple& t : tuples) in = in || tuple_contains(t, q, tol);
            if (!in) return false;
        }
    }
    return true;
}

inline double shape_size(const Polygon& poly) {
    return diameter(poly);
}

}  // namespace matrvo::testshapes
