#include "shape/ctmat_cover.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "matrvo/polygon.hpp"

namespace matrvo {
namespace {

// Weight of the paper's energy E (Eq. 2) against the area objective: small, so that it only
// breaks ties in favour of staying close to the medial circle.
constexpr double kEnergyWeight = 0.01;
// Web: rings x rays per level, levels of refinement and the shrink factor between levels.
constexpr int kRings = 3;
constexpr int kRays = 12;
constexpr int kLevels = 6;
constexpr double kShrink = 3.0;
// Repair puts uncovered pieces this far (relative to the shape size) inside their tuple.
constexpr double kMargin = 1e-10;

double sq(double x) {
    return x * x;
}

// Radius circle m needs, centred at c, for p to lie in tuple e (which contains m).
double need(const std::vector<Circle>& circles, const CoverEdge& e, int m, const Vec2& c,
            const Vec2& p) {
    const int other = e[0] == m ? e[1] : e[0];
    if (other == m) return (p - c).norm();
    return tuple_min_radius(c, circles[other], p);
}

// As need(), but puts p at least `margin` inside the tuple: p must lie in the hull of the discs
// shrunk by margin (radii are floored at margin so the shrunk discs exist).
double need_inside(const std::vector<Circle>& circles, const CoverEdge& e, int m, const Vec2& c,
                   const Vec2& p, double margin) {
    const int other = e[0] == m ? e[1] : e[0];
    if (other == m) return (p - c).norm() + margin;
    const Circle& o = circles[other];
    return tuple_min_radius(c, Circle{o.c, std::max(0.0, o.r - margin)}, p) + margin;
}

Tuple with_circle(const std::vector<Circle>& circles, const CoverEdge& e, int m, const Circle& cm) {
    return Tuple{e[0] == m ? cm : circles[e[0]], e[1] == m ? cm : circles[e[1]]};
}

// Union area of the tuples around circle m, by inclusion-exclusion on the shared disc: the
// tuples meeting at m overlap in (at least) m's disc.
double local_area(const std::vector<Circle>& circles, const std::vector<CoverEdge>& edges,
                  const std::vector<int>& inc, int m, const Circle& cm) {
    double a = 0.0;
    for (int e : inc) a += tuple_area(with_circle(circles, edges[e], m, cm));
    return a - static_cast<double>(inc.size() - 1) * kPi * cm.r * cm.r;
}

std::vector<std::vector<int>> incidence(std::size_t n_circles,
                                        const std::vector<CoverEdge>& edges) {
    std::vector<std::vector<int>> inc(n_circles);
    for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
        inc[edges[e][0]].push_back(e);
        if (edges[e][1] != edges[e][0]) inc[edges[e][1]].push_back(e);
    }
    return inc;
}

}  // namespace

std::vector<Tuple> tuples_of(const std::vector<Circle>& circles,
                             const std::vector<CoverEdge>& edges) {
    std::vector<Tuple> out;
    out.reserve(edges.size());
    for (const CoverEdge& e : edges) out.push_back(Tuple{circles[e[0]], circles[e[1]]});
    return out;
}

