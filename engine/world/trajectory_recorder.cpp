#include "world/trajectory_recorder.hpp"

#include <charconv>
#include <system_error>

#include "geometry/input_error.hpp"

namespace matrvo {
namespace {

void append(std::string& s, double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    s.append(buf, r.ptr);
}

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
    std::error_code ec;
    if (std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec))
        return std::filesystem::equivalent(a, b, ec);
    return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

}  // namespace

TrajectoryRecorder::TrajectoryRecorder(const std::filesystem::path& file,
                                       const std::filesystem::path& protect)
    : file_(file) {
    if (!protect.empty() && same_file(file, protect))
        throw InputError(file.string(), "--record", "refusing to overwrite the scenario file");
    tmp_ = file;
    tmp_ += ".tmp-record";
    out_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw InputError(file.string(), "--record", "cannot write (directory not writable?)");
    out_ << "tick,time,agent,shape,x,y,heading,vx,vy\n";
}

TrajectoryRecorder::~TrajectoryRecorder() {
    if (!finished_) {
        out_.close();
        std::error_code ec;
        std::filesystem::remove(tmp_, ec);
    }
}

void TrajectoryRecorder::record(const World& world) {
    for (std::size_t i = 0; i < world.agent_count(); ++i) {
        const Pose p = world.pose(i);
        const Vec2 v = world.velocity(i);
        line_.clear();
        line_ += std::to_string(world.tick());
        line_ += ',';
        append(line_, world.time());
        line_ += ',';
        line_ += std::to_string(i);
        line_ += ',';
        line_ += world.shape(i).name;
        for (double x : {p.position.x(), p.position.y(), p.angle, v.x(), v.y()}) {
            line_ += ',';
            append(line_, x);
        }
        line_ += '\n';
        out_ << line_;
    }
}

void TrajectoryRecorder::finish() {
    out_.close();
    if (!out_) throw InputError(file_.string(), "--record", "write failed");
    std::error_code ec;
    std::filesystem::rename(tmp_, file_, ec);
    if (ec) throw InputError(file_.string(), "--record", "cannot rename: " + ec.message());
    finished_ = true;
}

}  // namespace matrvo
