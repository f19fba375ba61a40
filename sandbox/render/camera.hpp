#pragma once
// The 2D camera: world metres (y up) <-> screen pixels (origin top-left, y down).
#include <algorithm>
#include <array>

#include "matrvo/types.hpp"

namespace matrvo::render {

struct Camera {
    Vec2 centre = Vec2::Zero();  // world point at the viewport centre
    double px_per_m = 10.0;      // zoom
    int width = 1280;            // viewport, pixels
    int height = 720;

    Vec2 to_screen(const Vec2& w) const {
        return Vec2((w.x() - centre.x()) * px_per_m + 0.5 * width,
                    0.5 * height - (w.y() - centre.y()) * px_per_m);
    }
    Vec2 to_world(const Vec2& s) const {
        return Vec2((s.x() - 0.5 * width) / px_per_m + centre.x(),
                    (0.5 * height - s.y()) / px_per_m + centre.y());
    }
    // world -> clip space as (scale.x, scale.y, offset.x, offset.y), the shaders' u_view.
    std::array<float, 4> clip_transform() const {
        const double sx = 2.0 * px_per_m / width, sy = 2.0 * px_per_m / height;
        return {static_cast<float>(sx), static_cast<float>(sy),
                static_cast<float>(-centre.x() * sx), static_cast<float>(-centre.y() * sy)};
    }
    void pan_pixels(const Vec2& d) { centre -= Vec2(d.x(), -d.y()) / px_per_m; }
    // Zoom by `factor` keeping the world point under screen pixel `anchor` fixed.
    void zoom_at(const Vec2& anchor, double factor) {
        const Vec2 before = to_world(anchor);
        px_per_m = std::clamp(px_per_m * factor, 0.05, 5000.0);
        centre += before - to_world(anchor);
    }
    // Frames the box [lo, hi] with a margin (fraction of the view).
    void fit(const Vec2& lo, const Vec2& hi, double margin = 0.08) {
        centre = 0.5 * (lo + hi);
        const Vec2 ext = (hi - lo).cwiseMax(Vec2(1e-3, 1e-3));
        px_per_m = (1.0 - 2.0 * margin) * std::min(width / ext.x(), height / ext.y());
    }
};

}  // namespace matrvo::render
