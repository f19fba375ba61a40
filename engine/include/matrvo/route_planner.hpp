#pragma once
// Global routing around static obstacles: reciprocal velocity obstacles are local, so an agent
// whose straight line to its goal runs into a wall presses against it forever (a door far
// along the wall, a block between two streets). The planner is a visibility graph: nodes sit
// `clearance` outside every convex corner of every obstacle; two points see each other when the
// segment between them meets no obstacle and passes every convex corner at half the clearance
// or more (sight_clear). All-pairs shortest paths between the nodes are computed once
// (Floyd-Warshall; tens to a few hundred nodes), so a query is a visibility scan plus a minimum
// over visible node pairs. Hand-written because no library here routes in the
// plane, and the graph is too small for a general graph library to pay for itself.
#include <vector>

#include "matrvo/polygon.hpp"

namespace matrvo {

class RoutePlanner {
  public:
    RoutePlanner() = default;
    // obstacles: simple polygons, either orientation; clearance > 0 (m).
    RoutePlanner(const std::vector<Polygon>& obstacles, double clearance);

    // Where to head next on the shortest route from `from` to `to`: `to` itself when the segment
    // is clear (or when no route exists), otherwise the first node of the shortest route. Nodes
    // closer than half the clearance to `from` are not taken as the first node (the agent is
    // there: the route goes on from it). Every leg, the one from `from` included, is checked with
    // sight_clear. `scratch` is reused so that queries do not allocate.
    Vec2 next(const Vec2& from, const Vec2& to, std::vector<int>& scratch) const;
    // Length of that shortest route (the straight distance when clear); < 0 when none exists.
    double route_length(const Vec2& from, const Vec2& to) const;

    bool visible(const Vec2& p, const Vec2& q) const;
    // A leg from p to q: visible, and no convex corner lies closer than half the clearance to
    // the segment between its ends. The point test alone lets a leg graze a corner that the
    // agent's body cannot pass: the agent is stopped at the corner by its obstacle lines, drifts
    // a few centimetres to where the leg is blocked, is sent back to the corner node, and the
    // target flips between the two every tick (four_square_160). Half the clearance is the
    // distance at which a node counts as reached, so from the edge of that disc a leg along the
    // node's edge still passes the corner at that distance. Corners closer than that to p or q
    // do not count: an agent pressed against a corner, or a goal beside one, is left to the point
    // test rather than to no route at all.
    bool sight_clear(const Vec2& p, const Vec2& q) const {
        return sight_clear(p, q, 0.5 * clearance_);
    }
    // The same with every counted corner passed at `pass` or more instead of half the clearance
    // (the corners within half the clearance of p or q still do not count).
    bool sight_clear(const Vec2& p, const Vec2& q, double pass) const;
    const std::vector<Vec2>& nodes() const { return nodes_; }
    double clearance() const { return clearance_; }

  private:
    struct Best {
        int first = -1;  // first node, -1: direct
        double length = -1.0;
    };
    Best best(const Vec2& from, const Vec2& to, std::vector<int>& seen_to) const;

    double clearance_ = 0.0;
    std::vector<Polygon> obstacles_;  // counter-clockwise
    std::vector<Vec2> nodes_;
    std::vector<Vec2> corners_;  // the convex corners (sight_clear)
    std::vector<double> dist_;   // nodes_ x nodes_, row-major; infinity when disconnected
};

}  // namespace matrvo
