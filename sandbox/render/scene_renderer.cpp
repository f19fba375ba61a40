#include "render/scene_renderer.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "render/shader.hpp"
#include "render/triangulate.hpp"

namespace matrvo::render {
namespace {

void* offset(std::size_t bytes) {
    return reinterpret_cast<void*>(static_cast<std::uintptr_t>(bytes));
}

void instanced_float(GLuint loc, int n, std::size_t stride, std::size_t off) {
    glEnableVertexAttribArray(loc);
    glVertexAttribPointer(loc, n, GL_FLOAT, GL_FALSE, static_cast<GLsizei>(stride), offset(off));
    glVertexAttribDivisor(loc, 1);
}
void instanced_color(GLuint loc, std::size_t stride, std::size_t off) {
    glEnableVertexAttribArray(loc);
    glVertexAttribPointer(loc, 4, GL_UNSIGNED_BYTE, GL_TRUE, static_cast<GLsizei>(stride),
                          offset(off));
    glVertexAttribDivisor(loc, 1);
}

void set_view(GLuint prog, const Camera& cam) {
    const auto v = cam.clip_transform();
    glUniform4f(glGetUniformLocation(prog, "u_view"), v[0], v[1], v[2], v[3]);
}

template <class T>
void stream(GLuint vbo, const std::vector<T>& data) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data(),
                 GL_STREAM_DRAW);
}

Rgba fill_for(const AgentView& a) {
    switch (a.highlight) {
        case Highlight::exact_contact:
            return palette::exact_contact;
        case Highlight::false_positive:
            return palette::false_positive;
        default:
            return a.color;
    }
}

Vec2 to_world(const AgentView& a, double cs, double sn, const Vec2& local) {
    return a.position + rotate(local, cs, sn);
}

}  // namespace

SceneRenderer::SceneRenderer(const std::filesystem::path& dir) {
    poly_prog_ = load_program(dir, "poly");
    hull_prog_ = load_program(dir, "hull");
    ellipse_prog_ = load_program(dir, "ellipse");
    seg_prog_ = load_program(dir, "segment");
    sprite_prog_ = load_program(dir, "sprite");

    // Outlines: per-vertex local position + per-instance pose and colour.
    auto make_poly_vao = [](GLuint& vao, GLuint& vbo, GLuint& pose_vbo) {
        glGenVertexArrays(1, &vao);
        glGenBuffers(1, &vbo);
        glGenBuffers(1, &pose_vbo);
        glBindVertexArray(vao);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), offset(0));
        glBindBuffer(GL_ARRAY_BUFFER, pose_vbo);
        instanced_float(1, 4, sizeof(PoseInstance), offsetof(PoseInstance, x));
        instanced_color(2, sizeof(PoseInstance), offsetof(PoseInstance, color));
    };
    make_poly_vao(poly_vao_, mesh_vbo_, pose_vbo_);
    make_poly_vao(obst_vao_, obst_vbo_, obst_pose_vbo_);
    const PoseInstance identity{0.f, 0.f, 1.f, 0.f, palette::obstacle};
    glBindBuffer(GL_ARRAY_BUFFER, obst_pose_vbo_);
    glBufferData(GL_ARRAY_BUFFER, sizeof(identity), &identity, GL_STATIC_DRAW);
    // Trails are 1-pixel GL_LINES in world coordinates (far fewer primitives than quads).
    make_poly_vao(trail_vao_, trail_vbo_, trail_pose_vbo_);
    const PoseInstance trail{0.f, 0.f, 1.f, 0.f, palette::trail};
    glBindBuffer(GL_ARRAY_BUFFER, trail_pose_vbo_);
    glBufferData(GL_ARRAY_BUFFER, sizeof(trail), &trail, GL_STATIC_DRAW);

    glGenVertexArrays(1, &hull_vao_);
    glGenBuffers(1, &hull_vbo_);
    glBindVertexArray(hull_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, hull_vbo_);
    instanced_float(0, 3, sizeof(HullInstance), offsetof(HullInstance, c1));
    instanced_float(1, 3, sizeof(HullInstance), offsetof(HullInstance, c2));
    instanced_color(2, sizeof(HullInstance), offsetof(HullInstance, fill));
    instanced_color(3, sizeof(HullInstance), offsetof(HullInstance, stroke));

    glGenVertexArrays(1, &ellipse_vao_);
    glGenBuffers(1, &ellipse_vbo_);
    glBindVertexArray(ellipse_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, ellipse_vbo_);
    instanced_float(0, 4, sizeof(EllipseInstance), offsetof(EllipseInstance, x));
    instanced_float(1, 1, sizeof(EllipseInstance), offsetof(EllipseInstance, angle));
    instanced_color(2, sizeof(EllipseInstance), offsetof(EllipseInstance, color));

    glGenVertexArrays(1, &seg_vao_);
    glGenBuffers(1, &seg_vbo_);
    glBindVertexArray(seg_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, seg_vbo_);
    instanced_float(0, 4, sizeof(SegmentInstance), offsetof(SegmentInstance, x0));
    instanced_float(1, 1, sizeof(SegmentInstance), offsetof(SegmentInstance, width));
    instanced_color(2, sizeof(SegmentInstance), offsetof(SegmentInstance, color));
    glBindVertexArray(0);
}

