#include "shape/ctmat_medial.hpp"

#include <algorithm>
#include <limits>

#include "geometry/circumcircle.hpp"

namespace matrvo {

TriangleKind classify_triangle(const CdtMesh& mesh, int tri) {
    int boundary = 0;
    for (int k = 0; k < 3; ++k) boundary += mesh.nbr[tri][k] < 0 ? 1 : 0;
    if (boundary >= 2) return TriangleKind::T;
    return boundary == 1 ? TriangleKind::S : TriangleKind::J;
}

MedialGraph medial_graph(const CdtMesh& mesh) {
    MedialGraph g;
    const int nt = static_cast<int>(mesh.tris.size());
    std::vector<int> node_of(nt, -1);
    std::vector<TriangleKind> kind(nt);
    for (int t = 0; t < nt; ++t) {
        kind[t] = classify_triangle(mesh, t);
        if (kind[t] == TriangleKind::S) continue;
        node_of[t] = static_cast<int>(g.circles.size());
        const auto& tri = mesh.tris[t];
        g.circles.push_back(
            triangle_enclosing_disc(mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]));
        g.kinds.push_back(kind[t]);
    }
    g.adj.assign(g.circles.size(), {});
    g.alive.assign(g.circles.size(), true);
    for (int t = 0; t < nt; ++t) {
        if (node_of[t] < 0) continue;
        for (int k = 0; k < 3; ++k) {
            int prev = t, cur = mesh.nbr[t][k];
            if (cur < 0) continue;
            // Walk the chain of S triangles: each has exactly one inside neighbour besides prev.
            while (node_of[cur] < 0) {
                int next = -1;
                for (int m = 0; m < 3; ++m) {
                    const int c = mesh.nbr[cur][m];
                    if (c >= 0 && c != prev) next = c;
                }
                if (next < 0) break;  // cannot happen in a polygon triangulation's dual tree
                prev = cur;
                cur = next;
            }
            if (node_of[cur] >= 0 && node_of[cur] != node_of[t])
                g.adj[node_of[t]].push_back(node_of[cur]);
        }
    }
    for (auto& a : g.adj) {
        std::sort(a.begin(), a.end());
        a.erase(std::unique(a.begin(), a.end()), a.end());
    }
    return g;
}

double gamma_ratio(const Circle& a, const Circle& b) {
    const Circle& big = a.r >= b.r ? a : b;
    const Circle& small = a.r >= b.r ? b : a;
    const double den = big.r + small.r;
    if (den <= 0.0) return 0.0;
    return ((big.c - small.c).norm() + small.r) / den;
}

void gamma_filter(MedialGraph& g, double phi) {
    for (;;) {
        int bi = -1, bj = -1;
        double best = std::numeric_limits<double>::infinity();
        for (int i = 0; i < static_cast<int>(g.circles.size()); ++i) {
            if (!g.alive[i]) continue;
            for (int j : g.adj[i]) {
                if (j <= i) continue;
                const double gm = gamma_ratio(g.circles[i], g.circles[j]);
                if (gm < phi && gm < best) best = gm, bi = i, bj = j;
            }
        }
        if (bi < 0) return;
        int drop;
        if (g.kinds[bi] != g.kinds[bj]) {
            drop = g.kinds[bi] == TriangleKind::T ? bi : bj;
        } else if (g.circles[bi].r != g.circles[bj].r) {
            drop = g.circles[bi].r < g.circles[bj].r ? bi : bj;
        } else {
            drop = bj;
        }
        const int keep = drop == bi ? bj : bi;
        g.alive[drop] = false;
        for (int n : g.adj[drop]) {
            auto& an = g.adj[n];
            an.erase(std::remove(an.begin(), an.end(), drop), an.end());
            if (n != keep) {
                an.push_back(keep);
                g.adj[keep].push_back(n);
            }
        }
        g.adj[drop].clear();
        for (int n : {keep}) {
            auto& a = g.adj[n];
            std::sort(a.begin(), a.end());
            a.erase(std::unique(a.begin(), a.end()), a.end());
        }
        for (auto& a : g.adj) {
            std::sort(a.begin(), a.end());
            a.erase(std::unique(a.begin(), a.end()), a.end());
        }
    }
}

void graph_to_ctmat(const MedialGraph& g, std::vector<Circle>& circles,
                    std::vector<std::array<int, 2>>& edges) {
    circles.clear();
    edges.clear();
    std::vector<int> idx(g.circles.size(), -1);
    for (std::size_t i = 0; i < g.circles.size(); ++i) {
        if (!g.alive[i]) continue;
        idx[i] = static_cast<int>(circles.size());
        circles.push_back(g.circles[i]);
    }
    for (std::size_t i = 0; i < g.circles.size(); ++i) {
        if (!g.alive[i]) continue;
        for (int j : g.adj[i])
            if (static_cast<std::size_t>(j) > i && g.alive[j]) edges.push_back({idx[i], idx[j]});
    }
    if (edges.empty() && !circles.empty()) {
        // Disconnected leftovers cannot occur (the dual graph is a tree); a lone circle is [i, i].
        for (int i = 0; i < static_cast<int>(circles.size()); ++i) edges.push_back({i, i});
    }
}

}  // namespace matrvo
