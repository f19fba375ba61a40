#include "geometry/swept_tuple.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace matrvo {

namespace {

constexpr int kMaxArcs = 2 * kMaxEnvelopeCircles;
constexpr int kMaxCandidates = kMaxEnvelopeCircles * (kMaxEnvelopeCircles - 1);
// Intervals shorter than this (rad) are rounding slivers between two nearly equal crossings.
constexpr double kSliver = 1e-13;

double circle_value(const Circle& c, double phi) {
    return c.r + c.c.x() * std::cos(phi) + c.c.y() * std::sin(phi);
}

// Circle i never exceeds circle j (as sinusoids): r_i + |c_i - c_j| <= r_j.
bool dominated(const Circle& i, const Circle& j) {
    return (i.c - j.c).norm() + i.r <= j.r;
}

// Index of the arc active at phi in an envelope sorted by begin.
int active_arc(std::span<const SupportArc> env, double phi) {
    auto it = std::upper_bound(env.begin(), env.end(), phi,
                               [](double p, const SupportArc& a) { return p < a.begin; });
    if (it == env.begin()) return static_cast<int>(env.size()) - 1;  // wraps from the last arc
    return static_cast<int>(it - env.begin()) - 1;
}

// Minimum of R + C . n(phi) over [s, e] (e >= s, e - s <= 2pi).
double sinusoid_min(double R, const Vec2& C, double s, double e, double& at) {
    const double fs = R + C.x() * std::cos(s) + C.y() * std::sin(s);
    const double fe = R + C.x() * std::cos(e) + C.y() * std::sin(e);
    double best = fs;
    at = s;
    if (fe < best) {
        best = fe;
        at = e;
    }
    const double len = C.norm();
    if (len > 0.0) {
        const double star = s + wrap_2pi(std::atan2(-C.y(), -C.x()) - s);
        if (star <= e && R - len < best) {
            best = R - len;
            at = star;
        }
    }
    return best;
}

}  // namespace

double support(std::span<const Circle> circles, const Vec2& n) {
    double h = -std::numeric_limits<double>::infinity();
    for (const Circle& c : circles) h = std::max(h, c.c.dot(n) + c.r);
    return h;
}

int support_envelope(std::span<const Circle> circles, std::span<SupportArc> out) {
    const int k = static_cast<int>(circles.size());
    if (k == 0) return 0;
    if (k > kMaxEnvelopeCircles) throw std::length_error("support_envelope: too many circles");

    // Circles that are somewhere extreme; of identical circles the first is kept.
    std::array<int, kMaxEnvelopeCircles> keep{};
    int m = 0;
    for (int i = 0; i < k; ++i) {
        bool drop = false;
        for (int j = 0; j < k && !drop; ++j) {
            if (j == i || !dominated(circles[i], circles[j])) continue;
            drop = !dominated(circles[j], circles[i]) || j < i;
        }
        if (!drop) keep[m++] = i;
    }
    if (m == 1) {
        out[0] = {circles[keep[0]], 0.0};
        return 1;
    }

    // Crossings of every pair: (r_a - r_b) + D cos(phi - beta) = 0, d = c_a - c_b.
    std::array<double, kMaxCandidates> cand{};
    int nc = 0;
    for (int x = 0; x < m; ++x) {
        for (int y = x + 1; y < m; ++y) {
            const Circle& a = circles[keep[x]];
            const Circle& b = circles[keep[y]];
            const Vec2 d = a.c - b.c;
            const double len = d.norm();
            if (len == 0.0) continue;
            const double q = (b.r - a.r) / len;
            if (q <= -1.0 || q >= 1.0) continue;
            const double beta = std::atan2(d.y(), d.x());
            const double al = std::acos(q);
            cand[nc++] = wrap_2pi(beta + al);
            cand[nc++] = wrap_2pi(beta - al);
        }
    }
    auto argmax = [&](double phi) {
        int best = keep[0];
        double bv = circle_value(circles[best], phi);
        for (int x = 1; x < m; ++x) {
            const double v = circle_value(circles[keep[x]], phi);
            if (v > bv) {
                bv = v;
                best = keep[x];
            }
        }
        return best;
    };
    if (nc == 0) {  // only reachable through rounding: one circle is extreme everywhere
        out[0] = {circles[argmax(0.0)], 0.0};
        return 1;
    }
    std::sort(cand.begin(), cand.begin() + nc);

    std::array<int, kMaxCandidates> idx{};
    std::array<double, kMaxCandidates> beg{};
    int na = 0;
    for (int i = 0; i < nc; ++i) {
        const double s = cand[i];
        const double e = i + 1 < nc ? cand[i + 1] : cand[0] + kTwoPi;
        if (e - s < kSliver) continue;
        const int w = argmax(0.5 * (s + e));
        if (na > 0 && idx[na - 1] == w) continue;
        idx[na] = w;
        beg[na] = s;
        ++na;
    }
    int first = 0;
    if (na > 1 && idx[0] == idx[na - 1]) first = 1;  // the last arc wraps into the first
    const int count = na - first;
    if (count > static_cast<int>(out.size()))
        throw std::length_error("support_envelope: output too small");
    for (int i = 0; i < count; ++i) out[i] = {circles[idx[first + i]], beg[first + i]};
    return count;
}

std::vector<SupportArc> support_envelope(std::span<const Circle> circles) {
    std::vector<SupportArc> env(std::max<std::size_t>(1, 2 * circles.size()));
    env.resize(static_cast<std::size_t>(support_envelope(circles, env)));
    return env;
}

