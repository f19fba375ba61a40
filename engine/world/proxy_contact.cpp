#include "world/proxy_contact.hpp"
#include "geometry/angles.hpp"
#include "geometry/segment_distance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace matrvo {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double support_max(std::span<const Circle> circles, const Vec2& u) {
    double m = -kInf;
    for (const Circle& c : circles) m = std::max(m, c.c.dot(u) + c.r);
    return m;
}

// Sum of the support functions of the Minkowski difference b - a of two ellipses, plus the
// sweep segment [-D, 0], in direction u (unit).
struct EllipseSupport {
    Vec2 dc;                 // b.c - a.c
    Eigen::Matrix2d la, lb;  // diag(a, b) R^T: |L u| is the ellipse's support radius
    Vec2 d;

    double operator()(double theta) const {
        const Vec2 u(std::cos(theta), std::sin(theta));
        return dc.dot(u) + (la * u).norm() + (lb * u).norm() + std::max(0.0, -d.dot(u));
    }
};

Eigen::Matrix2d support_matrix(const Ellipse& e) {
    const double cs = std::cos(e.angle), sn = std::sin(e.angle);
    Eigen::Matrix2d rt;
    rt << cs, sn, -sn, cs;  // R^T
    return Eigen::Vector2d(e.a, e.b).asDiagonal() * rt;
}

double golden_min(const EllipseSupport& f, double lo, double hi) {
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double f1 = f(x1), f2 = f(x2);
    for (int it = 0; it < 80 && hi - lo > 1e-13; ++it) {
        if (f1 < f2) {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = f(x2);
        }
    }
    return std::min(f1, f2);
}

double ellipse_min_support(const Ellipse& a, const Ellipse& b, const Vec2& d) {
    const EllipseSupport f{b.c - a.c, support_matrix(a), support_matrix(b), d};
    constexpr int kSamples = 360;
    std::array<double, kSamples> v;
    for (int i = 0; i < kSamples; ++i) v[i] = f(2.0 * kPi * i / kSamples);
    double best = kInf;
    const double step = 2.0 * kPi / kSamples;
    // Refine every sampled local minimum (there are few: h is a sum of convex support functions).
    for (int i = 0; i < kSamples; ++i) {
        const double prev = v[(i + kSamples - 1) % kSamples], next = v[(i + 1) % kSamples];
        if (v[i] <= prev && v[i] <= next) {
            const double t = step * i;
            best = std::min(best, golden_min(f, t - step, t + step));
        }
        best = std::min(best, v[i]);
    }
    return best;
}

// Circles of the Minkowski difference of tuple ta of a and tuple tb of b, optionally swept.
int tuple_pair_circles(const PlacedCtmat& a, const TupleIndex& ta, const PlacedCtmat& b,
                       const TupleIndex& tb, const Vec2* d, std::array<Circle, 8>& out) {
    const std::array<int, 2> ia{ta.i, ta.j}, ib{tb.i, tb.j};
    int n = 0;
    for (int i : ia)
        for (int j : ib) {
            const Circle& ca = a.circles[static_cast<std::size_t>(i)];
            const Circle& cb = b.circles[static_cast<std::size_t>(j)];
            out[n++] = Circle{cb.c - ca.c, cb.r + ca.r};
        }
    if (d)
        for (int k = 0; k < 4; ++k) out[n++] = Circle{out[k].c - *d, out[k].r};
    return n;
}

}  // namespace

double circle_hull_min_support(std::span<const Circle> circles) {
    // The minimum of a maximum of sinusoids over the circle is attained where one of them is
    // active at its own minimum (u = -c/|c|), or where two of them cross.
    double best = kInf;
    auto eval = [&](const Vec2& u) { best = std::min(best, support_max(circles, u)); };
    eval(Vec2(1.0, 0.0));
    for (std::size_t i = 0; i < circles.size(); ++i) {
        const double len = circles[i].c.norm();
        if (len > 0.0) eval(-circles[i].c / len);
        for (std::size_t j = i + 1; j < circles.size(); ++j) {
            const Vec2 w = circles[i].c - circles[j].c;
            const double l = w.norm();
            if (l == 0.0) continue;
            const double s = (circles[j].r - circles[i].r) / l;
            if (std::abs(s) > 1.0) continue;
            const Vec2 wh = w / l;
            const double q = std::sqrt(std::max(0.0, 1.0 - s * s));
            eval(s * wh + q * perp(wh));
            eval(s * wh - q * perp(wh));
        }
    }
    return best;
}

bool discs_collide_within(const Circle& a, const Vec2& va, const Circle& b, const Vec2& vb,
                          double tau) {
    return point_segment_distance(b.c - a.c, Vec2::Zero(), (va - vb) * tau) <= a.r + b.r;
}

bool discs_overlap(const Circle& a, const Circle& b) {
    return (b.c - a.c).norm() <= a.r + b.r;
}

bool ellipses_collide_within(const Ellipse& a, const Vec2& va, const Ellipse& b, const Vec2& vb,
                             double tau) {
    return ellipse_min_support(a, b, (va - vb) * tau) >= 0.0;
}

bool ellipses_overlap(const Ellipse& a, const Ellipse& b) {
    return ellipse_min_support(a, b, Vec2::Zero()) >= 0.0;
}

bool ctmats_collide_within(const PlacedCtmat& a, const Vec2& va, const PlacedCtmat& b,
                           const Vec2& vb, double tau) {
    const Vec2 d = (va - vb) * tau;
    std::array<Circle, 8> buf;
    for (const TupleIndex& ta : a.tuples)
        for (const TupleIndex& tb : b.tuples) {
            const int n = tuple_pair_circles(a, ta, b, tb, &d, buf);
            if (circle_hull_min_support(std::span<const Circle>(buf.data(), n)) >= 0.0) return true;
        }
    return false;
}

bool ctmats_overlap(const PlacedCtmat& a, const PlacedCtmat& b) {
    std::array<Circle, 8> buf;
    for (const TupleIndex& ta : a.tuples)
        for (const TupleIndex& tb : b.tuples) {
            const int n = tuple_pair_circles(a, ta, b, tb, nullptr, buf);
            if (circle_hull_min_support(std::span<const Circle>(buf.data(), n)) >= 0.0) return true;
        }
    return false;
}

Circle place_circle(const Circle& local, const Vec2& position, double angle) {
    return Circle{position + rotate(local.c, std::cos(angle), std::sin(angle)), local.r};
}

Ellipse place_ellipse(const Ellipse& local, const Vec2& position, double angle) {
    Ellipse e = local;
    e.c = position + rotate(local.c, std::cos(angle), std::sin(angle));
    e.angle = local.angle + angle;
    return e;
}

}  // namespace matrvo
