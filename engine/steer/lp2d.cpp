#include "steer/lp2d.hpp"

#include <algorithm>
#include <cmath>

namespace matrvo {

namespace {
constexpr double kParallel = 1e-9;     // |cross| of unit directions below which lines are parallel
constexpr double kCoincident = 1e-12;  // m/s: parallel lines this close count as coincident

// How far v lies on the forbidden side of the line (positive = violated).
inline double penetration(const HalfPlane& l, const Vec2& v) {
    return cross(l.direction, l.point - v);
}
}  // namespace

bool linear_program1(std::span<const HalfPlane> lines, size_t index, double radius, const Vec2& opt,
                     bool direction_opt, Vec2& result) {
    const HalfPlane& line = lines[index];
    // Points p + t d of the line inside the speed disc: |p + t d|^2 <= R^2.
    const double pd = line.point.dot(line.direction);
    const double disc = pd * pd + radius * radius - line.point.squaredNorm();
    if (disc < 0.0) return false;
    const double root = std::sqrt(disc);
    double t_left = -pd - root, t_right = -pd + root;
    for (size_t i = 0; i < index; ++i) {
        // Line i holds at p + t d  <=>  cross(d_i, p - p_i) - t cross(d, d_i) >= 0.
        const double denom = cross(line.direction, lines[i].direction);
        const double numer = cross(lines[i].direction, line.point - lines[i].point);
        if (std::abs(denom) <= kParallel) {
            if (numer < -kCoincident) return false;  // parallel and on the forbidden side
            continue;
        }
        const double t = numer / denom;
        if (denom > 0.0)
            t_right = std::min(t_right, t);
        else
            t_left = std::max(t_left, t);
        if (t_left > t_right) return false;
    }
    double t;
    if (direction_opt)
        t = opt.dot(line.direction) > 0.0 ? t_right : t_left;
    else
        t = std::clamp(line.direction.dot(opt - line.point), t_left, t_right);
    result = line.point + t * line.direction;
    return true;
}

size_t linear_program2(std::span<const HalfPlane> lines, double radius, const Vec2& opt,
                       bool direction_opt, Vec2& result) {
    if (direction_opt)
        result = opt * radius;
    else if (opt.squaredNorm() > radius * radius)
        result = opt.normalized() * radius;
    else
        result = opt;
    for (size_t i = 0; i < lines.size(); ++i) {
        if (penetration(lines[i], result) <= 0.0) continue;
        // The optimum of lines [0, i] lies on line i (incremental LP, Seidel / de Berg et al.).
        const Vec2 keep = result;
        if (!linear_program1(lines, i, radius, opt, direction_opt, result)) {
            result = keep;
            return i;
        }
    }
    return lines.size();
}

void linear_program3(std::span<const HalfPlane> lines, size_t num_obstacle_lines, size_t begin_line,
                     double radius, Vec2& result, LpScratch& scratch) {
    // Minimise the largest penetration d of the agent lines: a 3D LP in (v, d) solved as a
    // sequence of 2D programs. When line i is violated by more than the current d, the new
    // optimum keeps d equal for line i and the worst earlier line: each earlier line j becomes
    // the bisector of lines i and j, and we move as far as possible into line i.
    double distance = 0.0;
    for (size_t i = begin_line; i < lines.size(); ++i) {
        if (penetration(lines[i], result) <= distance) continue;
        auto& proj = scratch.projected;
        proj.assign(lines.begin(), lines.begin() + static_cast<std::ptrdiff_t>(num_obstacle_lines));
        for (size_t j = num_obstacle_lines; j < i; ++j) {
            const double det = cross(lines[i].direction, lines[j].direction);
            HalfPlane line;
            if (std::abs(det) <= kParallel) {
                if (lines[i].direction.dot(lines[j].direction) > 0.0) continue;  // same direction
                line.point = 0.5 * (lines[i].point + lines[j].point);            // opposite
            } else {
                line.point = lines[i].point +
                             (cross(lines[j].direction, lines[i].point - lines[j].point) / det) *
                                 lines[i].direction;
            }
            line.direction = (lines[j].direction - lines[i].direction).normalized();
            proj.push_back(line);
        }
        const Vec2 keep = result;
        if (linear_program2(proj, radius, perp(lines[i].direction), true, result) < proj.size()) {
            // Only rounding can make this fail: the previous result was feasible for proj.
            result = keep;
        }
        distance = penetration(lines[i], result);
    }
}

Vec2 solve_velocity(std::span<const HalfPlane> lines, size_t num_obstacle_lines, double max_speed,
                    const Vec2& pref, LpScratch& scratch) {
    Vec2 result;
    const size_t fail = linear_program2(lines, max_speed, pref, false, result);
    scratch.feasible = fail == lines.size();
    if (!scratch.feasible)
        linear_program3(lines, num_obstacle_lines, fail, max_speed, result, scratch);
    return result;
}

}  // namespace matrvo
