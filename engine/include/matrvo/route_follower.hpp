#pragma once
// Following a route around obstacles from tick to tick. The route planner is memoryless: from a
// spot beside a corner the leg past the corner is clear at one tick and, a few centimetres
// further, not at the next, so the planner's answer can flip between the corner's node and the
// node after it every tick, and an agent whose body is stopped by the corner then stands there
// for good (docs/liveness_layer.md, "Route targets that flip"). The follower notices the flip
// (the planner's answer goes back to the target before the current one) and from then on keeps
// the node it heads for while it is near that node but has not reached it, still sees it, and
// the leg to the planner's answer would pass a corner closer than the body's reach.
#include <optional>
#include <vector>

#include "matrvo/route_planner.hpp"

namespace matrvo {

// One agent's memory of its route targets.
struct RouteMemory {
    std::optional<Vec2> target;  // what the agent heads for
    std::optional<Vec2> before;  // the target before `target`
    bool keeping = false;        // a flip was seen: `target` is kept while keep_target allows
};

// Whether to stay on `kept` (the node the agent heads for) rather than take the planner's
// `next`: kept is neither `next` nor the leg's end `to`, the agent at `pos` is at least half
// the clearance from it (not reached) and at most one clearance (beside it), sees it
// (sight_clear), and the leg to `next` passes some counted corner closer than `reach` (the
// body's reach from its origin).
bool keep_target(const RoutePlanner& planner, const Vec2& pos, const Vec2& to, const Vec2& kept,
                 const Vec2& next, double reach);

// The target to head for from `pos` on the way to `to`, given the planner's `next` for it, and
// the memory updated: `next`, or while a flip is being kept, the node kept (keep_target).
Vec2 follow_route(const RoutePlanner& planner, RouteMemory& memory, const Vec2& pos, const Vec2& to,
                  const Vec2& next, double reach);

}  // namespace matrvo
