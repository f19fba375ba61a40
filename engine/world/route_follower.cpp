#include "matrvo/route_follower.hpp"

namespace matrvo {

bool keep_target(const RoutePlanner& planner, const Vec2& pos, const Vec2& to, const Vec2& kept,
                 const Vec2& next, double reach) {
    if (kept == next || kept == to) return false;
    const double c = planner.clearance();
    const double d = (pos - kept).norm();
    if (d < 0.5 * c || d > c || !planner.sight_clear(pos, kept)) return false;
    return !planner.sight_clear(pos, next, reach);
}

Vec2 follow_route(const RoutePlanner& planner, RouteMemory& memory, const Vec2& pos, const Vec2& to,
                  const Vec2& next, double reach) {
    // A flip: the planner sends the agent back to the target it had before the current one.
    if (!memory.keeping && memory.target && memory.before && next != *memory.target &&
        next == *memory.before)
        memory.keeping = true;
    Vec2 target = next;
    if (memory.keeping) {
        if (keep_target(planner, pos, to, *memory.target, next, reach))
            target = *memory.target;
        else
            memory.keeping = false;
    }
    if (!memory.target || target != *memory.target) {
        memory.before = memory.target;
        memory.target = target;
    }
    return target;
}

}  // namespace matrvo