void optimise_cover(const CoverProblem& problem, const std::vector<Circle>& original,
                    std::vector<Circle>& circles, const std::vector<CoverEdge>& edges, int passes) {
    const int ne = static_cast<int>(edges.size());
    const int np = static_cast<int>(problem.points.size());
    if (ne == 0) return;
    const auto inc = incidence(circles.size(), edges);
    // Signed distance of every point to every tuple, refreshed for the tuples a move changes.
    std::vector<double> sd(static_cast<std::size_t>(np) * ne);
    auto refresh = [&](int e) {
        const Tuple t = Tuple{circles[edges[e][0]], circles[edges[e][1]]};
        for (int p = 0; p < np; ++p) sd[p * ne + e] = tuple_signed_distance(t, problem.points[p]);
    };
    for (int e = 0; e < ne; ++e) refresh(e);
    std::vector<char> in_u(ne, 0);
    std::vector<int> mine;
    mine.reserve(np);
    for (int pass = 0; pass < passes; ++pass) {
        for (int m = 0; m < static_cast<int>(circles.size()); ++m) {
            const std::vector<int>& u = inc[m];
            if (u.empty()) continue;
            std::fill(in_u.begin(), in_u.end(), 0);
            for (int e : u) in_u[e] = 1;
            // The points m answers for (paper: G_in and G_out of U): those not covered by a
            // tuple without m that are either covered by one of m's tuples now (they must stay
            // covered) or uncovered with m the nearer circle of their nearest tuple. Splitting
            // the uncovered points between a tuple's two circles keeps the first circle visited
            // from swallowing points its partner can take far more cheaply.
            mine.clear();
            for (int p = 0; p < np; ++p) {
                int best = 0;
                bool elsewhere = false, covered = false;
                for (int e = 0; e < ne; ++e) {
                    const double d = sd[p * ne + e];
                    if (d < sd[p * ne + best]) best = e;
                    if (d <= 0.0) (in_u[e] ? covered : elsewhere) = true;
                }
                if (elsewhere || !in_u[best]) continue;
                if (!covered) {
                    const CoverEdge& be = edges[best];
                    const int other = be[0] == m ? be[1] : be[0];
                    const Vec2& x = problem.points[p];
                    const double dm = (x - circles[m].c).norm() - circles[m].r;
                    const double dn = (x - circles[other].c).norm() - circles[other].r;
                    if (dn < dm) continue;
                }
                mine.push_back(p);
            }
            auto need_of = [&](int p, const Vec2& c) {
                double q = std::numeric_limits<double>::infinity();
                for (int e : u) q = std::min(q, need(circles, edges[e], m, c, problem.points[p]));
                return q;
            };
            const Circle& o = original[m];
            auto score = [&](const Vec2& c, double r) {
                const double energy = (c - o.c).squaredNorm() + sq(std::max(0.0, r - o.r));
                return local_area(circles, edges, u, m, Circle{c, r}) + kEnergyWeight * energy;
            };
            // Radius at centre c (the largest need, also reporting which point set it). The
            // score grows with r, so a candidate is rejected as soon as the point that bound the
            // best candidate already needs a radius scoring worse than the best.
            int crit = -1;
            auto radius_at = [&](const Vec2& c, double reject_above, int& arg) {
                double r = 0.0;
                arg = -1;
                if (crit >= 0) {
                    r = need_of(mine[crit], c);
                    arg = crit;
                    if (score(c, r) >= reject_above) return std::numeric_limits<double>::infinity();
                }
                for (int k = 0; k < static_cast<int>(mine.size()); ++k) {
                    const double q = need_of(mine[k], c);
                    if (q > r) r = q, arg = k;
                }
                return r;
            };
            Vec2 best_c = circles[m].c;
            double best_r = radius_at(best_c, std::numeric_limits<double>::infinity(), crit);
            double best_s = score(best_c, best_r);
            double span = std::max(circles[m].r, 0.02 * problem.size);
            for (int level = 0; level < kLevels; ++level) {
                const Vec2 centre = best_c;
                for (int ring = 1; ring <= kRings; ++ring) {
                    for (int ray = 0; ray < kRays; ++ray) {
                        // Rays of successive rings are staggered so the web has no blind spokes.
                        const double th = 2.0 * kPi * (ray + 0.5 * (ring % 2)) / kRays;
                        const Vec2 c =
                            centre + (span * ring / kRings) * Vec2(std::cos(th), std::sin(th));
                        int arg = -1;
                        const double r = radius_at(c, best_s, arg);
                        if (!std::isfinite(r)) continue;
                        const double s = score(c, r);
                        if (s < best_s) best_s = s, best_c = c, best_r = r, crit = arg;
                    }
                }
                span /= kShrink;
            }
            circles[m] = Circle{best_c, best_r};
            for (int e : u) refresh(e);
        }
    }
}

namespace {

// Cheapest growth of one circle that puts x at least `margin` inside one of its tuples.
void grow_to_cover(const std::vector<CoverEdge>& edges, const std::vector<std::vector<int>>& inc,
                   const Vec2* pts, int npts, double margin, std::vector<Circle>& circles) {
    int best_m = -1;
    double best_r = 0.0, best_cost = std::numeric_limits<double>::infinity();
    for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
        for (int m : {edges[e][0], edges[e][1]}) {
            double r = circles[m].r;
            for (int k = 0; k < npts; ++k)
                r = std::max(r, need_inside(circles, edges[e], m, circles[m].c, pts[k], margin));
            // Rounding at a boundary can make a piece look uncovered although the circle
            // already holds it: always make progress.
            if (r <= circles[m].r) r = circles[m].r + margin;
            const double cost = local_area(circles, edges, inc[m], m, Circle{circles[m].c, r}) -
                                local_area(circles, edges, inc[m], m, circles[m]);
            if (cost < best_cost) best_cost = cost, best_m = m, best_r = r;
        }
    }
    if (best_m >= 0) circles[best_m].r = best_r;
}

