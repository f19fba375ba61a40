#include "render/frame_writer.hpp"

#include <cstdio>

#include "geometry/atomic_file.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/simulation.hpp"
#include "render/gl_context.hpp"
#include "render/png_writer.hpp"
#include "render/scene_renderer.hpp"
#include "render/shader.hpp"

namespace matrvo::render {

FrameWriter::FrameWriter(const std::filesystem::path& dir, int every, int width, int height,
                         std::filesystem::path protect)
    : dir_(dir), protect_(std::move(protect)), every_(every) {
    if (every < 1) throw InputError("", "--every", "must be >= 1");
    if (width < 16 || height < 16 || width > 8192 || height > 8192)
        throw InputError("", "--size", "width and height must be within 16..8192");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!std::filesystem::is_directory(dir))
        throw InputError(dir.string(), "--frames", "cannot create the frame directory");
    gl_ = std::make_unique<GlContext>(width, height);
    renderer_ = std::make_unique<SceneRenderer>(default_shader_dir());
    camera_.width = width;
    camera_.height = height;
}

FrameWriter::~FrameWriter() {
    if (gl_) gl_->make_current();
    renderer_.reset();
}

std::filesystem::path FrameWriter::write(int step, const SceneView& view) {
    gl_->make_current();
    if (!fitted_) {
        fit_camera(view, camera_);
        fitted_ = true;
    }
    renderer_->render(view, camera_);
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%06d.png", step);
    const std::filesystem::path file = dir_ / name;
    refuse_overwriting(file, protect_, "--frames");
    write_png(file, gl_->read_rgba(), camera_.width, camera_.height, "--frames");
    ++written_;
    return file;
}

void fit_camera(const SceneView& view, Camera& camera) {
    Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
    auto grow = [&](const Vec2& p, double r) {
        lo = lo.cwiseMin(p - Vec2(r, r));
        hi = hi.cwiseMax(p + Vec2(r, r));
    };
    for (const AgentView& a : view.agents) {
        const double r = a.shape ? a.shape->reach() : 1.0;
        grow(a.position, r);
        if (a.has_goal) grow(a.goal, r);
    }
    for (const Polygon& o : view.obstacles)
        for (const Vec2& v : o) grow(v, 0.0);
    if (lo.x() > hi.x()) {
        lo = Vec2(-10, -10);
        hi = Vec2(10, 10);
    }
    camera.fit(lo, hi);
}

void view_from_simulation(const Simulation& sim, SceneView& out) {
    out.agents.clear();
    out.trail_points.clear();
    out.trail_offsets.clear();
    out.obstacles.clear();
    for (const AgentId id : sim.agents()) {
        AgentView a;
        a.shape = &sim.shape(id);
        a.position = sim.position(id);
        a.heading = sim.heading(id);
        a.velocity = sim.velocity(id);
        const auto g = sim.goal(id);
        a.has_goal = g.has_value();
        a.goal = g.value_or(Vec2::Zero());
        out.agents.push_back(a);
    }
}

}  // namespace matrvo::render
