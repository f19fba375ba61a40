// Minimum enclosing disc and ellipse of an outline (the ORCA and ERVO baselines' agent shapes).
// CGAL's Min_circle_2 / Min_ellipse_2 run on an exact rational kernel: with doubles their
// support-set predicates can go wrong and is_valid() fails (see DEPENDENCIES.md). The exact
// result is then rounded to doubles and inflated just enough that every vertex is inside when
// tested in double arithmetic, so the proxy is conservative as the baselines require.
#include "shape/proxies.hpp"

#include <CGAL/Cartesian.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Min_circle_2.h>
#include <CGAL/Min_circle_2_traits_2.h>
#include <CGAL/Min_ellipse_2.h>
#include <CGAL/Min_ellipse_2_traits_2.h>
#include <CGAL/Random.h>
#include <CGAL/convex_hull_2.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

namespace matrvo {
namespace {

using ExactK = CGAL::Cartesian<CGAL::Exact_rational>;
using HullK = CGAL::Exact_predicates_inexact_constructions_kernel;

// Relative safety margin applied after rounding the exact optimum to doubles.
constexpr double kInflate = 1e-12;

// The enclosing shapes depend only on the convex hull; the hull keeps the exact solvers fast.
std::vector<Vec2> hull_points(const Polygon& outline) {
    std::vector<HullK::Point_2> pts;
    pts.reserve(outline.size());
    for (const Vec2& v : outline) pts.emplace_back(v.x(), v.y());
    std::vector<HullK::Point_2> hull;
    CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
    std::vector<Vec2> out;
    out.reserve(hull.size());
    for (const auto& p : hull) out.emplace_back(p.x(), p.y());
    return out;
}

double scale_of(const std::vector<Vec2>& pts) {
    double s = 0.0;
    for (const Vec2& p : pts) s = std::max(s, p.cwiseAbs().maxCoeff());
    return s;
}

// The randomised insertion order of Min_circle_2 / Min_ellipse_2 comes from a generator of our
// own with a fixed seed. CGAL's default generator is shared by the whole process and seeded from
// the clock: the exact disc and ellipse are unique, but which support points represent them,
// and so the last bits of the rounded ellipse, changed from run to run and with the shapes built
// before -- and ERVO's trajectories with them.
constexpr unsigned int kOrderSeed = 1;

}  // namespace

Circle min_enclosing_disc(const Polygon& outline) {
    assert(!outline.empty());
    const std::vector<Vec2> pts = hull_points(outline);
    using Traits = CGAL::Min_circle_2_traits_2<ExactK>;
    std::vector<ExactK::Point_2> ex;
    ex.reserve(pts.size());
    for (const Vec2& p : pts) ex.emplace_back(p.x(), p.y());
    CGAL::Random order(kOrderSeed);
    CGAL::Min_circle_2<Traits> mc(ex.begin(), ex.end(), true, order);
    const auto& circ = mc.circle();
    Circle out;
    out.c = Vec2(CGAL::to_double(circ.center().x()), CGAL::to_double(circ.center().y()));
    // Radius from the rounded centre, measured in doubles: every vertex is then inside.
    double r = 0.0;
    for (const Vec2& p : pts) r = std::max(r, (p - out.c).norm());
    out.r = r * (1.0 + kInflate) + kInflate * scale_of(pts);
    return out;
}

Ellipse min_enclosing_ellipse(const Polygon& outline) {
    assert(outline.size() >= 3);
    const std::vector<Vec2> pts = hull_points(outline);
    using Traits = CGAL::Min_ellipse_2_traits_2<ExactK>;
    std::vector<ExactK::Point_2> ex;
    ex.reserve(pts.size());
    for (const Vec2& p : pts) ex.emplace_back(p.x(), p.y());
    CGAL::Random order(kOrderSeed);
    CGAL::Min_ellipse_2<Traits> me(ex.begin(), ex.end(), true, order);
    Ellipse out;
    if (me.ellipse().is_degenerate()) {  // collinear input: not a valid outline; use the disc
        const Circle d = min_enclosing_disc(outline);
        out.c = d.c;
        out.a = out.b = d.r;
        return out;
    }
    // Conic r x^2 + s y^2 + t xy + u x + v y + w = 0; inside is where the form is negative
    // once normalised so that the quadratic part is positive definite.
    double r, s, t, u, v, w;
    me.ellipse().double_coefficients(r, s, t, u, v, w);
    if (r + s < 0) {
        r = -r, s = -s, t = -t, u = -u, v = -v, w = -w;
    }
    Eigen::Matrix2d a;
    a << r, t / 2, t / 2, s;
    const Vec2 b(u, v);
    const Vec2 c = -0.5 * a.ldlt().solve(b);
    const double k = c.dot(a * c) - w;  // (x-c)^T A (x-c) = k on the boundary
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(a);
    const double lmin = es.eigenvalues()(0), lmax = es.eigenvalues()(1);
    const Vec2 major = es.eigenvectors().col(0);
    out.c = c;
    out.a = std::sqrt(k / lmin);
    out.b = std::sqrt(k / lmax);
    out.angle = std::atan2(major.y(), major.x());
    // Rounding: scale both axes by the worst normalised radius measured in doubles.
    const double cs = std::cos(out.angle), sn = std::sin(out.angle);
    double worst = 1.0;
    for (const Vec2& p : pts) {
        const Vec2 q = rotate(p - out.c, cs, -sn);
        const double e =
            std::sqrt((q.x() / out.a) * (q.x() / out.a) + (q.y() / out.b) * (q.y() / out.b));
        worst = std::max(worst, e);
    }
    const double grow = worst * (1.0 + kInflate);
    out.a *= grow;
    out.b *= grow;
    out.a += kInflate * scale_of(pts);
    out.b += kInflate * scale_of(pts);
    return out;
}

}  // namespace matrvo
