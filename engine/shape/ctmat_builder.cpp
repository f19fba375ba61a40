// CTMAT construction pipeline (paper Sec. 3.3); each stage lives in its own unit:
// ctmat_triangulation (CGAL CDT), ctmat_medial (T/S/J, medial circles, Gamma filter),
// ctmat_cover (cover optimisation, exact repair, tuple merging).
#include "matrvo/ctmat_builder.hpp"

#include <algorithm>
#include <cmath>

#include "shape/ctmat_cover.hpp"
#include "shape/ctmat_medial.hpp"
#include "shape/ctmat_triangulation.hpp"
#include "shape/proxies.hpp"

namespace matrvo {
namespace {

// Default spacing as a fraction of the diameter, and a cap on the number of samples so that a
// tiny user spacing cannot make the triangulation explode.
constexpr double kDefaultSpacing = 0.02;
constexpr std::size_t kMaxSamples = 20000;

double diameter_of(const Polygon& poly) {
    double d = 0.0;
    for (std::size_t i = 0; i < poly.size(); ++i)
        for (std::size_t j = i + 1; j < poly.size(); ++j)
            d = std::max(d, (poly[i] - poly[j]).norm());
    return d;
}

double perimeter_of(const Polygon& poly) {
    double p = 0.0;
    for (std::size_t i = 0; i < poly.size(); ++i)
        p += (poly[(i + 1) % poly.size()] - poly[i]).norm();
    return p;
}

// Uniform samples on every edge; every vertex is kept (paper Sec. 3.3).
std::vector<Vec2> sample_boundary(const Polygon& poly, double spacing) {
    spacing = std::max(spacing, perimeter_of(poly) / static_cast<double>(kMaxSamples));
    std::vector<Vec2> ring;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec2& a = poly[i];
        const Vec2& b = poly[(i + 1) % poly.size()];
        const int k = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
        for (int j = 0; j < k; ++j) ring.push_back(a + (static_cast<double>(j) / k) * (b - a));
    }
    return ring;
}

CoverProblem cover_problem(const Polygon& outline, const CdtMesh& mesh, double size) {
    CoverProblem pr;
    pr.size = size;
    pr.outline = outline;
    pr.points = mesh.points;
    for (const auto& t : mesh.tris)
        pr.points.push_back((mesh.points[t[0]] + mesh.points[t[1]] + mesh.points[t[2]]) / 3.0);
    for (std::size_t i = 0; i < outline.size(); ++i)
        pr.segments.push_back({outline[i], outline[(i + 1) % outline.size()]});
    // Inner triangulation edges too: with the boundary they must all be covered (interior).
    for (std::size_t t = 0; t < mesh.tris.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const int n = mesh.nbr[t][k];
            if (n < 0 || static_cast<std::size_t>(n) < t) continue;
            pr.segments.push_back(
                {mesh.points[mesh.tris[t][(k + 1) % 3]], mesh.points[mesh.tris[t][(k + 2) % 3]]});
        }
    }
    return pr;
}

}  // namespace

Ctmat build_ctmat(const Polygon& outline, const CtmatOptions& options) {
    Ctmat out;
    if (outline.size() < 3) return out;
    const double size = diameter_of(outline);
    const double spacing =
        options.sample_spacing > 0.0 ? options.sample_spacing : kDefaultSpacing * size;
    const CdtMesh mesh = triangulate_polygon(sample_boundary(outline, spacing));
    MedialGraph graph = medial_graph(mesh);
    gamma_filter(graph, options.phi);
    std::vector<Circle> circles;
    std::vector<std::array<int, 2>> edges;
    graph_to_ctmat(graph, circles, edges);
    if (circles.empty()) {  // no inside triangle: fall back to the enclosing disc
        out.circles.push_back(min_enclosing_disc(outline));
        out.tuples.push_back({0, 0});
        return out;
    }
    const CoverProblem problem = cover_problem(outline, mesh, size);
    std::vector<Circle> original = circles;  // merge_tuples starts every trial from these
    merge_tuples(problem, original, circles, edges, options.max_tuples);
    optimise_cover(problem, original, circles, edges, 3);
    repair_cover(problem, circles, edges);
    prune_tuples(problem, circles, edges);
    out.circles = circles;
    for (const auto& e : edges) out.tuples.push_back({e[0], e[1]});
    return out;
}

}  // namespace matrvo