bool cover_holes(const CoverProblem& problem, std::vector<Circle>& circles,
                 const std::vector<CoverEdge>& edges, const std::vector<std::vector<int>>& inc,
                 std::vector<Tuple>& tuples, double margin) {
    if (problem.outline.size() < 3) return false;
    const double eps = 1e-7 * problem.size;
    bool changed = false;
    for (std::size_t i = 0; i < tuples.size(); ++i) {
        for (std::size_t j = i + 1; j < tuples.size(); ++j) {
            for (const Vec2& x : tuple_boundary_crossings(tuples[i], tuples[j])) {
                const Vec2 w =
                    tuple_outward_normal(tuples[i], x) + tuple_outward_normal(tuples[j], x);
                if (w.norm() < 1e-9) continue;
                const Vec2 probe = x + eps * w.normalized();
                if (!contains_point(problem.outline, probe)) continue;
                bool covered = false;
                for (const Tuple& t : tuples)
                    covered = covered || tuple_signed_distance(t, probe) <= 0.0;
                if (covered) continue;
                // Cover the hole's whole chord along the probe direction at once, so that a
                // long thin hole does not take many small steps.
                const Vec2 far = x + problem.size * w.normalized();
                double chord = 1.0;
                for (const Tuple& t : tuples) {
                    if (const auto iv = tuple_segment_interval(t, probe, far); iv && iv->lo > 0.0)
                        chord = std::min(chord, iv->lo);
                }
                // ... but never beyond the outline: outside it nothing needs covering.
                const Vec2 dir = far - probe;
                const Polygon& ol = problem.outline;
                for (std::size_t k = 0; k < ol.size(); ++k) {
                    const Vec2 a = ol[k], e = ol[(k + 1) % ol.size()] - a;
                    const double den = cross(dir, e);
                    if (den == 0.0) continue;
                    const double s_ray = cross(a - probe, e) / den;
                    const double s_edge = cross(a - probe, dir) / den;
                    if (s_ray > 0.0 && s_edge >= 0.0 && s_edge <= 1.0)
                        chord = std::min(chord, s_ray);
                }
                const Vec2 pts[3] = {probe, probe + chord * (far - probe),
                                     probe + 0.5 * chord * (far - probe)};
                grow_to_cover(edges, inc, pts, 3, margin, circles);
                tuples = tuples_of(circles, edges);
                changed = true;
            }
        }
    }
    return changed;
}

// The exact containment test of repair_cover, without repairing: every problem segment is
// covered and no hole probe is uncovered.
bool union_covers(const CoverProblem& problem, const std::vector<Tuple>& tuples) {
    for (const auto& seg : problem.segments)
        if (!tuples_cover_segment(tuples, seg[0], seg[1])) return false;
    if (problem.outline.size() < 3) return true;
    const double eps = 1e-7 * problem.size;
    for (std::size_t i = 0; i < tuples.size(); ++i) {
        for (std::size_t j = i + 1; j < tuples.size(); ++j) {
            for (const Vec2& x : tuple_boundary_crossings(tuples[i], tuples[j])) {
                const Vec2 w =
                    tuple_outward_normal(tuples[i], x) + tuple_outward_normal(tuples[j], x);
                if (w.norm() < 1e-9) continue;
                const Vec2 probe = x + eps * w.normalized();
                if (!contains_point(problem.outline, probe)) continue;
                bool covered = false;
                for (const Tuple& t : tuples)
                    covered = covered || tuple_signed_distance(t, probe) <= 0.0;
                if (!covered) return false;
            }
        }
    }
    return true;
}

}  // namespace

