#include "shape/ctmat_triangulation.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <queue>
#include <unordered_map>

namespace matrvo {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<int, K>;  // inside-triangle index or -1
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact_predicates_tag: should two constraints cross because of rounding in the samples (a
// near-degenerate sliver), CGAL inserts the crossing point instead of failing.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

}  // namespace

CdtMesh triangulate_polygon(const std::vector<Vec2>& ring) {
    CdtMesh mesh;
    mesh.points = ring;
    const int n = static_cast<int>(ring.size());
    if (n < 3) return mesh;
    Cdt cdt;
    std::vector<Cdt::Vertex_handle> vh(n);
    for (int i = 0; i < n; ++i) {
        vh[i] = cdt.insert(K::Point_2(ring[i].x(), ring[i].y()));
        vh[i]->info() = i;
    }
    for (int i = 0; i < n; ++i) {
        if (vh[i] != vh[(i + 1) % n]) cdt.insert_constraint(vh[i], vh[(i + 1) % n]);
    }
    // Steiner points (only for near-degenerate input) get indices after the ring.
    for (auto vit = cdt.finite_vertices_begin(); vit != cdt.finite_vertices_end(); ++vit) {
        const Cdt::Vertex_handle v = vit;
        const bool known = v->info() >= 0 && v->info() < n && vh[v->info()] == v;
        if (!known) {
            v->info() = static_cast<int>(mesh.points.size());
            mesh.points.emplace_back(v->point().x(), v->point().y());
        }
    }
    // Flood from the infinite face; crossing a constraint toggles outside -> inside. For a
    // simple polygon one toggle suffices: everything reached without crossing is outside.
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -2;
    std::queue<Cdt::Face_handle> todo;
    cdt.infinite_face()->info() = -1;
    todo.push(cdt.infinite_face());
    std::vector<Cdt::Face_handle> inside_seeds;
    while (!todo.empty()) {
        const Cdt::Face_handle f = todo.front();
        todo.pop();
        for (int k = 0; k < 3; ++k) {
            const Cdt::Face_handle g = f->neighbor(k);
            if (g->info() != -2) continue;
            if (cdt.is_constrained(Cdt::Edge(f, k))) {
                inside_seeds.push_back(g);
                continue;
            }
            g->info() = -1;
            todo.push(g);
        }
    }
    for (const Cdt::Face_handle& s : inside_seeds) {
        if (s->info() != -2) continue;
        s->info() = static_cast<int>(mesh.tris.size());
        mesh.tris.push_back({});
        todo.push(s);
        while (!todo.empty()) {
            const Cdt::Face_handle f = todo.front();
            todo.pop();
            for (int k = 0; k < 3; ++k) {
                const Cdt::Face_handle g = f->neighbor(k);
                if (g->info() != -2 || cdt.is_constrained(Cdt::Edge(f, k))) continue;
                g->info() = static_cast<int>(mesh.tris.size());
                mesh.tris.push_back({});
                todo.push(g);
            }
        }
    }
    mesh.nbr.assign(mesh.tris.size(), {-1, -1, -1});
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        const int t = f->info();
        if (t < 0) continue;
        for (int k = 0; k < 3; ++k) {
            mesh.tris[t][k] = f->vertex(k)->info();  // CGAL faces are counter-clockwise
            const Cdt::Face_handle g = f->neighbor(k);
            const bool boundary = cdt.is_constrained(Cdt::Edge(f, k)) || g->info() < 0;
            mesh.nbr[t][k] = boundary ? -1 : g->info();
        }
    }
    return mesh;
}

}  // namespace matrvo
