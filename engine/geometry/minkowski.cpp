#include "geometry/minkowski.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace matrvo {

namespace {

constexpr double kTie = 1e-12;  // pseudo-angle tie: parallel edges of A and B make one edge

// Pseudo-angles of `count` cyclic edge normals (starting with `first`) measured from `ref`, made
// monotone: the true angles increase, but an edge normal equal to `ref` may come out as ~0 or ~4.
template <typename NormalAt>
void edge_angles(const Vec2& ref, int count, NormalAt normal_at, double* out) {
    for (int t = 0; t < count; ++t) out[t] = ccw_pseudo_angle(ref, normal_at(t));
    for (int t = 1; t < count; ++t) {
        if (out[t] >= out[t - 1]) continue;
        if (t == 1 && (count > 2 || 4.0 - out[0] < out[1])) {
            out[0] = 0.0;  // the first edge sits on ref and wrapped to ~4
        } else if (t == count - 1) {
            out[t] = 4.0;  // the last edge sits on ref and wrapped to ~0
        } else {
            out[t] = out[t - 1];
        }
    }
}

// Merge of the normal sequences of B and -A. Both have at least two circles. Appends at most
// nb + na circles to `out` (cleared); returns false if its capacity is too small.
template <typename Out>
bool merge(const CircleHullView& b, const CircleHullView& a, Out& out) {
    const int nb = b.size, na = a.size;
    // Reference direction: the incoming normal of B's circle 0, so B's edges run from angle
    // (0, 4] with the last edge exactly at 4 (back to the reference).
    const Vec2 ref = b.normal[nb - 1];
    // -A's circle owning ref in its normal interval (a circle may appear several times on a
    // hull, so the largest support alone is ambiguous). On a tie (ref parallel to an edge of -A)
    // take the circle after that edge.
    int i0 = -1;
    for (int i = 0; i < na && i0 < 0; ++i) {
        const Vec2 n_in = -a.normal[(i + na - 1) % na], n_out = -a.normal[i];
        if (in_normal_interval(ref, n_in, n_out) && ccw_pseudo_angle(ref, n_out) >= kTie) i0 = i;
    }
    if (i0 < 0) {  // rounding: fall back to the supporting circle
        double best = -std::numeric_limits<double>::infinity();
        for (int i = 0; i < na; ++i) {
            const double h = -a.circle[i].c.dot(ref) + a.circle[i].r;
            if (h > best) best = h, i0 = i;
        }
        if (ccw_pseudo_angle(ref, -a.normal[i0]) < kTie) i0 = (i0 + 1) % na;
    }
    constexpr int kMax = 2 * kCircleHullCapacity;
    std::array<double, kMax> ab, aa;  // uninitialised: only [0, nb) and [0, na) are used
    if (nb > kMax || na > kMax) return false;
    edge_angles(
        ref, nb, [&](int t) { return b.normal[t]; }, ab.data());
    ab[nb - 1] = 4.0;
    edge_angles(
        ref, na, [&](int t) { return Vec2(-a.normal[(i0 + t) % na]); }, aa.data());
    int jb = 0, ia = 0;
    while (jb < nb || ia < na) {
        const double tb = jb < nb ? ab[jb] : std::numeric_limits<double>::infinity();
        const double ta = ia < na ? aa[ia] : std::numeric_limits<double>::infinity();
        if (out.size() == Out::kCapacity) return false;
        const Circle& cb = b.circle[jb % nb];
        const Circle& ca = a.circle[(i0 + ia) % na];
        const Circle c{cb.c - ca.c, cb.r + ca.r};
        if (tb <= ta + kTie && ta <= tb + kTie) {
            out.push(c, b.normal[jb % nb]);
            ++jb;
            ++ia;
        } else if (tb < ta) {
            out.push(c, b.normal[jb % nb]);
            ++jb;
        } else {
            out.push(c, Vec2(-a.normal[(i0 + ia) % na]));
            ++ia;
        }
    }
    return true;
}

// One of the two is a single circle: the sum is the other translated and inflated.
template <typename Out>
bool shifted(const CircleHullView& b, const CircleHullView& a, Out& out) {
    out.clear();
    if (b.size + a.size - 1 > out.kCapacity) return false;
    if (a.size == 1) {
        for (int j = 0; j < b.size; ++j)
            out.push(Circle{b.circle[j].c - a.circle[0].c, b.circle[j].r + a.circle[0].r},
                     b.normal[j]);
    } else {
        for (int i = 0; i < a.size; ++i)
            out.push(Circle{b.circle[0].c - a.circle[i].c, b.circle[0].r + a.circle[i].r},
                     Vec2(-a.normal[i]));
    }
    return true;
}

template <typename Out>
bool difference(const CircleHullView& b, const CircleHullView& a, Out& out) {
    out.clear();
    if (b.size == 0 || a.size == 0) return false;
    if (b.size == 1 || a.size == 1) return shifted(b, a, out);
    if (!merge(b, a, out)) {
        out.clear();
        return false;
    }
    return true;
}

}  // namespace