double envelope_value(std::span<const SupportArc> env, double phi) {
    if (env.empty()) return -std::numeric_limits<double>::infinity();
    phi = wrap_2pi(phi);
    return circle_value(env[static_cast<std::size_t>(active_arc(env, phi))].circle, phi);
}

double min_support_sum(std::span<const SupportArc> a, std::span<const SupportArc> b,
                       double* argmin) {
    if (a.empty()) return std::numeric_limits<double>::infinity();
    static const SupportArc kZero{};
    if (b.empty()) b = std::span<const SupportArc>(&kZero, 1);
    if (a.size() + b.size() > 4 * kMaxArcs)
        throw std::length_error("min_support_sum: envelopes too large");

    std::array<double, 4 * kMaxArcs> brk{};
    std::size_t n = 0;
    for (const SupportArc& x : a) brk[n++] = x.begin;
    for (const SupportArc& x : b) brk[n++] = x.begin;
    std::sort(brk.begin(), brk.begin() + static_cast<std::ptrdiff_t>(n));

    double best = std::numeric_limits<double>::infinity();
    double best_at = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double s = brk[i];
        const double e = i + 1 < n ? brk[i + 1] : brk[0] + kTwoPi;
        if (e <= s && n > 1) continue;
        const double mid = wrap_2pi(0.5 * (s + (n > 1 ? e : s + kTwoPi)));
        const Circle& ca = a[static_cast<std::size_t>(active_arc(a, mid))].circle;
        const Circle& cb = b[static_cast<std::size_t>(active_arc(b, mid))].circle;
        double at = s;
        const double v = sinusoid_min(ca.r + cb.r, ca.c + cb.c, s, n > 1 ? e : s + kTwoPi, at);
        if (v < best) {
            best = v;
            best_at = at;
        }
    }
    if (argmin) *argmin = wrap_2pi(best_at);
    return best;
}

double origin_depth(std::span<const Circle> circles) {
    std::array<SupportArc, kMaxArcs> env;
    const int n = support_envelope(circles, env);
    return min_support_sum(std::span<const SupportArc>(env.data(), static_cast<std::size_t>(n)),
                           {});
}

double hull_separation(std::span<const Circle> a, std::span<const Circle> b) {
    // h_{A (+) (-B)}(n) = h_A(n) + h_B(-n); h_B(-n) is the support of B reflected.
    if (b.size() > static_cast<std::size_t>(kMaxEnvelopeCircles))
        throw std::length_error("hull_separation: too many circles");
    std::array<Circle, kMaxEnvelopeCircles> rb;
    for (std::size_t i = 0; i < b.size(); ++i) rb[i] = {-b[i].c, b[i].r};
    std::array<SupportArc, kMaxArcs> ea, eb;
    const int na = support_envelope(a, ea);
    const int nb = support_envelope(std::span<const Circle>(rb.data(), b.size()), eb);
    return -min_support_sum(std::span<const SupportArc>(ea.data(), static_cast<std::size_t>(na)),
                            std::span<const SupportArc>(eb.data(), static_cast<std::size_t>(nb)));
}

bool hull_contains_circle(std::span<const Circle> hull, const Circle& c, double tol) {
    std::array<SupportArc, kMaxArcs> env;
    const int n = support_envelope(hull, env);
    if (n == 0) return false;
    const SupportArc neg{{-c.c, -c.r}, 0.0};
    return min_support_sum(std::span<const SupportArc>(env.data(), static_cast<std::size_t>(n)),
                           std::span<const SupportArc>(&neg, 1)) >= -tol;
}

int swept_circle_count(double a0, double a1, int segments) {
    const int quarter = static_cast<int>(std::ceil((a1 - a0) / (0.5 * kPi) - 1e-12));
    return std::max({segments, quarter, 1}) + 1;
}

int swept_circle(const Circle& c, const Vec2& pivot, double a0, double a1, int segments,
                 std::span<Circle> out) {
    assert(a1 >= a0);
    const Vec2 arm = c.c - pivot;
    const double rho = arm.norm();
    if (rho == 0.0) {
        out[0] = c;
        return 1;
    }
    if (a1 <= a0) {
        out[0] = {pivot + rotate(arm, std::cos(a0), std::sin(a0)), c.r};
        return 1;
    }
    const int m = swept_circle_count(a0, a1, segments) - 1;
    const double step = (a1 - a0) / m;
    // Sagitta of a piece, 1 - cos(x/2) written as 2 sin^2(x/4) to keep its digits, plus a
    // picometre per metre so that rounding of the rotated centres stays inside.
    const double s = std::sin(0.25 * step);
    const double grow = 2.0 * rho * s * s + 1e-12 * rho;
    for (int i = 0; i <= m; ++i) {
        const double t = a0 + step * i;
        out[static_cast<std::size_t>(i)] = {pivot + rotate(arm, std::cos(t), std::sin(t)),
                                            c.r + grow};
    }
    return m + 1;
}

int swept_tuple(const Circle& a, const Circle& b, const Vec2& pivot, double a0, double a1,
                int segments, std::span<Circle> out) {
    const int na = swept_circle(a, pivot, a0, a1, segments, out);
    const int nb = swept_circle(b, pivot, a0, a1, segments, out.subspan(static_cast<size_t>(na)));
    return na + nb;
}

std::vector<Circle> swept_tuple(const Circle& a, const Circle& b, double a0, double a1,
                                int segments) {
    const Vec2 pivot = a.r >= b.r ? a.c : b.c;
    std::vector<Circle> out(static_cast<std::size_t>(2 * swept_circle_count(a0, a1, segments)));
    out.resize(static_cast<std::size_t>(swept_tuple(a, b, pivot, a0, a1, segments, out)));
    return out;
}

}  // namespace matrvo
