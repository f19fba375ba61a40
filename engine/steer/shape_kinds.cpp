#include "steer/shape_kinds.hpp"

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

std::uint32_t ShapeKinds::kind_for(const std::shared_ptr<const ShapeModel>& shape, double margin) {
    const auto key = std::make_pair(shape.get(), margin);
    auto it = kind_of_.find(key);
    if (it != kind_of_.end()) return it->second;
    const auto k = static_cast<std::uint32_t>(kinds_.size());
    kinds_.push_back(make_shape_kind(shape, kEllipseVertices, margin));
    kind_of_.emplace(key, k);
    return k;
}

void ShapeKinds::clear() {
    kinds_.clear();
    kind_of_.clear();
}

void KindTables::ensure(Method method, std::span<const ShapeKind> kinds) {
    if (method == Method::ervo) ensure_ervo(kinds);
    if (method == Method::matrvo_pre) ensure_tuples(kinds);
}

bool KindTables::ready(Method method, std::size_t kinds) const {
    switch (method) {
        case Method::ervo:
            return ervo_kinds_ == kinds;
        case Method::matrvo_pre:
            return tuples_ && tuple_kinds_ == kinds;
        case Method::orca:
        case Method::matrvo:
            return true;
    }
    return true;
}

void KindTables::clear() {
    ervo_.clear();
    ervo_kinds_ = 0;
    tuples_.reset();
    tuple_kinds_ = 0;
}

std::size_t KindTables::memory_bytes() const {
    std::size_t bytes = 0;
    for (const auto& t : ervo_)
        if (t) bytes += t->memory_bytes();
    if (tuples_) bytes += tuples_->memory_bytes();
    return bytes;
}

std::size_t KindTables::memory_bytes_of_kind(std::uint32_t kind) const {
    std::size_t bytes = 0;
    if (kind < ervo_kinds_)
        for (std::size_t b = 0; b < ervo_kinds_; ++b)
            if (const auto& t = ervo_[kind * ervo_kinds_ + b]) bytes += t->memory_bytes();
    if (tuples_ && kind < tuple_kinds_)
        bytes += tuples_->memory_bytes_of_shape(static_cast<int>(kind));
    return bytes;
}

// The tables of kinds already covered are moved into the larger square, not rebuilt.
void KindTables::ensure_ervo(std::span<const ShapeKind> kinds) {
    const std::size_t n = kinds.size();
    if (ervo_kinds_ == n) return;
    std::vector<std::unique_ptr<ErvoTable>> t(n * n);
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b) {
            if (a < ervo_kinds_ && b < ervo_kinds_)
                t[a * n + b] = std::move(ervo_[a * ervo_kinds_ + b]);
            else
                t[a * n + b] =
                    std::make_unique<ErvoTable>(kinds[a].model->ellipse, kinds[b].model->ellipse);
        }
    ervo_ = std::move(t);
    ervo_kinds_ = n;
}

// Every new kind is registered in kind order, so that table shape ids equal kind ids.
void KindTables::ensure_tuples(std::span<const ShapeKind> kinds) {
    if (!tuples_) tuples_ = std::make_unique<MinkowskiTable>();
    for (; tuple_kinds_ < kinds.size(); ++tuple_kinds_)
        tuples_->add_shape(kinds[tuple_kinds_].steer_ctmat);
}

}  // namespace matrvo