void prune_tuples(const CoverProblem& problem, std::vector<Circle>& circles,
                  std::vector<CoverEdge>& edges) {
    std::vector<int> order(edges.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
    const std::vector<Tuple> all = tuples_of(circles, edges);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return tuple_area(all[a]) < tuple_area(all[b]); });
    std::vector<char> kept(edges.size(), 1);
    std::vector<Tuple> rest;
    for (int e : order) {
        if (edges.size() - std::count(kept.begin(), kept.end(), 0) <= 1) break;
        rest.clear();
        for (std::size_t k = 0; k < edges.size(); ++k)
            if (kept[k] && static_cast<int>(k) != e) rest.push_back(all[k]);
        if (union_covers(problem, rest)) kept[e] = 0;
    }
    std::vector<CoverEdge> out_edges;
    for (std::size_t k = 0; k < edges.size(); ++k)
        if (kept[k]) out_edges.push_back(edges[k]);
    // Renumber the circles that are still used.
    std::vector<int> idx(circles.size(), -1);
    std::vector<Circle> out_circles;
    for (CoverEdge& e : out_edges) {
        for (int& v : e) {
            if (idx[v] < 0) {
                idx[v] = static_cast<int>(out_circles.size());
                out_circles.push_back(circles[v]);
            }
            v = idx[v];
        }
    }
    circles = std::move(out_circles);
    edges = std::move(out_edges);
}