SceneRenderer::~SceneRenderer() {
    release_sprites();
    const GLuint bufs[] = {mesh_vbo_,    pose_vbo_, obst_vbo_,  obst_pose_vbo_, hull_vbo_,
                           ellipse_vbo_, seg_vbo_,  trail_vbo_, trail_pose_vbo_};
    glDeleteBuffers(9, bufs);
    const GLuint vaos[] = {poly_vao_, obst_vao_, hull_vao_, ellipse_vao_, seg_vao_, trail_vao_};
    glDeleteVertexArrays(6, vaos);
    for (GLuint p : {poly_prog_, hull_prog_, ellipse_prog_, seg_prog_, sprite_prog_})
        glDeleteProgram(p);
}

void SceneRenderer::release_sprites() {
    for (MeshRange& m : meshes_) {
        if (m.tex) glDeleteTextures(1, &m.tex);
        if (m.fbo) glDeleteFramebuffers(1, &m.fbo);
        m.tex = m.fbo = 0;
    }
}

void SceneRenderer::invalidate_meshes() {
    release_sprites();
    mesh_index_.clear();
    frame_index_.clear();
    meshes_.clear();
    mesh_vertices_.clear();
    meshes_dirty_ = true;
}

namespace {

// FNV-1a over the bytes of the shape's geometry.
std::uint64_t content_key(const ShapeModel& s) {
    std::uint64_t h = 1469598103934665603ull;
    const auto mix = [&h](const void* p, std::size_t n) {
        const auto* b = static_cast<const unsigned char*>(p);
        for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
    };
    for (const Vec2& v : s.outline) mix(v.data(), 2 * sizeof(double));
    for (const Circle& c : s.ctmat.circles) {
        mix(c.c.data(), 2 * sizeof(double));
        mix(&c.r, sizeof(double));
    }
    for (const TupleIndex& t : s.ctmat.tuples) mix(&t, sizeof(t));
    const std::size_t n = s.outline.size();
    mix(&n, sizeof(n));
    return h;
}

}  // namespace

int SceneRenderer::mesh_for(const ShapeModel* shape) {
    if (const auto f = frame_index_.find(shape); f != frame_index_.end()) return f->second;
    const std::uint64_t key = content_key(*shape);
    if (const auto it = mesh_index_.find(key); it != mesh_index_.end()) {
        frame_index_[shape] = it->second;
        return it->second;
    }
    MeshRange m;
    m.first = static_cast<int>(mesh_vertices_.size() / 2);
    m.outline_size = shape->outline.size();
    if (!shape->outline.empty()) m.v0 = shape->outline.front();
    for (const auto& t : triangulate(shape->outline))
        for (int k : t) {
            mesh_vertices_.push_back(
                static_cast<float>(shape->outline[static_cast<std::size_t>(k)].x()));
            mesh_vertices_.push_back(
                static_cast<float>(shape->outline[static_cast<std::size_t>(k)].y()));
        }
    m.count = static_cast<int>(mesh_vertices_.size() / 2) - m.first;
    meshes_.push_back(m);
    meshes_dirty_ = true;
    const int id = static_cast<int>(meshes_.size()) - 1;
    mesh_index_[key] = id;
    frame_index_[shape] = id;
    return id;
}

