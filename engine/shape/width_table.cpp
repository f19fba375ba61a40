#include "shape/width_table.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "geometry/swept_tuple.hpp"

namespace matrvo {

namespace {

int active(std::span<const SupportArc> env, double phi) {
    int k = static_cast<int>(env.size()) - 1;
    for (int i = 0; i < static_cast<int>(env.size()); ++i)
        if (env[static_cast<std::size_t>(i)].begin <= phi) k = i;
    return k;
}

double piece_value(const WidthPiece& p, double psi) {
    return p.base + p.a * std::cos(psi) + p.b * std::sin(psi);
}

}  // namespace

WidthTable::WidthTable(const Ctmat& ctmat) {
    std::vector<Circle> used;
    std::vector<bool> seen(ctmat.circles.size(), false);
    for (const TupleIndex& t : ctmat.tuples) {
        for (int i : {t.i, t.j}) {
            if (i < 0 || static_cast<std::size_t>(i) >= ctmat.circles.size())
                throw std::invalid_argument("WidthTable: tuple index out of range");
            if (!seen[static_cast<std::size_t>(i)])
                used.push_back(ctmat.circles[static_cast<std::size_t>(i)]);
            seen[static_cast<std::size_t>(i)] = true;
        }
    }
    *this = WidthTable(std::span<const Circle>(used));
}

WidthTable::WidthTable(std::span<const Circle> circles) {
    if (circles.empty()) return;
    const std::vector<SupportArc> env = support_envelope(circles);

    // The normal of the tangent line on the left of travel psi is phi = psi + pi/2, the right
    // one's is phi + pi. Breakpoints of w are those of either side.
    std::vector<double> brk;
    for (const SupportArc& a : env) {
        brk.push_back(wrap_2pi(a.begin - 0.5 * kPi));
        brk.push_back(wrap_2pi(a.begin - 1.5 * kPi));
    }
    std::sort(brk.begin(), brk.end());
    brk.erase(std::unique(brk.begin(), brk.end()), brk.end());

    int last_i = -1, last_j = -1;
    for (std::size_t k = 0; k < brk.size(); ++k) {
        const double s = brk[k];
        const double e = k + 1 < brk.size() ? brk[k + 1] : brk[0] + kTwoPi;
        const double mid = wrap_2pi(0.5 * (s + e));
        const int i = active(env, wrap_2pi(mid + 0.5 * kPi));
        const int j = active(env, wrap_2pi(mid + 1.5 * kPi));
        if (i == last_i && j == last_j) continue;
        last_i = i;
        last_j = j;
        const Circle& ci = env[static_cast<std::size_t>(i)].circle;
        const Circle& cj = env[static_cast<std::size_t>(j)].circle;
        // w = r_i + r_j + (c_i - c_j) . n,  n = (-sin psi, cos psi).
        const Vec2 d = ci.c - cj.c;
        pieces_.push_back({s, ci.r + cj.r, d.y(), -d.x()});
    }
    if (pieces_.size() > 1 && last_i >= 0) {
        // The last piece wraps into the first when both use the same pair of circles.
        const WidthPiece& f = pieces_.front();
        const WidthPiece& l = pieces_.back();
        if (f.base == l.base && f.a == l.a && f.b == l.b) pieces_.erase(pieces_.begin());
        std::sort(pieces_.begin(), pieces_.end(),
                  [](const WidthPiece& x, const WidthPiece& y) { return x.begin < y.begin; });
    }

    // Extremes: each piece is one sinusoid; check its ends and its stationary points.
    min_ = std::numeric_limits<double>::infinity();
    max_ = -min_;
    for (std::size_t k = 0; k < pieces_.size(); ++k) {
        const WidthPiece& p = pieces_[k];
        const double s = p.begin;
        const double e = k + 1 < pieces_.size() ? pieces_[k + 1].begin : pieces_[0].begin + kTwoPi;
        const double amp = std::hypot(p.a, p.b);
        const double gamma = std::atan2(p.b, p.a);  // w = base + amp cos(psi - gamma)
        for (double x : {s, e}) {
            min_ = std::min(min_, piece_value(p, x));
            max_ = std::max(max_, piece_value(p, x));
        }
        if (s + wrap_2pi(gamma - s) <= e) max_ = std::max(max_, p.base + amp);
        if (s + wrap_2pi(gamma + kPi - s) <= e) min_ = std::min(min_, p.base - amp);
    }
}

double WidthTable::width(double psi) const {
    if (pieces_.empty()) return 0.0;
    psi = wrap_2pi(psi);
    auto it = std::upper_bound(pieces_.begin(), pieces_.end(), psi,
                               [](double x, const WidthPiece& p) { return x < p.begin; });
    const WidthPiece& p = it == pieces_.begin() ? pieces_.back() : *(it - 1);
    return piece_value(p, psi);
}

std::optional<double> WidthTable::fit_rotation(double psi, double clearance) const {
    if (pieces_.empty()) return 0.0;
    if (width(psi) <= clearance) return 0.0;
    if (clearance < min_) return std::nullopt;
    psi = wrap_2pi(psi);
    double best = std::numeric_limits<double>::infinity();
    auto consider = [&](double u, const WidthPiece& p) {
        // Accept the point only if it fits (up to rounding of the closed form).
        if (piece_value(p, u) > clearance + 1e-12 * (1.0 + clearance)) return;
        const double delta = wrap_pi(psi - u);
        if (std::abs(delta) < std::abs(best) || (std::abs(delta) == std::abs(best) && delta > best))
            best = delta;
    };
    for (std::size_t k = 0; k < pieces_.size(); ++k) {
        const WidthPiece& p = pieces_[k];
        const double s = p.begin;
        const double e = k + 1 < pieces_.size() ? pieces_[k + 1].begin : pieces_[0].begin + kTwoPi;
        consider(s, p);
        consider(e, p);
        // base + amp cos(u - gamma) = clearance at u = gamma +- acos(q): the ends of the arc
        // where the piece fits.
        const double amp = std::hypot(p.a, p.b);
        if (amp == 0.0) continue;
        const double q = (clearance - p.base) / amp;
        if (q < -1.0 || q > 1.0) continue;
        const double gamma = std::atan2(p.b, p.a);
        const double al = std::acos(q);
        for (double u : {gamma + al, gamma - al}) {
            const double x = s + wrap_2pi(u - s);
            if (x <= e) consider(x, p);
        }
    }
    if (!std::isfinite(best)) return std::nullopt;
    return best;
}

}  // namespace matrvo
