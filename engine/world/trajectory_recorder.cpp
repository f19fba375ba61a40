#include "world/trajectory_recorder.hpp"

#include <charconv>
#include <optional>

namespace matrvo {
namespace {

void append(std::string& s, double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    s.append(buf, r.ptr);
}

const std::filesystem::path& checked(const std::filesystem::path& file,
                                     const std::filesystem::path& protect) {
    refuse_overwriting(file, protect, "--record");
    return file;
}

}  // namespace

TrajectoryRecorder::TrajectoryRecorder(const std::filesystem::path& file,
                                       const std::filesystem::path& protect)
    : out_(checked(file, protect), "--record") {
    out_.write("tick,time,agent,shape,x,y,heading,vx,vy,target_x,target_y,stalled,turn\n");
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
        const AgentId id = world.agent_id(i);
        const std::optional<Vec2> target = world.simulation().goal(id);
        for (int k = 0; k < 2; ++k) {
            line_ += ',';
            if (target) append(line_, (*target)[k]);
        }
        const LivenessStatus live = world.simulation().liveness(id);
        line_ += live.stalled ? ",1," : ",0,";
        append(line_, live.turn);
        line_ += '\n';
        out_.write(line_);
    }
}

void TrajectoryRecorder::finish() {
    out_.commit();
}

}  // namespace matrvo