void SceneRenderer::upload_meshes() {
    if (!meshes_dirty_) return;
    glBindBuffer(GL_ARRAY_BUFFER, mesh_vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_vertices_.size() * sizeof(float)),
                 mesh_vertices_.data(), GL_STATIC_DRAW);
    meshes_dirty_ = false;
}

void SceneRenderer::update_obstacles(const std::vector<Polygon>& obstacles) {
    if (obstacles == obstacles_) return;
    obstacles_ = obstacles;
    std::vector<float> v;
    for (const Polygon& p : obstacles)
        for (const auto& t : triangulate(p))
            for (int k : t) {
                v.push_back(static_cast<float>(p[static_cast<std::size_t>(k)].x()));
                v.push_back(static_cast<float>(p[static_cast<std::size_t>(k)].y()));
            }
    obstacle_vertex_count_ = static_cast<int>(v.size() / 2);
    glBindBuffer(GL_ARRAY_BUFFER, obst_vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(),
                 GL_STATIC_DRAW);
}

void SceneRenderer::add_segment(const Vec2& a, const Vec2& b, float width, Rgba color) {
    over_.push_back({static_cast<float>(a.x()), static_cast<float>(a.y()),
                     static_cast<float>(b.x()), static_cast<float>(b.y()), width, color});
}

void SceneRenderer::add_grid(const Camera& cam) {
    // Grid spacing: the power of ten (or 5x) that gives lines at least ~40 px apart.
    double step = std::pow(10.0, std::ceil(std::log10(40.0 / cam.px_per_m)));
    if (step * cam.px_per_m > 200.0) step *= 0.5;
    const Vec2 lo = cam.to_world(Vec2(0, cam.height)), hi = cam.to_world(Vec2(cam.width, 0));
    for (double x = std::floor(lo.x() / step) * step; x <= hi.x(); x += step)
        under_.push_back({static_cast<float>(x), static_cast<float>(lo.y()), static_cast<float>(x),
                          static_cast<float>(hi.y()), 1.0f, palette::grid});
    for (double y = std::floor(lo.y() / step) * step; y <= hi.y(); y += step)
        under_.push_back({static_cast<float>(lo.x()), static_cast<float>(y),
                          static_cast<float>(hi.x()), static_cast<float>(y), 1.0f, palette::grid});
}