bool minkowski_difference(const CircleHullView& b, const CircleHullView& a, CircleHull& out) {
    return difference(b, a, out);
}

void tuple_minkowski_difference(const Circle& b0, const Circle& b1, const Circle& a0,
                                const Circle& a1, TupleSum& out) {
    TupleHull hb, ha;
    tuple_hull(b0, b1, hb);
    tuple_hull(a0, a1, ha);
    tuple_hull_difference(hb, ha, out);
}

void tuple_hull_difference_by_angles(const TupleHull& b, const TupleHull& a, TupleSum& out) {
    if (b.size() != 2 || a.size() != 2) {
        difference(b.view(), a.view(), out);
        return;
    }
    out.clear();
    // As in merge(): angles measured from B's incoming normal of circle 0, B's edges at tb and 4.
    const Vec2& ref = b.normal(1);
    const Vec2 ma0 = -a.normal(0), ma1 = -a.normal(1);
    const double tb = ccw_pseudo_angle(ref, b.normal(0));
    double t0 = ccw_pseudo_angle(ref, ma0), t1 = ccw_pseudo_angle(ref, ma1);
    // An edge of -A on ref (within the tie) is the last one, merged with B's edge at 4.
    if (t0 < kTie) t0 = 4.0;
    if (t1 < kTie) t1 = 4.0;
    // -A's circle 0 owns the normals from ma1 to ma0: if ma0 comes first after ref, ref is in
    // circle 0's interval.
    const int i0 = t0 <= t1 ? 0 : 1;
    const double ta[2] = {i0 == 0 ? t0 : t1, i0 == 0 ? t1 : t0};
    const double tbs[2] = {tb, 4.0};
    int jb = 0, ia = 0;
    while (jb < 2 || ia < 2) {
        const double vb = jb < 2 ? tbs[jb] : std::numeric_limits<double>::infinity();
        const double va = ia < 2 ? ta[ia] : std::numeric_limits<double>::infinity();
        const Circle& cb = b.circle(jb & 1);
        const int ka = (i0 + ia) & 1;
        const Circle& ca = a.circle(ka);
        const Circle c{cb.c - ca.c, cb.r + ca.r};
        if (vb <= va + kTie && va <= vb + kTie) {
            out.push(c, b.normal(jb & 1));
            ++jb;
            ++ia;
        } else if (vb < va) {
            out.push(c, b.normal(jb & 1));
            ++jb;
        } else {
            out.push(c, ka == 0 ? ma0 : ma1);
            ++ia;
        }
    }
}

void tuple_hull_difference(const TupleHull& b, const TupleHull& a, TupleSum& out) {
    if (b.size() != 2 || a.size() != 2) {
        difference(b.view(), a.view(), out);
        return;
    }
    Circle circle[4];
    Vec2 normal[4];
    if (!tuple_hull_difference_apart(b, a, circle, normal)) {
        tuple_hull_difference_by_angles(b, a, out);
        return;
    }
    out.clear();
    for (int k = 0; k < 4; ++k) out.push(circle[k], normal[k]);
}

}  // namespace matrvo