bool repair_cover(const CoverProblem& problem, std::vector<Circle>& circles,
                  const std::vector<CoverEdge>& edges) {
    const double margin = kMargin * problem.size;
    const auto inc = incidence(circles.size(), edges);
    for (Circle& c : circles) c.r = std::max(c.r, 2.0 * margin);
    std::vector<Tuple> tuples = tuples_of(circles, edges);
    std::vector<Interval> ivs;
    for (int iter = 0; iter < 100000; ++iter) {
        bool changed = false;
        for (const auto& seg : problem.segments) {
            const Vec2 &p = seg[0], &q = seg[1];
            if (tuples_cover_segment(tuples, p, q)) continue;
            // First uncovered piece [g0, g1] of the segment.
            ivs.clear();
            for (const Tuple& t : tuples)
                if (auto iv = tuple_segment_interval(t, p, q)) ivs.push_back(*iv);
            std::sort(ivs.begin(), ivs.end(),
                      [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
            double reach = 0.0, g0 = -1.0, g1 = 1.0;
            for (const Interval& iv : ivs) {
                if (iv.lo > reach) {
                    g0 = reach;
                    g1 = iv.lo;
                    break;
                }
                reach = std::max(reach, iv.hi);
            }
            if (g0 < 0.0) g0 = reach;
            const Vec2 pts[3] = {p + g0 * (q - p), p + g1 * (q - p), p + 0.5 * (g0 + g1) * (q - p)};
            // Cheapest single-circle growth that puts the whole piece into one tuple.
            grow_to_cover(edges, inc, pts, 3, margin, circles);
            tuples = tuples_of(circles, edges);
            changed = true;
        }
        if (!changed) changed = cover_holes(problem, circles, edges, inc, tuples, margin);
        if (!changed) return true;
    }
    return false;
}

namespace {

// Edges after dropping circle `drop` in favour of `keep` (its neighbours pass to keep).
std::vector<CoverEdge> contract(const std::vector<CoverEdge>& edges, int drop, int keep) {
    std::vector<CoverEdge> out;
    for (CoverEdge e : edges) {
        for (int& v : e)
            if (v == drop) v = keep;
        if (e[0] == e[1]) continue;
        if (e[0] > e[1]) std::swap(e[0], e[1]);
        if (std::find(out.begin(), out.end(), e) == out.end()) out.push_back(e);
    }
    if (out.empty()) out.push_back({keep, keep});
    return out;
}

// Removes circle `drop` (no edge refers to it any more) and renumbers the edges.
void erase_circle(std::vector<Circle>& v, std::vector<Circle>& original,
                  std::vector<CoverEdge>& edges, int drop) {
    v.erase(v.begin() + drop);
    original.erase(original.begin() + drop);
    for (CoverEdge& e : edges)
        for (int& x : e)
            if (x > drop) --x;
}

}  // namespace

namespace {

// A single tuple's best shape does not depend on which medial circles it came from, but the
// per-circle search cannot walk a corner circle across the shape. So a second start is tried:
// two circles on the principal axis of the points, as wide as the shape, near its two ends.
// Returns the optimised pair (also the new reference circles for the energy term).
std::vector<Circle> axis_tuple(const CoverProblem& problem) {
    const std::vector<Vec2>& pts = problem.points;
    Vec2 mean = Vec2::Zero();
    for (const Vec2& p : pts) mean += p;
    mean /= static_cast<double>(pts.size());
    double sxx = 0, sxy = 0, syy = 0;
    for (const Vec2& p : pts) {
        const Vec2 d = p - mean;
        sxx += d.x() * d.x(), sxy += d.x() * d.y(), syy += d.y() * d.y();
    }
    const double th = 0.5 * std::atan2(2 * sxy, sxx - syy);
    const Vec2 u(std::cos(th), std::sin(th));
    double lo = INFINITY, hi = -INFINITY, w = 0.0;
    for (const Vec2& p : pts) {
        lo = std::min(lo, (p - mean).dot(u));
        hi = std::max(hi, (p - mean).dot(u));
        w = std::max(w, std::abs(cross(u, p - mean)));
    }
    const double a = std::min(lo + w, 0.5 * (lo + hi)), b = std::max(hi - w, 0.5 * (lo + hi));
    std::vector<Circle> start = {Circle{mean + a * u, w}, Circle{mean + b * u, w}};
    const std::vector<Circle> ref = start;
    optimise_cover(problem, ref, start, {{0, 1}}, 3);
    return start;
}

// Replaces the capped result by the principal-axis tuple when that one is smaller (one tuple of
// smaller area beats any capped result).
void try_axis_tuple(const CoverProblem& problem, std::vector<Circle>& original,
                    std::vector<Circle>& circles, std::vector<CoverEdge>& edges) {
    if (problem.points.size() < 3) return;
    std::vector<Circle> axis = axis_tuple(problem);
    const std::vector<CoverEdge> axis_edges = {{0, 1}};
    std::vector<Circle> current = circles;
    optimise_cover(problem, original, current, edges, 3);
    // Compare what the builder will deliver: both repaired (the repair can add area).
    std::vector<Circle> axis_fixed = axis;
    repair_cover(problem, axis_fixed, axis_edges);
    repair_cover(problem, current, edges);
    if (tuples_union_area(tuples_of(axis_fixed, axis_edges), 512) <
        tuples_union_area(tuples_of(current, edges), 512)) {
        original = axis;
        circles = std::move(axis);
        edges = axis_edges;
    }
}

}  // namespace

void merge_tuples(const CoverProblem& problem, std::vector<Circle>& original,
                  std::vector<Circle>& circles, std::vector<CoverEdge>& edges, int max_tuples) {
    if (max_tuples <= 0) return;
    // Trials only rank contractions: a third of the points is enough for that and three times
    // cheaper; the final optimisation and the repair use every point.
    CoverProblem coarse;
    coarse.size = problem.size;
    for (std::size_t k = 0; k < problem.points.size(); k += 3)
        coarse.points.push_back(problem.points[k]);
    while (static_cast<int>(edges.size()) > max_tuples) {
        double best_area = std::numeric_limits<double>::infinity();
        std::vector<Circle> best_circles;
        std::vector<CoverEdge> best_edges;
        int best_drop = -1;
        for (const CoverEdge& e : edges) {
            if (e[0] == e[1]) continue;
            // Only the smaller medial circle of a tuple may go: the larger one carries more
            // of the shape, and keeping it avoids greedy paths that end with a corner circle
            // and a grown disc instead of the shape's main axis.
            for (int side = 0; side < 2; ++side) {
                const int keep = e[side], drop = e[1 - side];
                if (original[drop].r > original[keep].r ||
                    (original[drop].r == original[keep].r && drop < keep))
                    continue;
                std::vector<CoverEdge> cand_edges = contract(edges, drop, keep);
                // Re-optimise from the medial circles, not from the grown ones: a grown circle
                // would trap the search in the previous cover's shape.
                std::vector<Circle> cand = original;
                optimise_cover(coarse, original, cand, cand_edges, 2);
                const double a = tuples_union_area(tuples_of(cand, cand_edges), 512);
                if (a < best_area) {
                    best_area = a;
                    best_circles = std::move(cand);
                    best_edges = std::move(cand_edges);
                    best_drop = drop;
                }
            }
        }
        if (best_drop < 0) return;
        circles = std::move(best_circles);
        edges = std::move(best_edges);
        erase_circle(circles, original, edges, best_drop);
    }
    try_axis_tuple(problem, original, circles, edges);
}

}  // namespace matrvo