void SceneRenderer::build_instances(const SceneView& scene, const Camera& cam) {
    const Layers& L = scene.layers;
    const std::size_t n = scene.agents.size();
    under_.clear();
    over_.clear();
    tuples_.clear();
    rings_.clear();
    ellipses_.clear();
    if (L.grid) add_grid(cam);

    trail_vertices_.clear();
    if (L.trails && scene.trail_offsets.size() == n + 1) {
        for (std::size_t k = 0; k < n; ++k)
            for (int i = scene.trail_offsets[k] + 1; i < scene.trail_offsets[k + 1]; ++i) {
                const Vec2& a = scene.trail_points[static_cast<std::size_t>(i - 1)];
                const Vec2& b = scene.trail_points[static_cast<std::size_t>(i)];
                for (const Vec2* p : {&a, &b}) {
                    trail_vertices_.push_back(static_cast<float>(p->x()));
                    trail_vertices_.push_back(static_cast<float>(p->y()));
                }
            }
    }

    // Group agents by mesh (counting sort) so that each shape is one instanced draw.
    frame_index_.clear();
    agent_mesh_.resize(n);
    for (std::size_t k = 0; k < n; ++k)
        agent_mesh_[k] = scene.agents[k].shape ? mesh_for(scene.agents[k].shape) : -1;
    mesh_shape_.assign(meshes_.size(), nullptr);
    for (std::size_t k = 0; k < n; ++k)
        if (agent_mesh_[k] >= 0)
            mesh_shape_[static_cast<std::size_t>(agent_mesh_[k])] = scene.agents[k].shape;
    mesh_count_.assign(meshes_.size(), 0);
    for (int m : agent_mesh_)
        if (m >= 0) ++mesh_count_[static_cast<std::size_t>(m)];
    mesh_base_.assign(meshes_.size() + 1, 0);
    for (std::size_t m = 0; m < meshes_.size(); ++m)
        mesh_base_[m + 1] = mesh_base_[m] + mesh_count_[m];
    poses_.resize(static_cast<std::size_t>(mesh_base_.back()));
    mesh_count_.assign(meshes_.size(), 0);

    const float dot_r = static_cast<float>(2.5 / cam.px_per_m);
    for (std::size_t k = 0; k < n; ++k) {
        const AgentView& a = scene.agents[k];
        if (!a.shape) continue;
        const double cs = std::cos(a.heading), sn = std::sin(a.heading);
        const auto m = static_cast<std::size_t>(agent_mesh_[k]);
        poses_[static_cast<std::size_t>(mesh_base_[m] + mesh_count_[m]++)] = {
            static_cast<float>(a.position.x()), static_cast<float>(a.position.y()),
            static_cast<float>(cs), static_cast<float>(sn), fill_for(a)};

        if (L.discs) {
            const Vec2 w = to_world(a, cs, sn, a.shape->disc.c);
            const float p[3] = {static_cast<float>(w.x()), static_cast<float>(w.y()),
                                static_cast<float>(a.shape->disc.r)};
            rings_.push_back({{p[0], p[1], p[2]}, {p[0], p[1], p[2]}, 0u, palette::disc});
        }
        if (L.ellipses) {
            const Ellipse& e = a.shape->ellipse;
            const Vec2 w = to_world(a, cs, sn, e.c);
            ellipses_.push_back({static_cast<float>(w.x()), static_cast<float>(w.y()),
                                 static_cast<float>(e.a), static_cast<float>(e.b),
                                 static_cast<float>(e.angle + a.heading), palette::ellipse});
        }
        if (L.velocities && a.velocity.squaredNorm() > 1e-12)
            add_segment(a.position, a.position + a.velocity, 1.5f, palette::velocity);
        if (L.goals && a.has_goal) {
            const float g[3] = {static_cast<float>(a.goal.x()), static_cast<float>(a.goal.y()),
                                dot_r};
            rings_.push_back({{g[0], g[1], g[2]}, {g[0], g[1], g[2]}, palette::goal, 0u});
        }
        if (a.selected) {
            const Polygon& o = a.shape->outline;
            for (std::size_t i = 0; i < o.size(); ++i)
                add_segment(to_world(a, cs, sn, o[i]), to_world(a, cs, sn, o[(i + 1) % o.size()]),
                            2.5f, palette::selection);
            if (a.has_goal) add_segment(a.position, a.goal, 1.0f, palette::selection);
        }
    }
}

void SceneRenderer::draw_polys(const Camera& cam) {
    glUseProgram(poly_prog_);
    set_view(poly_prog_, cam);
    if (obstacle_vertex_count_ > 0) {
        glBindVertexArray(obst_vao_);
        glDrawArraysInstanced(GL_TRIANGLES, 0, obstacle_vertex_count_, 1);
    }
    if (!trail_vertices_.empty()) {
        glBindVertexArray(trail_vao_);
        stream(trail_vbo_, trail_vertices_);
        glDrawArraysInstanced(GL_LINES, 0, static_cast<GLsizei>(trail_vertices_.size() / 2), 1);
    }
}

