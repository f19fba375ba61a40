// Renderer tests: pixels of a known scene, shader loading and its errors, triangulation, camera.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "render/camera.hpp"
#include "render/gl_context.hpp"
#include "render/scene_renderer.hpp"
#include "render/shader.hpp"
#include "render/triangulate.hpp"

namespace matrvo::render {
namespace {

constexpr int W = 320, H = 200;

Rgba pixel(const std::vector<std::uint8_t>& img, int x, int y) {
    const std::size_t i = (static_cast<std::size_t>(y) * W + x) * 4;
    return rgba(img[i], img[i + 1], img[i + 2], img[i + 3]);
}

ShapeModel square_shape(double half) {
    ShapeModel s;
    s.name = "square";
    s.outline = {Vec2(-half, -half), Vec2(half, -half), Vec2(half, half), Vec2(-half, half)};
    s.ctmat.circles = {Circle{Vec2::Zero(), half * std::sqrt(2.0)}};
    s.ctmat.tuples = {TupleIndex{0, 0}};
    s.disc = s.ctmat.circles[0];
    return s;
}

// A non-convex L: the notch [0,2]x[0,2] of the [-2,2]^2 square is missing.
ShapeModel l_shape() {
    ShapeModel s;
    s.name = "L";
    s.outline = {Vec2(-2, -2), Vec2(2, -2), Vec2(2, 0), Vec2(0, 0), Vec2(0, 2), Vec2(-2, 2)};
    return s;
}

Layers only_outlines() {
    Layers L;
    L.tuples = L.medial_axis = L.goals = L.velocities = L.trails = L.grid = false;
    return L;
}

Camera test_camera() {
    Camera c;
    c.width = W;
    c.height = H;
    c.px_per_m = 10.0;  // the view spans 32 x 20 m around the origin
    return c;
}

TEST(Render, AgentPixelsWhereAgentsAreAndBackgroundElsewhere) {
    GlContext gl(W, H);
    SceneRenderer r(default_shader_dir());
    const ShapeModel sq = square_shape(1.0), ell = l_shape();
    SceneView scene;
    scene.layers = only_outlines();
    const Rgba red = rgba(200, 30, 30), blue = rgba(30, 60, 220);
    AgentView a;
    a.shape = &sq;
    a.position = Vec2(-8, 3);
    a.color = red;
    a.heading = 0.3;
    AgentView b;
    b.shape = &ell;
    b.position = Vec2(6, -2);
    b.color = blue;
    scene.agents = {a, b};
    const Camera cam = test_camera();
    r.render(scene, cam);
    const auto& img = gl.read_rgba();

    // Every pixel centre is classified against the exact outlines on the CPU; pixels more than
    // 1.5 px inside must carry the agent's colour, pixels more than 1.5 px outside the background.
    int inside_checked = 0, outside_checked = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const Vec2 w = cam.to_world(Vec2(x + 0.5, y + 0.5));
            const Vec2 la = rotate(w - a.position, std::cos(a.heading), -std::sin(a.heading));
            const double da = std::max(std::abs(la.x()), std::abs(la.y())) - 1.0;  // square
            const Vec2 lb = w - b.position;
            const double box = std::max(std::abs(lb.x()), std::abs(lb.y())) - 2.0;
            const double notch =
                -std::max(std::max(-lb.x(), lb.x() - 2.0), std::max(-lb.y(), lb.y() - 2.0));
            const double db = std::max(box, notch);  // inside the box and outside the notch
            const Rgba p = pixel(img, x, y);
            const double margin = 0.15;  // 1.5 px
            if (da < -margin) {
                EXPECT_EQ(p, red) << x << "," << y;
                ++inside_checked;
            } else if (db < -margin) {
                EXPECT_EQ(p, blue) << x << "," << y;
                ++inside_checked;
            } else if (da > margin && db > margin) {
                EXPECT_EQ(p, scene.background) << x << "," << y;
                ++outside_checked;
            }
        }
    EXPECT_GT(inside_checked, 300);  // 4 m^2 + 12 m^2 at 100 px/m^2, minus the margins
    EXPECT_GT(outside_checked, W * H / 2);
}

// CPU reference: the signed distance to a convex set K is max over unit directions d of
// (p.d - h_K(d)), with h_K the support function; for the hull of two circles h_K(d) is the larger
// of c_a.d + r_a and c_b.d + r_b. Sampled over 1440 directions.
double hull_distance_brute(const Vec2& p, const Circle& a, const Circle& b) {
    double sd = -1e9;
    for (int k = 0; k < 1440; ++k) {
        const double t = k * std::numbers::pi / 720.0;
        const Vec2 d(std::cos(t), std::sin(t));
        const double h = std::max(a.c.dot(d) + a.r, b.c.dot(d) + b.r);
        sd = std::max(sd, p.dot(d) - h);
    }
    return sd;
}

TEST(Render, TupleSignedDistanceShaderMatchesBruteForceHull) {
    GlContext gl(W, H);
    SceneRenderer r(default_shader_dir());
    ShapeModel s;
    s.outline = {Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1)};  // not drawn
    s.ctmat.circles = {Circle{Vec2(-4, 0), 3.0}, Circle{Vec2(5, 1), 1.2}};
    s.ctmat.tuples = {TupleIndex{0, 1}};
    SceneView scene;
    scene.layers = only_outlines();
    scene.layers.outlines = false;
    scene.layers.tuples = true;
    AgentView a;
    a.shape = &s;
    a.position = Vec2(1, -1);
    a.heading = 0.4;
    scene.agents = {a};
    const Camera cam = test_camera();
    r.render(scene, cam);
    const auto& img = gl.read_rgba();
    const double cs = std::cos(a.heading), sn = std::sin(a.heading);
    const Circle c1{a.position + rotate(s.ctmat.circles[0].c, cs, sn), 3.0};
    const Circle c2{a.position + rotate(s.ctmat.circles[1].c, cs, sn), 1.2};
    int in = 0, out = 0;
    for (int y = 0; y < H; y += 2)
        for (int x = 0; x < W; x += 2) {
            const Vec2 w = cam.to_world(Vec2(x + 0.5, y + 0.5));
            const double d = hull_distance_brute(w, c1, c2) * cam.px_per_m;
            const Rgba p = pixel(img, x, y);
            if (d < -2.0) {
                EXPECT_NE(p, scene.background) << x << "," << y;
                ++in;
            } else if (d > 2.5) {
                EXPECT_EQ(p, scene.background) << x << "," << y;
                ++out;
            }
        }
    EXPECT_GT(in, 500);
    EXPECT_GT(out, 3000);
}

