#pragma once
// Shape kinds: what the engine derives once from a ShapeModel and a steering margin, shared by
// every agent of that shape and margin, and the precomputed tables indexed by kind (ERVO ellipse
// sums for every ordered pair of kinds, matrvo-pre tuple sums).
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "geometry/circle_hull.hpp"
#include "matrvo/method.hpp"
#include "matrvo/shape_model.hpp"
#include "shape/width_table.hpp"
#include "steer/ervo_table.hpp"
#include "steer/minkowski_table.hpp"

namespace matrvo {

// Vertices of the polygon circumscribed about each ellipse (as ErvoTableOptions::polygon_vertices).
inline constexpr int kEllipseVertices = 16;

struct ShapeKind {
    std::shared_ptr<const ShapeModel> model;
    double margin = 0.0;  // SimParams::ctmat_margin the steering tuples were built with
    // The model's CTMAT with every radius grown by margin: what matrvo, matrvo-pre and the fit
    // heading policy steer with. (The model's own CTMAT is the one audits judge.)
    Ctmat steer_ctmat;
    // A disc containing the outline and every proxy (disc, ellipse polygon, tuples), centred on
    // the minimum enclosing disc: the extent used for neighbour distances and skip tests, the
    // same for every method so that all methods see the same neighbours.
    Circle bound;
    std::vector<Circle> tuple_c0, tuple_c1;  // CTMAT tuples as circle pairs (i == j: twice)
    std::vector<Circle> tuple_bound;         // disc containing each tuple
    std::vector<TupleHull> tuple_hull;       // each tuple with its tangent normals (shape frame)
    Polygon ellipse_polygon;                 // circumscribed polygon of the ellipse (obstacles)
    WidthTable width;                        // width of the tuples' hull by direction (fit)
};

ShapeKind make_shape_kind(std::shared_ptr<const ShapeModel> model, int ellipse_vertices,
                          double ctmat_margin);

// The distinct (ShapeModel, margin) pairs in order of first use: kind ids are stable until
// clear(), and the tables below are indexed by them.
class ShapeKinds {
  public:
    // The kind of this shape with this steering margin, made on first use.
    std::uint32_t kind_for(const std::shared_ptr<const ShapeModel>& shape, double margin);
    void clear();

    std::size_t size() const { return kinds_.size(); }
    const ShapeKind& operator[](std::uint32_t k) const { return kinds_[k]; }
    std::span<const ShapeKind> all() const { return kinds_; }

  private:
    std::vector<ShapeKind> kinds_;
    std::map<std::pair<const ShapeModel*, double>, std::uint32_t> kind_of_;
};

// The tables a method needs, grown as kinds are added: built on the first step of their method,
// kept while kinds only grow.
class KindTables {
  public:
    // Builds what `method` needs for every kind not covered yet (nothing for orca and matrvo).
    void ensure(Method method, std::span<const ShapeKind> kinds);
    // True when `method` needs nothing built for this many kinds.
    bool ready(Method method, std::size_t kinds) const;
    void clear();

    // ERVO: table for kinds (ka, kb) at ervo()[ka * kinds + kb].
    std::span<const std::unique_ptr<ErvoTable>> ervo() const { return ervo_; }
    // matrvo-pre; shape ids are kind ids. Null before the first matrvo-pre step.
    const MinkowskiTable* tuples() const { return tuples_.get(); }
    std::size_t memory_bytes() const;
    // The tables whose first (own) kind is `kind`: ERVO (kind, b) for every b, and matrvo-pre's
    // entries with agent A of this kind.
    std::size_t memory_bytes_of_kind(std::uint32_t kind) const;

  private:
    void ensure_ervo(std::span<const ShapeKind> kinds);
    void ensure_tuples(std::span<const ShapeKind> kinds);

    std::vector<std::unique_ptr<ErvoTable>> ervo_;  // ervo_kinds_^2
    std::size_t ervo_kinds_ = 0;
    std::unique_ptr<MinkowskiTable> tuples_;
    std::size_t tuple_kinds_ = 0;
};

}  // namespace matrvo
