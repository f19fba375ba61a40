// `--video OUT.mp4` of `sandbox run` and of a scripted `sandbox edit`, through the built sandbox:
// ffprobe decodes the file with the frame count, size and duration worked out from the options;
// a bad target or a failing encoder is exit 2 naming --video, leaves no temporary and leaves an
// existing file as it was.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "frontend/x_server.hpp"
#include "sandbox/shell_command.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kBicycles = fs::path(MATRVO_ASSETS_DIR) / "scenarios" / "antipodal_bicycle.json";

std::string quoted(const fs::path& p) {
    return "\"" + p.string() + "\"";
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

struct Result {
    int code = -1;
    std::string out, err;
};

// The sandbox with `args`; `env` is prepended to the command line (VAR=value ...).
Result sandbox(const std::string& args, const std::string& env = {}) {
    const fs::path err = fs::path(MATRVO_TEST_TMP) / "stderr.txt";
    const auto o = matrvo::test::run_shell(env + " \"" + std::string(MATRVO_SANDBOX_EXE) + "\" " +
                                           args + " 2>" + quoted(err));
    return Result{o.code, o.out, slurp(err)};
}

struct Probe {
    bool ok = false;
    int frames = 0, width = 0, height = 0;
    double duration = 0.0;
};

// ffprobe decoding every frame (-count_frames), not the container's claim alone.
Probe probe(const fs::path& video) {
    const auto o = matrvo::test::run_shell(
        "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
        "stream=nb_read_frames,width,height -show_entries format=duration -of json " +
        quoted(video) + " 2>/dev/null");
    Probe p;
    if (o.code != 0) return p;
    const auto j = nlohmann::json::parse(o.out);
    const auto& s = j.at("streams").at(0);
    p.frames = std::stoi(s.at("nb_read_frames").get<std::string>());
    p.width = s.at("width").get<int>();
    p.height = s.at("height").get<int>();
    p.duration = std::stod(j.at("format").at("duration").get<std::string>());
    p.ok = true;
    return p;
}

bool has_temporaries(const fs::path& dir) {
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
    return false;
}

// 25 ticks, one frame every 2: frames before ticks 0, 2, ..., 24, i.e. ceil(25 / 2) = 13; at
// 5 fps they last 13 / 5 = 2.6 s.
TEST(Video, RunVideoHasTheFramesSizeAndDurationOfItsOptions) {
    MATRVO_REQUIRE_PROGRAMS("ffmpeg", "ffprobe");
    const fs::path dir = MATRVO_TEST_TMP, video = dir / "run.mp4";
    const Result r = sandbox("run " + quoted(kBicycles) + " --steps 25 --every 2 --fps 5 " +
                             "--size 320x240 --video " + quoted(video));
    ASSERT_EQ(r.code, 0) << r.err;
    const Probe p = probe(video);
    ASSERT_TRUE(p.ok);
    EXPECT_EQ(p.frames, 13);
    EXPECT_EQ(p.width, 320);
    EXPECT_EQ(p.height, 240);
    EXPECT_NEAR(p.duration, 13 / 5.0, 1 / 5.0);
    EXPECT_FALSE(has_temporaries(dir));
}

// The session renders its first frame, then waits 20: 21 frames, of which every third is kept
// (0, 3, ..., 18, i.e. 7), lasting 7 / 30 s at the default 30 fps.
TEST(Video, ScriptedEditorVideoKeepsEveryKthFrame) {
    MATRVO_REQUIRE_PROGRAMS("ffmpeg", "ffprobe");
    const fs::path dir = MATRVO_TEST_TMP, video = dir / "edit.mkv";
    std::ofstream(dir / "wait.json") << R"({"events": [{"type": "wait", "frames": 20}]})";
    const Result r = sandbox("edit " + quoted(kBicycles) + " --headless --script " +
                             quoted(dir / "wait.json") + " --out " + quoted(dir / "out") +
                             " --size 256x160 --every 3 --video " + quoted(video));
    ASSERT_EQ(r.code, 0) << r.err;
    const Probe p = probe(video);
    ASSERT_TRUE(p.ok);
    EXPECT_EQ(p.frames, 7);
    EXPECT_EQ(p.width, 256);
    EXPECT_EQ(p.height, 160);
    EXPECT_NEAR(p.duration, 7 / 30.0, 1 / 30.0);
}

TEST(Video, ABadTargetIsExitTwoNamingVideoAndLeavesNothing) {
    MATRVO_REQUIRE_PROGRAMS("ffmpeg");
    const fs::path dir = MATRVO_TEST_TMP;
    fs::create_directories(dir / "a_directory.mp4");
    fs::remove(dir / "scenario.mp4");
    fs::create_symlink(kBicycles, dir / "scenario.mp4");  // the input under a video's name
    const std::string before = slurp(kBicycles);
    for (const fs::path& target : {dir / "missing" / "v.mp4", dir / "v.avi", dir / "v",
                                   dir / "a_directory.mp4", dir / "scenario.mp4"}) {
        const Result r = sandbox("run " + quoted(kBicycles) + " --steps 3 --size 64x64 --video " +
                                 quoted(target));
        EXPECT_EQ(r.code, 2) << target;
        EXPECT_NE(r.err.find("--video"), std::string::npos) << r.err;
    }
    const Result odd = sandbox("run " + quoted(kBicycles) + " --steps 3 --size 65x64 --video " +
                               quoted(dir / "odd.mp4"));
    EXPECT_EQ(odd.code, 2);
    EXPECT_NE(odd.err.find("--size"), std::string::npos) << odd.err;
    const Result no_script = sandbox("edit " + quoted(kBicycles) + " --headless --out " +
                                     quoted(dir / "out") + " --video " + quoted(dir / "e.mp4"));
    EXPECT_EQ(no_script.code, 2);
    EXPECT_NE(no_script.err.find("--video"), std::string::npos) << no_script.err;
    EXPECT_FALSE(fs::exists(dir / "missing"));
    EXPECT_FALSE(fs::exists(dir / "v.avi"));
    EXPECT_FALSE(fs::exists(dir / "odd.mp4"));
    EXPECT_FALSE(fs::exists(dir / "e.mp4"));
    EXPECT_TRUE(fs::is_directory(dir / "a_directory.mp4"));
    EXPECT_EQ(slurp(kBicycles), before);
    EXPECT_FALSE(has_temporaries(dir));
}

// An encoder that fails (a stand-in `ffmpeg` first on PATH that complains and exits 1): exit 2
// with its message, the old video byte for byte, no temporary. Then the real encoder replaces it.
TEST(Video, AFailingEncoderLeavesTheOldFile) {
    MATRVO_REQUIRE_PROGRAMS("ffmpeg", "ffprobe");
    const fs::path dir = MATRVO_TEST_TMP, bin = dir / "bin", video = dir / "old.mp4";
    fs::create_directories(bin);
    std::ofstream(bin / "ffmpeg") << "#!/bin/sh\necho 'encoder out of order' >&2\nexit 1\n";
    fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
    std::ofstream(video) << "the old video";
    const std::string args =
        "run " + quoted(kBicycles) + " --steps 4 --size 64x64 --video " + quoted(video);
    const Result bad = sandbox(args, "PATH=" + quoted(bin) + ":\"$PATH\"");
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("--video"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("encoder out of order"), std::string::npos) << bad.err;
    EXPECT_EQ(slurp(video), "the old video");
    EXPECT_FALSE(has_temporaries(dir));

    const Result good = sandbox(args);
    ASSERT_EQ(good.code, 0) << good.err;
    EXPECT_EQ(probe(video).frames, 4);
    EXPECT_FALSE(has_temporaries(dir));
}

}  // namespace