TEST(Shaders, AllShippedProgramsCompileAndLink) {
    GlContext gl(16, 16);
    for (const char* name : {"poly", "hull", "ellipse", "segment", "imgui"}) {
        unsigned prog = 0;
        EXPECT_NO_THROW(prog = load_program(default_shader_dir(), name)) << name;
        EXPECT_NE(prog, 0u) << name;
    }
}

TEST(Shaders, MissingFileIsAnErrorNamingTheFile) {
    GlContext gl(16, 16);
    const std::filesystem::path dir = std::filesystem::path(MATRVO_TEST_TMP) / "no_such_dir";
    try {
        load_program(dir, "poly");
        FAIL() << "expected ShaderError";
    } catch (const ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find((dir / "poly.vert").string()), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
    }
}

TEST(Shaders, CompileFailureNamesTheFileAndCarriesTheLog) {
    GlContext gl(16, 16);
    const std::filesystem::path dir = std::filesystem::path(MATRVO_TEST_TMP) / "bad_shader";
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(default_shader_dir() / "poly.vert", dir / "broken.vert",
                               std::filesystem::copy_options::overwrite_existing);
    std::ofstream(dir / "broken.frag")
        << "#version 450 core\nout vec4 o;\nvoid main() { o = nope; }\n";
    try {
        load_program(dir, "broken");
        FAIL() << "expected ShaderError";
    } catch (const ShaderError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find((dir / "broken.frag").string()), std::string::npos) << msg;
        EXPECT_NE(msg.find("compile failed"), std::string::npos) << msg;
        EXPECT_NE(msg.find("nope"), std::string::npos) << msg;  // the driver's log is included
    }
}

double area(const Polygon& p) {
    double a = 0;
    for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
    return 0.5 * a;
}

TEST(Triangulate, RandomStarPolygonsAreCoveredExactlyOnce) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> rad(0.3, 2.0);
    for (int trial = 0; trial < 300; ++trial) {
        const int n = 3 + trial % 40;
        Polygon p;
        for (int k = 0; k < n; ++k) {
            const double t = 2 * std::numbers::pi * k / n;
            p.push_back(rad(rng) * Vec2(std::cos(t), std::sin(t)));
        }
        if (trial % 2) std::reverse(p.begin(), p.end());  // both orientations
        const auto tris = triangulate(p);
        ASSERT_EQ(tris.size(), static_cast<std::size_t>(n - 2)) << trial;
        double sum = 0;
        for (const auto& t : tris) {
            const double a = 0.5 * cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
            EXPECT_GT(a, 0.0) << trial;  // every triangle counter-clockwise, none degenerate
            sum += a;
        }
        // Non-overlapping CCW triangles whose areas add up to the polygon's area: an exact cover.
        EXPECT_NEAR(sum, std::abs(area(p)), 1e-9 * std::abs(area(p))) << trial;
    }
}

TEST(Camera, ScreenWorldRoundTripAndZoomAnchor) {
    Camera c;
    c.centre = Vec2(3, -2);
    c.px_per_m = 17;
    const Vec2 w(1.25, 7.5);
    EXPECT_NEAR((c.to_world(c.to_screen(w)) - w).norm(), 0.0, 1e-12);
    EXPECT_NEAR(c.to_screen(c.centre).x(), c.width / 2.0, 1e-12);
    const Vec2 anchor(100, 600);
    const Vec2 before = c.to_world(anchor);
    c.zoom_at(anchor, 1.7);
    EXPECT_NEAR((c.to_world(anchor) - before).norm(), 0.0, 1e-9);
    EXPECT_LT(c.to_screen(Vec2(3, 10)).y(), c.to_screen(Vec2(3, 0)).y());  // y up in the world
}

}  // namespace
}  // namespace matrvo::render
