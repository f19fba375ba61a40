#include "steer/constraints_frame.hpp"

#include <algorithm>

#include "geometry/ellipse_polygon.hpp"
#include "shape/ctmat_margin.hpp"
#include "steer/velocity_obstacle.hpp"

namespace matrvo {

ShapeKind make_shape_kind(std::shared_ptr<const ShapeModel> model, int ellipse_vertices,
                          double ctmat_margin) {
    ShapeKind k;
    const ShapeModel& m = *model;
    k.model = std::move(model);
    k.margin = ctmat_margin;
    k.steer_ctmat = inflated(m.ctmat, ctmat_margin);
    for (const TupleIndex& t : k.steer_ctmat.tuples) {
        const Circle& c0 = k.steer_ctmat.circles[static_cast<std::size_t>(t.i)];
        const Circle& c1 = k.steer_ctmat.circles[static_cast<std::size_t>(t.j)];
        k.tuple_c0.push_back(c0);
        k.tuple_c1.push_back(c1);
        k.tuple_bound.push_back(tuple_bounding_disc(c0, c1));
        TupleHull h;
        tuple_hull(c0, c1, h);
        k.tuple_hull.push_back(h);
    }
    k.ellipse_polygon = circumscribed_polygon(m.ellipse, ellipse_vertices);
    k.width = WidthTable(k.steer_ctmat);
    // One extent for every method: the disc around the minimum enclosing disc's centre that
    // contains every representation, so the neighbour sets are identical across methods.
    const Vec2 c = m.disc.c;
    double r = m.disc.r;
    for (const Vec2& v : m.outline) r = std::max(r, (v - c).norm());
    for (const Circle& b : k.tuple_bound) r = std::max(r, (b.c - c).norm() + b.r);
    for (const Vec2& v : k.ellipse_polygon) r = std::max(r, (v - c).norm());
    k.bound = Circle{c, r};
    return k;
}

double max_relative_speed(const ConstraintFrame& f, std::uint32_t a, std::uint32_t b) {
    return f.speed_bound[a] + f.speed_bound[b];
}

VoQuery agent_vo_query(const ConstraintFrame& f, std::uint32_t a, std::uint32_t b) {
    VoQuery q;
    q.v_a = f.vel[a];
    q.v_b = f.vel[b];
    q.tau = f.tau;
    q.dt = f.dt;
    q.share = responsibility_share(f.responsibility[a], f.responsibility[b]);
    return q;
}

}  // namespace matrvo