void SceneRenderer::update_sprite(MeshRange& m, const ShapeModel& shape, double px_per_m) {
    // Extent: outline and circles, plus a margin for the strokes.
    Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
    for (const Vec2& v : shape.outline) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    for (const Circle& c : shape.ctmat.circles) {
        lo = lo.cwiseMin(c.c - Vec2(c.r, c.r));
        hi = hi.cwiseMax(c.c + Vec2(c.r, c.r));
    }
    if (lo.x() > hi.x()) return;
    const Vec2 ext = (hi - lo).cwiseMax(Vec2(1e-3, 1e-3));
    // One texel per screen pixel, within 16..1024 texels on the long side.
    const double want = std::clamp(px_per_m, 16.0 / ext.maxCoeff(), 1024.0 / ext.maxCoeff());
    if (m.tex && want < 1.4 * m.texel_per_m && want > m.texel_per_m / 1.4) return;
    const double margin = 3.0 / want;
    lo -= Vec2(margin, margin);
    hi += Vec2(margin, margin);
    m.tw = std::max(4, static_cast<int>(std::ceil((hi.x() - lo.x()) * want)));
    m.th = std::max(4, static_cast<int>(std::ceil((hi.y() - lo.y()) * want)));
    hi = lo + Vec2(m.tw, m.th) / want;  // whole texels
    m.lo = lo;
    m.hi = hi;
    m.texel_per_m = want;

    if (!m.tex) {
        glGenTextures(1, &m.tex);
        glGenFramebuffers(1, &m.fbo);
    }
    glBindTexture(GL_TEXTURE_2D, m.tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, m.tw, m.th, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindFramebuffer(GL_FRAMEBUFFER, m.fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m.tex, 0);
    glViewport(0, 0, m.tw, m.th);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);

    Camera sc;
    sc.centre = 0.5 * (lo + hi);
    sc.px_per_m = want;
    sc.width = m.tw;
    sc.height = m.th;
    const Rgba white = rgba(255, 255, 255);
    // Coverage of each layer goes to its own channel; "over" blending of white accumulates the
    // union of overlapping pieces in that channel.
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);
    const PoseInstance identity{0.f, 0.f, 1.f, 0.f, white};
    glUseProgram(poly_prog_);
    set_view(poly_prog_, sc);
    glBindVertexArray(poly_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, pose_vbo_);
    glBufferData(GL_ARRAY_BUFFER, sizeof(identity), &identity, GL_STREAM_DRAW);
    glDrawArraysInstanced(GL_TRIANGLES, m.first, m.count, 1);

    std::vector<HullInstance> fill, stroke, dots;
    std::vector<SegmentInstance> axis;
    const auto& cs = shape.ctmat.circles;
    for (const TupleIndex& t : shape.ctmat.tuples) {
        if (t.i < 0 || t.j < 0 || static_cast<std::size_t>(std::max(t.i, t.j)) >= cs.size())
            continue;
        const Circle& a = cs[static_cast<std::size_t>(t.i)];
        const Circle& b = cs[static_cast<std::size_t>(t.j)];
        const HullInstance h{
            {static_cast<float>(a.c.x()), static_cast<float>(a.c.y()), static_cast<float>(a.r)},
            {static_cast<float>(b.c.x()), static_cast<float>(b.c.y()), static_cast<float>(b.r)},
            white,
            0u};
        fill.push_back(h);
        stroke.push_back({{h.c1[0], h.c1[1], h.c1[2]}, {h.c2[0], h.c2[1], h.c2[2]}, 0u, white});
        if (t.i != t.j) axis.push_back({h.c1[0], h.c1[1], h.c2[0], h.c2[1], 1.5f, white});
    }
    const float dot = static_cast<float>(1.8 / want);
    for (const Circle& c : cs) {
        const float x = static_cast<float>(c.c.x()), y = static_cast<float>(c.c.y());
        dots.push_back({{x, y, dot}, {x, y, dot}, white, 0u});
    }
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
    draw_hulls(fill, sc, 0.0f);
    glColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_FALSE);
    draw_hulls(stroke, sc, 1.2f);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    draw_segments(axis, sc);
    draw_hulls(dots, sc, 0.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glBindTexture(GL_TEXTURE_2D, m.tex);
    glGenerateMipmap(GL_TEXTURE_2D);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void SceneRenderer::draw_sprites(const Layers& L, const Camera& cam) {
    if (poses_.empty()) return;
    glUseProgram(sprite_prog_);
    set_view(sprite_prog_, cam);
    glUniform1i(glGetUniformLocation(sprite_prog_, "u_texture"), 0);
    glUniform4f(glGetUniformLocation(sprite_prog_, "u_layers"), L.outlines ? 1.f : 0.f,
                L.tuples ? 1.f : 0.f, L.tuples ? 1.f : 0.f, L.medial_axis ? 1.f : 0.f);
    const auto set_color = [&](const char* name, Rgba c) {
        glUniform4f(glGetUniformLocation(sprite_prog_, name), (c & 0xff) / 255.f,
                    (c >> 8 & 0xff) / 255.f, (c >> 16 & 0xff) / 255.f, (c >> 24 & 0xff) / 255.f);
    };
    set_color("u_tuple_fill", palette::tuple_fill);
    set_color("u_tuple_stroke", palette::tuple_stroke);
    set_color("u_medial", palette::medial_axis);
    const GLint box = glGetUniformLocation(sprite_prog_, "u_box");
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(poly_vao_);
    stream(pose_vbo_, poses_);
    for (std::size_t m = 0; m < meshes_.size(); ++m) {
        const int count = mesh_base_[m + 1] - mesh_base_[m];
        const MeshRange& r = meshes_[m];
        if (count == 0 || !r.tex) continue;
        glUniform4f(box, static_cast<float>(r.lo.x()), static_cast<float>(r.lo.y()),
                    static_cast<float>(r.hi.x()), static_cast<float>(r.hi.y()));
        glBindTexture(GL_TEXTURE_2D, r.tex);
        glDrawArraysInstancedBaseInstance(GL_TRIANGLES, 0, 6, count,
                                          static_cast<GLuint>(mesh_base_[m]));
    }
}

void SceneRenderer::draw_hulls(const std::vector<HullInstance>& hulls, const Camera& cam,
                               float stroke_px) {
    if (hulls.empty()) return;
    glUseProgram(hull_prog_);
    set_view(hull_prog_, cam);
    glUniform1f(glGetUniformLocation(hull_prog_, "u_px_per_m"), static_cast<float>(cam.px_per_m));
    glUniform1f(glGetUniformLocation(hull_prog_, "u_stroke_px"), stroke_px);
    glBindVertexArray(hull_vao_);
    stream(hull_vbo_, hulls);
    glDrawArraysInstanced(GL_TRIANGLES, 0, 6, static_cast<GLsizei>(hulls.size()));
}

void SceneRenderer::draw_ellipses(const Camera& cam) {
    if (ellipses_.empty()) return;
    glUseProgram(ellipse_prog_);
    set_view(ellipse_prog_, cam);
    glUniform1f(glGetUniformLocation(ellipse_prog_, "u_px_per_m"),
                static_cast<float>(cam.px_per_m));
    glUniform1f(glGetUniformLocation(ellipse_prog_, "u_stroke_px"), 1.5f);
    glBindVertexArray(ellipse_vao_);
    stream(ellipse_vbo_, ellipses_);
    glDrawArraysInstanced(GL_TRIANGLES, 0, 6, static_cast<GLsizei>(ellipses_.size()));
}

void SceneRenderer::draw_segments(const std::vector<SegmentInstance>& segs, const Camera& cam) {
    if (segs.empty()) return;
    glUseProgram(seg_prog_);
    set_view(seg_prog_, cam);
    glUniform2f(glGetUniformLocation(seg_prog_, "u_viewport"), static_cast<float>(cam.width),
                static_cast<float>(cam.height));
    glBindVertexArray(seg_vao_);
    stream(seg_vbo_, segs);
    glDrawArraysInstanced(GL_TRIANGLES, 0, 6, static_cast<GLsizei>(segs.size()));
}

void SceneRenderer::render(const SceneView& scene, const Camera& cam) {
    glViewport(0, 0, cam.width, cam.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    const Rgba bg = scene.background;
    glClearColor((bg & 0xff) / 255.f, (bg >> 8 & 0xff) / 255.f, (bg >> 16 & 0xff) / 255.f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT);

    draw_outlines_ = scene.layers.outlines;
    update_obstacles(scene.obstacles);
    build_instances(scene, cam);
    upload_meshes();
    for (std::size_t m = 0; m < meshes_.size(); ++m)
        if (mesh_shape_[m] && mesh_base_[m + 1] > mesh_base_[m])
            update_sprite(meshes_[m], *mesh_shape_[m], cam.px_per_m);
    glViewport(0, 0, cam.width, cam.height);
    draw_segments(under_, cam);
    draw_polys(cam);
    draw_sprites(scene.layers, cam);
    draw_hulls(rings_, cam, 1.5f);
    draw_ellipses(cam);
    draw_segments(over_, cam);
    glBindVertexArray(0);
}

}  // namespace matrvo::render
