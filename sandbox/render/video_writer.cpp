#include "render/video_writer.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "matrvo/input_error.hpp"
#include "render/frame_writer.hpp"
#include "render/gl_context.hpp"
#include "render/scene_renderer.hpp"
#include "render/shader.hpp"

extern char** environ;

namespace matrvo::render {

namespace {

// How much of ffmpeg's standard error an error message quotes.
constexpr std::size_t kMessageTail = 600;

std::string lower_extension(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.10g", v);
    return buf;
}

// The encoder's options: good quality at a moderate size, fast enough for long runs.
std::vector<std::string> codec_options(const std::string& codec) {
    if (codec == "libx264") return {"-c:v", "libx264", "-preset", "veryfast", "-crf", "20"};
    return {"-c:v", codec, "-q:v", "3"};
}

// A pipe write that reports a reader gone as EPIPE instead of killing the process with SIGPIPE
// (blocked for the write, and a pending one discarded), so that the caller can remove the
// temporary and say what ffmpeg said.
bool write_all(int fd, const std::uint8_t* p, std::size_t n) {
    sigset_t pipe_only, old;
    sigemptyset(&pipe_only);
    sigaddset(&pipe_only, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_only, &old);
    bool ok = true;
    while (n > 0) {
        const ssize_t w = ::write(fd, p, n);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) {
            ok = false;
            break;
        }
        p += w;
        n -= static_cast<std::size_t>(w);
    }
    if (!ok && errno == EPIPE) {
        const timespec zero{};
        while (sigtimedwait(&pipe_only, nullptr, &zero) == SIGPIPE) {
        }
    }
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
    return ok;
}

// `file`, once its extension names a container and it is none of `protect` (checked before
// AtomicFile creates the temporary).
const std::filesystem::path& video_target(const std::filesystem::path& file,
                                          const std::string& field,
                                          const std::vector<std::filesystem::path>& protect) {
    video_container(file, field);
    for (const auto& p : protect) refuse_overwriting(file, p, field);
    return file;
}

int wait_for(long pid) {
    int status = 0;
    while (::waitpid(static_cast<pid_t>(pid), &status, 0) < 0 && errno == EINTR) {
    }
    return status;
}

}  // namespace

std::string video_container(const std::filesystem::path& file, const std::string& field) {
    const std::string ext = lower_extension(file);
    if (ext == ".mp4") return "mp4";
    if (ext == ".mkv") return "matroska";
    throw InputError(file.string(), field,
                     "unknown video format '" + ext + "' (expected .mp4 or .mkv)");
}

std::string video_codec() {
    static const std::string codec = [] {
        FILE* p = ::popen("ffmpeg -hide_banner -encoders 2>/dev/null", "r");
        if (!p) return std::string("mpeg4");
        std::string out;
        char buf[4096];
        std::size_t n;
        while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
        ::pclose(p);
        return std::string(out.find(" libx264 ") != std::string::npos ? "libx264" : "mpeg4");
    }();
    return codec;
}

VideoEncoder::VideoEncoder(const std::filesystem::path& file, double fps, int width, int height,
                           const std::vector<std::filesystem::path>& protect, std::string field)
    : path_(file),
      field_(std::move(field)),
      file_(video_target(file, field_, protect), field_),
      width_(width),
      height_(height) {
    if (width % 2 || height % 2)
        throw InputError("", "--size",
                         "width and height must be even for a video (yuv420p), got " +
                             std::to_string(width) + "x" + std::to_string(height));
    try {
        start(fps, video_container(file, field_));
    } catch (...) {
        if (log_ >= 0) ::close(log_);
        throw;
    }
}

