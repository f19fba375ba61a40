// run --frames: the frame writer produces decodable PNGs with the agent where it is.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <cmath>
#include <filesystem>

#include "matrvo/input_error.hpp"
#include "render/frame_writer.hpp"

namespace matrvo::render {
namespace {

TEST(FrameWriter, WritesDueFramesWithTheAgentAtItsPlace) {
    const auto dir = std::filesystem::path(MATRVO_TEST_TMP) / "frames";
    std::filesystem::remove_all(dir);
    FrameWriter fw(dir, 5, 200, 100);
    ShapeModel sq;
    sq.outline = {Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1)};
    SceneView v;
    v.layers.grid = v.layers.goals = v.layers.velocities = false;
    AgentView a;
    a.shape = &sq;
    a.position = Vec2(-5, 0);
    a.goal = Vec2(5, 0);
    a.color = rgba(250, 20, 20);
    v.agents = {a};
    int written = 0;
    for (int step = 0; step <= 10; ++step)
        if (fw.due(step)) {
            v.agents[0].position = Vec2(-5 + step, 0);
            fw.write(step, v);
            ++written;
        }
    EXPECT_EQ(written, 3);  // steps 0, 5, 10
    EXPECT_EQ(fw.written(), 3);
    int w = 0, h = 0, n = 0;
    const auto file = dir / "frame_000010.png";
    unsigned char* px = stbi_load(file.string().c_str(), &w, &h, &n, 4);
    ASSERT_NE(px, nullptr) << file;
    EXPECT_EQ(w, 200);
    EXPECT_EQ(h, 100);
    // At step 10 the agent is at (5, 0); the camera was fitted on the first frame (agent at -5,
    // goal at 5), so (5, 0) maps through that same camera.
    const Vec2 s = fw.camera().to_screen(Vec2(5, 0));
    const auto at = [&](const Vec2& p) {
        return px + (static_cast<std::size_t>(p.y()) * w + static_cast<std::size_t>(p.x())) * 4;
    };
    EXPECT_EQ(at(s)[0], 250);
    EXPECT_EQ(at(s)[1], 20);
    const Vec2 away = fw.camera().to_screen(Vec2(-5, 0));  // where it was: now background
    EXPECT_EQ(at(away)[0], SceneView{}.background & 0xff);
    stbi_image_free(px);
    EXPECT_THROW(FrameWriter(dir, 0, 200, 100), InputError);
}

}  // namespace
}  // namespace matrvo::render
