#pragma once
// Draws a SceneView with OpenGL 4.5 core: filled outlines (one triangulated mesh per shape,
// instanced per agent), CTMAT tuples and discs as signed-distance quads (one instance per circle
// hull), ellipses, and thick segments for the medial axis, velocities, trails, goals and grid.
// All per-frame arrays are members reused across frames.
#include <cstdint>
#include <filesystem>
#include <unordered_map>
#include <vector>

#include "render/camera.hpp"
#include "render/scene_view.hpp"

namespace matrvo::render {

class SceneRenderer {
  public:
    explicit SceneRenderer(const std::filesystem::path& shader_dir);  // needs a current context
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    // Clears to the scene's background and draws it.
    void render(const SceneView& scene, const Camera& camera);
    // Forget cached meshes (call when ShapeModels were destroyed and may be reallocated).
    void invalidate_meshes();

    struct PoseInstance {
        float x, y, c, s;
        Rgba color;
    };
    struct HullInstance {
        float c1[3];
        float c2[3];
        Rgba fill;
        Rgba stroke;
    };
    struct EllipseInstance {
        float x, y, a, b, angle;
        Rgba color;
    };
    struct SegmentInstance {
        float x0, y0, x1, y1, width;
        Rgba color;
    };

  private:
    struct MeshRange {
        int first = 0;
        int count = 0;
        std::size_t outline_size = 0;
        Vec2 v0 = Vec2::Zero();
        // Impostor texture of the shape (see shaders/sprite.vert), re-rendered when the zoom
        // moves away from its resolution.
        unsigned tex = 0, fbo = 0;
        int tw = 0, th = 0;
        Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();
        double texel_per_m = 0.0;
    };
    void update_sprite(MeshRange& m, const ShapeModel& shape, double px_per_m);
    void release_sprites();
    void draw_sprites(const Layers& layers, const Camera& camera);
    int mesh_for(const ShapeModel* shape);
    void upload_meshes();
    void build_instances(const SceneView& scene, const Camera& camera);
    void add_grid(const Camera& camera);
    void add_segment(const Vec2& a, const Vec2& b, float width, Rgba color);
    void update_obstacles(const std::vector<Polygon>& obstacles);
    void draw_polys(const Camera& camera);
    void draw_hulls(const std::vector<HullInstance>& hulls, const Camera& camera, float stroke_px);
    void draw_ellipses(const Camera& camera);
    void draw_segments(const std::vector<SegmentInstance>& segs, const Camera& camera);

    unsigned poly_prog_ = 0, hull_prog_ = 0, ellipse_prog_ = 0, seg_prog_ = 0, sprite_prog_ = 0;
    unsigned trail_vao_ = 0, trail_vbo_ = 0, trail_pose_vbo_ = 0;
    std::vector<float> trail_vertices_;
    std::vector<const ShapeModel*> mesh_shape_;  // shape of each mesh in the current frame
    unsigned poly_vao_ = 0, mesh_vbo_ = 0, pose_vbo_ = 0;
    unsigned obst_vao_ = 0, obst_vbo_ = 0, obst_pose_vbo_ = 0;
    unsigned hull_vao_ = 0, hull_vbo_ = 0;
    unsigned ellipse_vao_ = 0, ellipse_vbo_ = 0;
    unsigned seg_vao_ = 0, seg_vbo_ = 0;

    // Meshes are keyed by shape content (outline, circles, tuples), not by address: the editor
    // re-creates ShapeModels on every edit, and a freed address may be reused by another shape.
    std::unordered_map<std::uint64_t, int> mesh_index_;
    std::unordered_map<const ShapeModel*, int> frame_index_;  // this frame's address -> mesh
    std::vector<MeshRange> meshes_;
    std::vector<float> mesh_vertices_;  // all shapes' triangles, local frame
    bool meshes_dirty_ = false;

    std::vector<Polygon> obstacles_;  // last uploaded obstacles (compared each frame)
    int obstacle_vertex_count_ = 0;
    bool draw_outlines_ = true;

    // Per-frame scratch.
    std::vector<int> agent_mesh_, mesh_count_, mesh_base_;
    std::vector<PoseInstance> poses_;
    std::vector<HullInstance> tuples_, rings_;
    std::vector<EllipseInstance> ellipses_;
    std::vector<SegmentInstance> under_, over_;
};

}  // namespace matrvo::render