void VideoEncoder::start(double fps, const std::string& container) {
    std::vector<std::string> args = {"ffmpeg",
                                     "-hide_banner",
                                     "-nostdin",
                                     "-loglevel",
                                     "error",
                                     "-f",
                                     "rawvideo",
                                     "-pix_fmt",
                                     "rgba",
                                     "-video_size",
                                     std::to_string(width_) + "x" + std::to_string(height_),
                                     "-framerate",
                                     number(fps),
                                     "-i",
                                     "pipe:0",
                                     "-an"};
    for (std::string& o : codec_options(video_codec())) args.push_back(std::move(o));
    for (const char* o : {"-pix_fmt", "yuv420p"}) args.emplace_back(o);
    if (container == "mp4") args.insert(args.end(), {"-movflags", "+faststart"});
    args.insert(args.end(), {"-f", container, "-y", file_.temporary().string()});

    log_ = ::memfd_create("ffmpeg-messages", MFD_CLOEXEC);
    int in[2];
    if (log_ < 0 || ::pipe2(in, O_CLOEXEC) != 0)
        fail(std::string("cannot make a pipe: ") + std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], 0);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, log_, 2);
    // The child starts with no signal blocked and SIGPIPE at its default, whatever this process
    // does with them.
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t none, pipe_only;
    sigemptyset(&none);
    sigemptyset(&pipe_only);
    sigaddset(&pipe_only, SIGPIPE);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setsigdefault(&attr, &pipe_only);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = -1;
    const int rc = ::posix_spawnp(&pid, "ffmpeg", &actions, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    ::close(in[0]);
    pipe_ = in[1];
    if (rc != 0) fail(std::string("cannot run ffmpeg: ") + std::strerror(rc));
    child_ = pid;
}

VideoEncoder::~VideoEncoder() {
    stop();
    if (log_ >= 0) ::close(log_);
}

void VideoEncoder::stop() noexcept {
    if (pipe_ >= 0) ::close(pipe_);
    pipe_ = -1;
    if (child_ > 0) {
        ::kill(static_cast<pid_t>(child_), SIGTERM);
        wait_for(child_);
    }
    child_ = -1;
}

std::string VideoEncoder::messages() const {
    if (log_ < 0) return {};
    std::string text;
    char buf[4096];
    ssize_t n;
    for (off_t at = 0; (n = ::pread(log_, buf, sizeof(buf), at)) > 0; at += n)
        text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > kMessageTail) text = "..." + text.substr(text.size() - kMessageTail);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    std::replace(text.begin(), text.end(), '\n', ' ');
    return text.empty() ? text : " (ffmpeg: " + text + ")";
}

void VideoEncoder::fail(const std::string& what) {
    stop();
    throw InputError(path_.string(), field_, what + messages());
}

void VideoEncoder::write(const std::vector<std::uint8_t>& rgba) {
    if (pipe_ < 0) fail("the video is already finished");
    if (rgba.size() != static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4)
        fail("frame of the wrong size");
    if (!write_all(pipe_, rgba.data(), rgba.size()))
        fail(std::string("cannot feed ffmpeg: ") + std::strerror(errno));
    ++frames_;
}

void VideoEncoder::finish() {
    if (pipe_ < 0) fail("the video is already finished");
    ::close(pipe_);
    pipe_ = -1;
    const int status = wait_for(child_);
    child_ = -1;
    if (!WIFEXITED(status)) fail("ffmpeg was ended by signal " + std::to_string(WTERMSIG(status)));
    if (WEXITSTATUS(status) != 0)
        fail("ffmpeg failed with exit code " + std::to_string(WEXITSTATUS(status)));
    file_.commit();  // ffmpeg wrote the temporary and closed it: fsync and rename
}

VideoWriter::VideoWriter(const std::filesystem::path& file, int every, double fps, int width,
                         int height, const std::vector<std::filesystem::path>& protect)
    : every_(every) {
    if (every < 1) throw InputError("", "--every", "must be >= 1");
    if (!(fps > 0)) throw InputError("", "--fps", "must be > 0");
    if (width < 16 || height < 16 || width > 8192 || height > 8192)
        throw InputError("", "--size", "width and height must be within 16..8192");
    encoder_ = std::make_unique<VideoEncoder>(file, fps, width, height, protect);
    gl_ = std::make_unique<GlContext>(width, height);
    renderer_ = std::make_unique<SceneRenderer>(default_shader_dir());
    camera_.width = width;
    camera_.height = height;
}

VideoWriter::~VideoWriter() {
    if (gl_) gl_->make_current();
    renderer_.reset();
}

void VideoWriter::write(const SceneView& view) {
    gl_->make_current();
    if (!fitted_) {
        fit_camera(view, camera_);
        fitted_ = true;
    }
    renderer_->render(view, camera_);
    encoder_->write(gl_->read_rgba());
}

}  // namespace matrvo::render
