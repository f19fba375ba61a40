#pragma once
// What the rest of the engine knows about an agent's shape: its exact outline and the three
// conservative proxies (CTMAT tuples, minimum enclosing disc, minimum enclosing ellipse), all in
// the agent's local frame (x forward). No CGAL type ever appears here.
#include <string>
#include <vector>

#include "matrvo/types.hpp"

namespace matrvo {

// A tuple is the convex hull of two medial circles (paper Fig. 2b); i == j is a single circle.
struct TupleIndex {
    int i = 0;
    int j = 0;
    bool operator==(const TupleIndex&) const = default;
};

struct Ctmat {
    std::vector<Circle> circles;
    std::vector<TupleIndex> tuples;
};

struct CtmatOptions {
    double sample_spacing = 0.0;  // boundary sample spacing in metres; <= 0: 2 % of the diameter
    double phi = 1.0;             // Gamma filter threshold (paper Eq. 1)
    int max_tuples = 0;           // 0: no cap; otherwise merge tuples until at most this many
};

struct ShapeModel {
    std::string name;
    Polygon outline;    // validated, counter-clockwise
    double area = 0.0;  // outline area, m^2
    double mass = 0.0;  // kg (from the file, or density * area)
    Ctmat ctmat;        // union of tuples contains the outline (Theorem 1)
    Circle disc;        // minimum enclosing disc
    Ellipse ellipse;    // minimum enclosing ellipse

    // m, how far the body reaches from its local origin: the enclosing disc's radius plus the
    // disc centre's offset from the origin (the radius of a disc about the origin holding it).
    double reach() const { return reach_from_origin(disc); }
};

}  // namespace matrvo
