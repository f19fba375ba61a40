#pragma once
// Videos of a headless run (`sandbox run ... --video OUT.mp4 [--fps F] [--every K] [--size WxH]`)
// and of a scripted editor session (`sandbox edit ... --script S --video OUT.mp4`).
//
// The frames are encoded by the `ffmpeg` program, fed raw RGBA frames through a pipe, rather than
// by linking libavcodec: no ABI coupling to the libav* libraries (whose API changes between
// releases), the encoder is configured by the same command line users know, and a crash of the
// encoder is a failed child process, not a crashed sandbox. ffmpeg writes a uniquely named
// temporary beside the target (AtomicFile's), which is renamed over the target only when ffmpeg
// has exited successfully; on any failure (ffmpeg exits non-zero or dies, a write to the pipe
// fails, SIGINT/SIGTERM) the temporary is removed and the old file is left as it was.
//
//     render::VideoWriter video(file, every, fps, width, height, protect);
//     for (int tick = 0; ...; ++tick) {
//         if (video.due(tick)) { ... fill view ...; video.write(view); }
//         ... advance the world ...
//     }
//     video.finish();  // throws InputError with the tail of ffmpeg's messages on failure
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "geometry/atomic_file.hpp"
#include "render/camera.hpp"
#include "render/scene_view.hpp"

namespace matrvo::render {

class GlContext;
class SceneRenderer;

// Containers by the target's extension (the temporary has none, so ffmpeg is told): .mp4 and
// .mkv. Throws InputError(file, field) for anything else.
std::string video_container(const std::filesystem::path& file, const std::string& field);

// The encoder that ffmpeg is asked for: libx264 when this ffmpeg has it, else its own mpeg4.
std::string video_codec();

// An ffmpeg process encoding width x height RGBA frames at `fps` into `file`.
class VideoEncoder {
  public:
    // Checks the target (a regular file or none, not `protect`; field --video), creates the
    // temporary and starts ffmpeg. Throws InputError: bad extension, unwritable directory, an odd
    // width or height (yuv420p needs even ones; field --size), no ffmpeg.
    VideoEncoder(const std::filesystem::path& file, double fps, int width, int height,
                 const std::vector<std::filesystem::path>& protect = {},
                 std::string field = "--video");
    ~VideoEncoder();  // without finish(): stops ffmpeg, removes the temporary
    VideoEncoder(const VideoEncoder&) = delete;
    VideoEncoder& operator=(const VideoEncoder&) = delete;

    // One frame, top row first, width * height * 4 bytes. Throws InputError when ffmpeg has
    // stopped reading (its messages in the reason).
    void write(const std::vector<std::uint8_t>& rgba);
    // Ends the stream, waits for ffmpeg and renames the video over the target.
    void finish();
    int frames() const { return frames_; }
    const std::filesystem::path& temporary() const { return file_.temporary(); }

  private:
    void start(double fps, const std::string& container);
    [[noreturn]] void fail(const std::string& what);
    void stop() noexcept;
    std::string messages() const;

    std::filesystem::path path_;
    std::string field_;
    AtomicFile file_;
    int width_, height_;
    int pipe_ = -1;    // ffmpeg's standard input
    int log_ = -1;     // its standard error (an unnamed temporary file)
    long child_ = -1;  // pid
    int frames_ = 0;
};

// FrameWriter's counterpart for videos: renders a SceneView off-screen and encodes it. The camera
// frames the first picture's agents, goals and obstacles and then stays fixed.
class VideoWriter {
  public:
    // Throws InputError (fields --video/--every/--fps/--size) on bad values or an unusable
    // target; ShaderError/runtime_error when no context can be made.
    VideoWriter(const std::filesystem::path& file, int every, double fps, int width, int height,
                const std::vector<std::filesystem::path>& protect = {});
    ~VideoWriter();

    bool due(int tick) const { return tick % every_ == 0; }
    void write(const SceneView& view);
    void finish() { encoder_->finish(); }
    int written() const { return encoder_->frames(); }

  private:
    int every_;
    std::unique_ptr<VideoEncoder> encoder_;
    std::unique_ptr<GlContext> gl_;
    std::unique_ptr<SceneRenderer> renderer_;
    Camera camera_;
    bool fitted_ = false;
};

}  // namespace matrvo::render
