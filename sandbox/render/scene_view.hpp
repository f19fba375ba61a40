#pragma once
// What the renderer draws: a plain snapshot of a scene, filled by the caller (the editor, `shot`,
// `run --frames`) from whatever owns the simulation. The renderer never sees Box2D or the steering
// state; it consumes this description (Box2D's debug-draw idea).
#include <cstdint>
#include <vector>

#include "matrvo/shape_model.hpp"
#include "matrvo/types.hpp"

namespace matrvo::render {

// 0xAABBGGRR, the byte order of an RGBA8 pixel in memory.
using Rgba = std::uint32_t;
constexpr Rgba rgba(int r, int g, int b, int a = 255) {
    return static_cast<Rgba>(r) | static_cast<Rgba>(g) << 8 | static_cast<Rgba>(b) << 16 |
           static_cast<Rgba>(a) << 24;
}

enum class Highlight : std::uint8_t { none, exact_contact, false_positive };

struct AgentView {
    const ShapeModel* shape = nullptr;  // owned by the caller; outline, CTMAT, disc, ellipse
    Vec2 position = Vec2::Zero();
    double heading = 0.0;
    Vec2 velocity = Vec2::Zero();
    Vec2 goal = Vec2::Zero();
    bool has_goal = true;
    Rgba color = rgba(70, 130, 200);
    Highlight highlight = Highlight::none;
    bool selected = false;
};

struct Layers {
    bool outlines = true;
    bool tuples = true;
    bool medial_axis = true;
    bool discs = false;
    bool ellipses = false;
    bool goals = true;
    bool velocities = true;
    bool trails = true;
    bool grid = true;
};

struct SceneView {
    std::vector<AgentView> agents;
    std::vector<Polygon> obstacles;  // world frame
    // Trails: points of agent k are trail_points[trail_offsets[k] .. trail_offsets[k + 1]).
    std::vector<Vec2> trail_points;
    std::vector<int> trail_offsets;
    Layers layers;
    Rgba background = rgba(24, 26, 30);
};

// Colours used for the layers (documented in docs/frontend.md).
namespace palette {
constexpr Rgba exact_contact = rgba(230, 40, 40);
constexpr Rgba false_positive = rgba(250, 150, 30);
constexpr Rgba tuple_fill = rgba(120, 220, 140, 46);
constexpr Rgba tuple_stroke = rgba(120, 220, 140, 200);
constexpr Rgba medial_axis = rgba(240, 240, 120, 220);
constexpr Rgba disc = rgba(200, 120, 240, 200);
constexpr Rgba ellipse = rgba(90, 200, 240, 200);
constexpr Rgba goal = rgba(240, 240, 240, 200);
constexpr Rgba velocity = rgba(255, 255, 255, 230);
constexpr Rgba trail = rgba(150, 150, 160, 110);
constexpr Rgba obstacle = rgba(110, 110, 118);
constexpr Rgba selection = rgba(255, 235, 60);
constexpr Rgba grid = rgba(40, 43, 50);
}  // namespace palette

}  // namespace matrvo::render
