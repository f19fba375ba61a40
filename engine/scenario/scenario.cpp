#include "matrvo/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "geometry/atomic_file.hpp"
#include "geometry/convex_decomposition.hpp"
#include "geometry/input_file.hpp"
#include "geometry/outline_check.hpp"
#include "matrvo/broad_phase.hpp"
#include "matrvo/exact_contact.hpp"
#include "matrvo/generators.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/limits.hpp"
#include "matrvo/polygon.hpp"
#include "matrvo/shape_file.hpp"

namespace matrvo {
namespace {

using nlohmann::json;

std::string fmt(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

// ---------------------------------------------------------------- reading with JSON paths ----

struct Reader {
    const std::string& file;

    [[noreturn]] void fail(const std::string& path, const std::string& reason) const {
        throw InputError(file, path.empty() ? "/" : path, reason);
    }
    void expect_object(const json& j, const std::string& path,
                       std::initializer_list<const char*> allowed) const {
        if (!j.is_object()) fail(path, "expected an object");
        for (const auto& [key, value] : j.items()) {
            bool known = false;
            for (const char* a : allowed) known = known || key == a;
            if (!known) fail(path + "/" + key, "unknown field");
        }
    }
    // A finite number with |value| <= max_abs (limits.hpp); `unit` completes the message.
    double number(const json& j, const std::string& path, double max_abs = limits::kMaxCoordinate,
                  const char* unit = "m") const {
        if (!j.is_number()) fail(path, "expected a number");
        const double v = j.get<double>();
        if (!std::isfinite(v)) fail(path, "not a finite number");
        if (std::abs(v) > max_abs)
            fail(path, fmt(v) + " is out of range (|value| <= " + fmt(max_abs) + " " + unit + ")");
        return v;
    }
    double number(const json& obj, const char* key, const std::string& path, double dflt,
                  double max_abs = limits::kMaxCoordinate, const char* unit = "m") const {
        return obj.contains(key) ? number(obj[key], path + "/" + key, max_abs, unit) : dflt;
    }
    // 0 < value <= max.
    double positive(const json& obj, const char* key, const std::string& path, double dflt,
                    double max, const char* unit) const {
        const double v = number(obj, key, path, dflt, max, unit);
        if (!(v > 0.0)) fail(path + "/" + key, "must be > 0");
        return v;
    }
    // 0 <= value <= max.
    double non_negative(const json& obj, const char* key, const std::string& path, double dflt,
                        double max, const char* unit) const {
        const double v = number(obj, key, path, dflt, max, unit);
        if (!(v >= 0.0)) fail(path + "/" + key, "must be >= 0");
        return v;
    }
    // lo <= value <= hi, an integer (2.0 and 1e3 are not).
    int integer(const json& obj, const char* key, const std::string& path, int dflt, int lo,
                int hi) const {
        if (!obj.contains(key)) return dflt;
        const json& j = obj[key];
        const std::string p = path + "/" + key;
        if (!j.is_number_integer()) fail(p, "expected an integer");
        // nlohmann holds non-negative integers as unsigned: compare them as such, since 2^63 and
        // above would wrap to a negative long long.
        const bool fits =
            j.is_number_unsigned()
                ? (lo <= 0 || j.get<std::uint64_t>() >= static_cast<std::uint64_t>(lo)) &&
                      j.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi)
                : j.get<long long>() >= lo && j.get<long long>() <= hi;
        if (!fits) fail(p, "out of range (" + std::to_string(lo) + ".." + std::to_string(hi) + ")");
        return static_cast<int>(j.get<long long>());
    }
    double at_least(const json& obj, const char* key, const std::string& path, double lo, double hi,
                    double dflt) const {
        const double v = number(obj, key, path, dflt);
        if (!(v >= lo && v <= hi))
            fail(path + "/" + key,
                 "out of range (" + json(lo).dump() + ".." + json(hi).dump() + ")");
        return v;
    }
    bool boolean(const json& obj, const char* key, const std::string& path, bool dflt) const {
        if (!obj.contains(key)) return dflt;
        if (!obj[key].is_boolean()) fail(path + "/" + key, "expected true or false");
        return obj[key].get<bool>();
    }
    std::string string(const json& obj, const char* key, const std::string& path,
                       const std::string& dflt) const {
        if (!obj.contains(key)) return dflt;
        if (!obj[key].is_string()) fail(path + "/" + key, "expected a string");
        return obj[key].get<std::string>();
    }
    Vec2 vec2(const json& j, const std::string& path) const {
        if (!j.is_array() || j.size() != 2) fail(path, "expected [x, y]");
        return Vec2(number(j[0], path + "/0"), number(j[1], path + "/1"));
    }
    Vec2 vec2(const json& obj, const char* key, const std::string& path) const {
        if (!obj.contains(key)) fail(path + "/" + key, "missing");
        return vec2(obj[key], path + "/" + key);
    }
    Vec2 vec2(const json& obj, const char* key, const std::string& path, const Vec2& dflt) const {
        return obj.contains(key) ? vec2(obj[key], path + "/" + key) : dflt;
    }
};

HeadingPolicy parse_policy(const Reader& r, const std::string& s, const std::string& path) {
    for (HeadingPolicy p : {HeadingPolicy::fixed, HeadingPolicy::velocity, HeadingPolicy::fit})
        if (heading_policy_name(p) == s) return p;
    r.fail(path, "unknown heading policy '" + s + "' (expected fixed, velocity, fit)");
}

AgentParams parse_params(const Reader& r, const json& j, const std::string& path,
                         const AgentParams& base) {
    AgentParams p = base;
    p.max_speed = r.positive(j, "max_speed", path, base.max_speed, limits::kMaxSpeed, "m/s");
    p.pref_speed = r.positive(j, "pref_speed", path, base.pref_speed, limits::kMaxSpeed, "m/s");
    p.responsibility = r.positive(j, "responsibility", path, base.responsibility,
                                  limits::kMaxResponsibility, "(a share)");
    p.goal_radius =
        r.positive(j, "goal_radius", path, base.goal_radius, limits::kMaxCoordinate, "m");
    p.max_turn_rate =
        r.positive(j, "max_turn_rate", path, base.max_turn_rate, limits::kMaxTurnRate, "rad/s");
    p.brake_decel =
        r.positive(j, "brake_decel", path, base.brake_decel, limits::kMaxBrakeDecel, "m/s^2");
    if (j.contains("heading_policy"))
        p.heading_policy =
            parse_policy(r, r.string(j, "heading_policy", path, ""), path + "/heading_policy");
    return p;
}

#define MATRVO_PARAM_KEYS                                                                          \
    "max_speed", "pref_speed", "responsibility", "goal_radius", "max_turn_rate", "heading_policy", \
        "brake_decel"

std::vector<Vec2> parse_via(const Reader& r, const json& j, const std::string& path) {
    std::vector<Vec2> out;
    if (!j.contains("via")) return out;
    const json& v = j["via"];
    if (!v.is_array()) r.fail(path + "/via", "expected a list of [x, y]");
    for (std::size_t i = 0; i < v.size(); ++i)
        out.push_back(r.vec2(v[i], path + "/via/" + std::to_string(i)));
    return out;
}

ScenarioAgent parse_agent(const Reader& r, const json& j, const std::string& path,
                          const AgentParams& defaults) {
    r.expect_object(j, path, {"shape", "position", "heading", "goal", "via", MATRVO_PARAM_KEYS});
    ScenarioAgent a;
    if (!j.contains("shape")) r.fail(path + "/shape", "missing");
    a.shape = r.string(j, "shape", path, "");
    a.position = r.vec2(j, "position", path);
    a.heading = r.number(j, "heading", path, 0.0, limits::kMaxHeading, "rad");
    if (j.contains("goal") && !j["goal"].is_null()) a.goal = r.vec2(j["goal"], path + "/goal");
    a.via = parse_via(r, j, path);
    if (!a.via.empty() && !a.goal) r.fail(path + "/via", "waypoints need a goal");
    a.params = parse_params(r, j, path, defaults);
    return a;
}

// Explicit plus generated agents within limits::kMaxAgents, checked before anything is expanded
// (a 1e5 x 1e5 lattice is refused here, not after allocating it).
void check_agent_count(const Reader& r, const Scenario& s) {
    long long total = static_cast<long long>(s.agents.size());
    std::string where = "/agents";
    for (std::size_t i = 0; i < s.generators.size(); ++i) {
        const Generator& g = s.generators[i];
        const bool grid = g.kind == GeneratorKind::lattice;
        total += grid ? static_cast<long long>(g.rows) * g.cols : g.count;
        where = "/generators/" + std::to_string(i) + (grid ? "/rows" : "/count");
        if (total > limits::kMaxAgents) break;
    }
    if (total > limits::kMaxAgents)
        r.fail(where, "the scenario would have " + std::to_string(total) +
                          " agents or more; the limit is " + std::to_string(limits::kMaxAgents));
}

std::vector<std::string> parse_shapes(const Reader& r, const json& j, const std::string& path) {
    std::vector<std::string> out;
    if (!j.contains("shapes")) r.fail(path + "/shapes", "missing");
    const json& s = j["shapes"];
    if (!s.is_array() || s.empty()) r.fail(path + "/shapes", "expected a non-empty list of names");
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (!s[i].is_string()) r.fail(path + "/shapes/" + std::to_string(i), "expected a string");
        out.push_back(s[i].get<std::string>());
    }
    return out;
}

Generator parse_generator(const Reader& r, const json& j, const std::string& path) {
    if (!j.is_object()) r.fail(path, "expected an object");
    Generator g;
    const std::string type = r.string(j, "type", path, "");
    if (type == "ring") {
        r.expect_object(j, path, {"type", "shapes", "count", "center", "radius", "params", "via"});
        g.kind = GeneratorKind::ring;
        g.count = r.integer(j, "count", path, 0, 1, limits::kMaxAgents);
        g.center = r.vec2(j, "center", path, Vec2::Zero());
        g.radius = r.positive(j, "radius", path, 0.0, limits::kMaxCoordinate, "m");
    } else if (type == "two_streams") {
        r.expect_object(
            j, path,
            {"type", "shapes", "count", "center", "spacing", "offset", "rows", "params", "via"});
        g.kind = GeneratorKind::two_streams;
        g.count = r.integer(j, "count", path, 0, 2, limits::kMaxAgents);
        g.center = r.vec2(j, "center", path, Vec2::Zero());
        g.spacing = r.positive(j, "spacing", path, 0.0, limits::kMaxCoordinate, "m");
        g.offset = r.positive(j, "offset", path, 0.0, limits::kMaxCoordinate, "m");
        g.rows = r.integer(j, "rows", path, 0, 0, limits::kMaxAgents);
    } else if (type == "lattice") {
        r.expect_object(j, path,
                        {"type", "shapes", "rows", "cols", "origin", "spacing", "goal_offset",
                         "params", "via"});
        g.kind = GeneratorKind::lattice;
        g.rows = r.integer(j, "rows", path, 0, 1, limits::kMaxAgents);
        g.cols = r.integer(j, "cols", path, 0, 1, limits::kMaxAgents);
        g.origin = r.vec2(j, "origin", path, Vec2::Zero());
        g.spacing = r.positive(j, "spacing", path, 0.0, limits::kMaxCoordinate, "m");
        g.goal_offset = r.vec2(j, "goal_offset", path);
    } else if (type == "box") {
        r.expect_object(j, path,
                        {"type", "shapes", "count", "min", "max", "goal_min", "params", "via"});
        g.kind = GeneratorKind::box;
        g.count = r.integer(j, "count", path, 0, 1, limits::kMaxAgents);
        g.min = r.vec2(j, "min", path);
        g.max = r.vec2(j, "max", path);
        g.goal_min = r.vec2(j, "goal_min", path);
        if (!(g.max.x() > g.min.x() && g.max.y() > g.min.y()))
            r.fail(path + "/max", "must be above and right of min");
    } else {
        r.fail(path + "/type",
               "unknown generator '" + type + "' (expected ring, two_streams, lattice, box)");
    }
    g.shapes = parse_shapes(r, j, path);
    g.via = parse_via(r, j, path);
    if (g.kind != GeneratorKind::lattice && !j.contains("count"))
        r.fail(path + "/count", "missing");
    return g;
}

Obstacle parse_obstacle(const Reader& r, const json& j, const std::string& path) {
    r.expect_object(j, path, {"vertices"});
    if (!j.contains("vertices") || !j["vertices"].is_array())
        r.fail(path + "/vertices", "expected a list of [x, y]");
    Obstacle o;
    const json& v = j["vertices"];
    for (std::size_t i = 0; i < v.size(); ++i)
        o.vertices.push_back(r.vec2(v[i], path + "/vertices/" + std::to_string(i)));
    if (o.vertices.size() < 3) r.fail(path + "/vertices", "needs at least 3 vertices");
    return o;
}

// ----------------------------------------------------------------------------- writing ----

json to_json(const Vec2& v) {
    return json::array({v.x(), v.y()});
}

json params_json(const AgentParams& p) {
    return json{{"max_speed", p.max_speed},
                {"pref_speed", p.pref_speed},
                {"responsibility", p.responsibility},
                {"goal_radius", p.goal_radius},
                {"max_turn_rate", p.max_turn_rate},
                {"brake_decel", p.brake_decel},
                {"heading_policy", std::string(heading_policy_name(p.heading_policy))}};
}

json via_json(const std::vector<Vec2>& via) {
    json v = json::array();
    for (const Vec2& p : via) v.push_back(to_json(p));
    return v;
}

json generator_json(const Generator& g) {
    json j{{"type", std::string(generator_kind_name(g.kind))}, {"shapes", g.shapes}};
    switch (g.kind) {
        case GeneratorKind::ring:
            j["count"] = g.count;
            j["center"] = to_json(g.center);
            j["radius"] = g.radius;
            break;
        case GeneratorKind::two_streams:
            j["count"] = g.count;
            j["center"] = to_json(g.center);
            j["spacing"] = g.spacing;
            j["offset"] = g.offset;
            if (g.rows > 0) j["rows"] = g.rows;
            break;
        case GeneratorKind::lattice:
            j["rows"] = g.rows;
            j["cols"] = g.cols;
            j["origin"] = to_json(g.origin);
            j["spacing"] = g.spacing;
            j["goal_offset"] = to_json(g.goal_offset);
            break;
        case GeneratorKind::box:
            j["count"] = g.count;
            j["min"] = to_json(g.min);
            j["max"] = to_json(g.max);
            j["goal_min"] = to_json(g.goal_min);
            break;
    }
    if (g.params) j["params"] = params_json(*g.params);
    if (!g.via.empty()) j["via"] = via_json(g.via);
    return j;
}

// ------------------------------------------------------------------------- validation ----

std::shared_ptr<const ShapeModel> find_shape(const std::string& name,
                                             const std::vector<std::filesystem::path>& dirs,
                                             const std::string& file, const std::string& where,
                                             const CtmatOptions& ctmat) {
    std::string looked;
    for (const auto& d : dirs) {
        const auto p = d / (name + ".json");
        std::error_code ec;
        if (std::filesystem::is_regular_file(p, ec))
            return std::make_shared<const ShapeModel>(make_shape_model(load_shape_file(p), ctmat));
        looked += (looked.empty() ? "" : ", ") + d.string();
    }
    throw InputError(file, where, "unknown shape '" + name + "' (looked in: " + looked + ")");
}

// Box2D pieces of a validated outline. The outline checks make the decomposition safe; this
// turns a failure that slipped through them into an error naming the outline, not a crash.
std::vector<Polygon> decompose(const Polygon& outline, const std::string& file,
                               const std::string& where) {
    try {
        return convex_decomposition(outline);
    } catch (const std::invalid_argument& e) {
        throw InputError(file, where, std::string("cannot split into convex pieces: ") + e.what());
    }
}

// Every generated position and goal within limits::kMaxCoordinate (the generator's own fields
// are, but a long block or a far goal offset can carry an agent past it).
void check_generated(const ScenarioAgent& a, const std::string& file, const std::string& where) {
    auto check = [&](const Vec2& p, const std::string& field) {
        if (std::abs(p.x()) > limits::kMaxCoordinate || std::abs(p.y()) > limits::kMaxCoordinate)
            throw InputError(file, where + field,
                             "(" + fmt(p.x()) + ", " + fmt(p.y()) +
                                 ") is out of range (|x|, |y| <= " + fmt(limits::kMaxCoordinate) +
                                 " m)");
    };
    check(a.position, "/position");
    if (a.goal) check(*a.goal, "/goal");
}

}  // namespace

std::string_view heading_policy_name(HeadingPolicy p) {
    switch (p) {
        case HeadingPolicy::fixed:
            return "fixed";
        case HeadingPolicy::velocity:
            return "velocity";
        case HeadingPolicy::fit:
            return "fit";
    }
    return "fixed";
}

std::string_view generator_kind_name(GeneratorKind k) {
    switch (k) {
        case GeneratorKind::ring:
            return "ring";
        case GeneratorKind::two_streams:
            return "two_streams";
        case GeneratorKind::lattice:
            return "lattice";
        case GeneratorKind::box:
            return "box";
    }
    return "ring";
}

int Scenario::steps() const {
    if (max_steps > 0) return max_steps;
    return static_cast<int>(std::ceil(duration / time_step - 1e-9));
}

Scenario parse_scenario(const std::string& text, const std::string& file) {
    const Reader r{file};
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {  // syntax errors and numbers out of range (1e999)
        throw InputError(file, "/", std::string("invalid JSON: ") + e.what());
    }
    r.expect_object(j, "",
                    {"name", "description", "shapes_dir", "method", "params", "seed", "duration",
                     "max_steps", "agent_defaults", "agents", "generators", "obstacles"});
    Scenario s;
    s.name = r.string(j, "name", "", "");
    s.description = r.string(j, "description", "", "");
    s.shapes_dir = r.string(j, "shapes_dir", "", "");
    const std::string method = r.string(j, "method", "", "matrvo");
    const auto m = parse_method(method);
    if (!m) r.fail("/method", "unknown method '" + method + "' (expected " + method_names() + ")");
    s.params.method = *m;
    if (j.contains("params")) {
        const json& p = j["params"];
        r.expect_object(p, "/params",
                        {"tau",
                         "tau_obstacle",
                         "neighbour_dist",
                         "max_neighbours",
                         "time_step",
                         "max_tuples",
                         "ctmat_margin",
                         "ctmat_margin_time",
                         "horizon_backoff",
                         "sidestep",
                         "via_radius",
                         "liveness",
                         "liveness_window",
                         "liveness_stall_distance",
                         "liveness_turn_rate",
                         "liveness_max_turn",
                         "liveness_priority_gain",
                         "liveness_park_gain",
                         "liveness_retreat_weight",
                         "liveness_free_tolerance",
                         "liveness_near_goal"});
        using namespace limits;
        s.params.tau = r.positive(p, "tau", "/params", s.params.tau, kMaxHorizon, "s");
        s.params.tau_obstacle =
            r.positive(p, "tau_obstacle", "/params", s.params.tau_obstacle, kMaxHorizon, "s");
        s.params.neighbour_dist = r.positive(p, "neighbour_dist", "/params",
                                             s.params.neighbour_dist, kMaxNeighbourDist, "m");
        s.params.max_neighbours =
            r.integer(p, "max_neighbours", "/params", s.params.max_neighbours, 0, kMaxNeighbours);
        s.time_step = r.positive(p, "time_step", "/params", s.time_step, kMaxTimeStep, "s");
        if (s.time_step < kMinTimeStep)
            r.fail("/params/time_step",
                   fmt(s.time_step) + " is below the limit " + fmt(kMinTimeStep) + " s");
        s.max_tuples = r.integer(p, "max_tuples", "/params", s.max_tuples, 0, kMaxTuples);
        s.params.ctmat_margin =
            r.non_negative(p, "ctmat_margin", "/params", s.params.ctmat_margin, kMaxMargin, "m");
        s.params.ctmat_margin_time = r.non_negative(p, "ctmat_margin_time", "/params",
                                                    s.params.ctmat_margin_time, kMaxHorizon, "s");
        s.params.horizon_backoff = r.integer(p, "horizon_backoff", "/params",
                                             s.params.horizon_backoff, 0, kMaxHorizonBackoff);
        s.params.sidestep = r.boolean(p, "sidestep", "/params", s.params.sidestep);
        s.via_radius = r.positive(p, "via_radius", "/params", s.via_radius, kMaxCoordinate, "m");
        LivenessParams& l = s.params.liveness;
        l.enabled = r.boolean(p, "liveness", "/params", l.enabled);
        l.window = r.positive(p, "liveness_window", "/params", l.window, kMaxHorizon, "s");
        l.stall_distance = r.non_negative(p, "liveness_stall_distance", "/params", l.stall_distance,
                                          kMaxCoordinate, "m");
        l.turn_rate =
            r.non_negative(p, "liveness_turn_rate", "/params", l.turn_rate, 10.0, "rad/s");
        l.max_turn = r.at_least(p, "liveness_max_turn", "/params", 0.0, 3.0, l.max_turn);
        l.priority_gain =
            r.at_least(p, "liveness_priority_gain", "/params", 1.0, 1e6, l.priority_gain);
        l.park_gain =
            r.positive(p, "liveness_park_gain", "/params", l.park_gain, 1e6, "(a factor)");
        l.retreat_weight = r.positive(p, "liveness_retreat_weight", "/params", l.retreat_weight,
                                      1.0, "(a factor)");
        l.free_tolerance =
            r.at_least(p, "liveness_free_tolerance", "/params", 0.0, 1.0, l.free_tolerance);
        l.near_goal = r.at_least(p, "liveness_near_goal", "/params", 0.0, 100.0, l.near_goal);
    }
    if (j.contains("seed")) {
        if (!j["seed"].is_number_unsigned()) r.fail("/seed", "expected a non-negative integer");
        s.seed = j["seed"].get<std::uint64_t>();
    }
    // The tick count duration / time_step is bounded, not the duration alone.
    s.duration =
        r.positive(j, "duration", "", s.duration, limits::kMaxSteps * limits::kMaxTimeStep, "s");
    if (s.duration / s.time_step > limits::kMaxSteps)
        r.fail("/duration", fmt(s.duration) + " s at a time step of " + fmt(s.time_step) +
                                " s is more than " + std::to_string(limits::kMaxSteps) + " ticks");
    s.max_steps = r.integer(j, "max_steps", "", 0, 0, limits::kMaxSteps);
    if (j.contains("agent_defaults")) {
        r.expect_object(j["agent_defaults"], "/agent_defaults", {MATRVO_PARAM_KEYS});
        s.agent_defaults = parse_params(r, j["agent_defaults"], "/agent_defaults", AgentParams{});
    }
    auto list = [&](const char* key) -> const json* {
        if (!j.contains(key)) return nullptr;
        if (!j[key].is_array()) r.fail(std::string("/") + key, "expected a list");
        return &j[key];
    };
    if (const json* a = list("agents"))
        for (std::size_t i = 0; i < a->size(); ++i)
            s.agents.push_back(
                parse_agent(r, (*a)[i], "/agents/" + std::to_string(i), s.agent_defaults));
    if (const json* g = list("generators"))
        for (std::size_t i = 0; i < g->size(); ++i) {
            const std::string path = "/generators/" + std::to_string(i);
            Generator gen = parse_generator(r, (*g)[i], path);
            if ((*g)[i].contains("params")) {
                r.expect_object((*g)[i]["params"], path + "/params", {MATRVO_PARAM_KEYS});
                gen.params = parse_params(r, (*g)[i]["params"], path + "/params", s.agent_defaults);
            }
            s.generators.push_back(std::move(gen));
        }
    if (const json* o = list("obstacles")) {
        if (o->size() > static_cast<std::size_t>(limits::kMaxObstacles))
            r.fail("/obstacles", std::to_string(o->size()) + " obstacles; the limit is " +
                                     std::to_string(limits::kMaxObstacles));
        std::size_t vertices = 0;
        for (std::size_t i = 0; i < o->size(); ++i) {
            const std::string path = "/obstacles/" + std::to_string(i);
            s.obstacles.push_back(parse_obstacle(r, (*o)[i], path));
            vertices += s.obstacles.back().vertices.size();
            if (vertices > static_cast<std::size_t>(limits::kMaxObstacleVertices))
                r.fail(path + "/vertices", "the obstacles have more than " +
                                               std::to_string(limits::kMaxObstacleVertices) +
                                               " vertices together (the limit)");
        }
    }
    if (s.agents.empty() && s.generators.empty()) r.fail("/agents", "the scenario has no agents");
    check_agent_count(r, s);
    return s;
}

std::string scenario_to_json(const Scenario& s) {
    json j;
    j["name"] = s.name;
    if (!s.description.empty()) j["description"] = s.description;
    if (!s.shapes_dir.empty()) j["shapes_dir"] = s.shapes_dir;
    j["method"] = std::string(method_name(s.params.method));
    j["params"] = {{"tau", s.params.tau},
                   {"tau_obstacle", s.params.tau_obstacle},
                   {"neighbour_dist", s.params.neighbour_dist},
                   {"max_neighbours", s.params.max_neighbours},
                   {"time_step", s.time_step},
                   {"ctmat_margin", s.params.ctmat_margin},
                   {"ctmat_margin_time", s.params.ctmat_margin_time},
                   {"horizon_backoff", s.params.horizon_backoff},
                   {"sidestep", s.params.sidestep},
                   {"via_radius", s.via_radius},
                   {"liveness", s.params.liveness.enabled},
                   {"liveness_window", s.params.liveness.window},
                   {"liveness_stall_distance", s.params.liveness.stall_distance},
                   {"liveness_turn_rate", s.params.liveness.turn_rate},
                   {"liveness_max_turn", s.params.liveness.max_turn},
                   {"liveness_priority_gain", s.params.liveness.priority_gain},
                   {"liveness_park_gain", s.params.liveness.park_gain},
                   {"liveness_retreat_weight", s.params.liveness.retreat_weight},
                   {"liveness_free_tolerance", s.params.liveness.free_tolerance},
                   {"liveness_near_goal", s.params.liveness.near_goal}};
    if (s.max_tuples > 0) j["params"]["max_tuples"] = s.max_tuples;
    j["seed"] = s.seed;
    j["duration"] = s.duration;
    if (s.max_steps > 0) j["max_steps"] = s.max_steps;
    j["agent_defaults"] = params_json(s.agent_defaults);
    j["agents"] = json::array();
    for (const ScenarioAgent& a : s.agents) {
        json ja = params_json(a.params);
        ja["shape"] = a.shape;
        ja["position"] = to_json(a.position);
        ja["heading"] = a.heading;
        ja["goal"] = a.goal ? to_json(*a.goal) : json(nullptr);
        if (!a.via.empty()) ja["via"] = via_json(a.via);
        j["agents"].push_back(std::move(ja));
    }
    if (!s.generators.empty()) {
        j["generators"] = json::array();
        for (const Generator& g : s.generators) j["generators"].push_back(generator_json(g));
    }
    j["obstacles"] = json::array();
    for (const Obstacle& o : s.obstacles) {
        json v = json::array();
        for (const Vec2& p : o.vertices) v.push_back(to_json(p));
        j["obstacles"].push_back(json{{"vertices", v}});
    }
    return j.dump(2) + "\n";
}

LoadedScenario prepare_scenario(const Scenario& s, const std::filesystem::path& file,
                                const std::filesystem::path& fallback_shapes_dir) {
    const std::string f = file.string();
    LoadedScenario out;
    out.file = file;
    out.scenario = s;
    const auto dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
    std::vector<std::filesystem::path> dirs;
    if (!s.shapes_dir.empty()) dirs.push_back(dir / s.shapes_dir);
    dirs.push_back(dir / ".." / "shapes");
    dirs.push_back(dir / "shapes");
    if (!fallback_shapes_dir.empty()) dirs.push_back(fallback_shapes_dir);
    CtmatOptions ctmat;
    ctmat.max_tuples = s.max_tuples;

    // Obstacles first: simple polygons (cheap to check, before any shape is built).
    std::vector<std::vector<Polygon>> obstacle_pieces;
    for (std::size_t i = 0; i < out.scenario.obstacles.size(); ++i) {
        Obstacle& o = out.scenario.obstacles[i];
        const std::string path = "/obstacles/" + std::to_string(i) + "/vertices";
        check_outline(o.vertices, f, path);
        obstacle_pieces.push_back(decompose(o.vertices, f, path));
    }
    std::vector<std::string> where;  // JSON path of every expanded agent, for messages
    auto need = [&](const std::string& name, const std::string& path) {
        if (!out.shapes.count(name)) out.shapes[name] = find_shape(name, dirs, f, path, ctmat);
    };
    for (std::size_t i = 0; i < s.agents.size(); ++i) {
        const std::string path = "/agents/" + std::to_string(i);
        need(s.agents[i].shape, path + "/shape");
        out.agents.push_back(s.agents[i]);
        where.push_back(path);
    }
    for (std::size_t i = 0; i < s.generators.size(); ++i) {
        const std::string path = "/generators/" + std::to_string(i);
        for (std::size_t k = 0; k < s.generators[i].shapes.size(); ++k)
            need(s.generators[i].shapes[k], path + "/shapes/" + std::to_string(k));
        const auto gen = expand_generator(s.generators[i], s.agent_defaults, out.shapes,
                                          s.seed + 0x9E37ull * (i + 1), f, path);
        for (std::size_t k = 0; k < gen.size(); ++k) {
            out.agents.push_back(gen[k]);
            where.push_back(path + " (agent " + std::to_string(k) + ")");
            check_generated(gen[k], f, where.back());
        }
    }
    // Exact outlines at the start: inside an obstacle, or overlapping another agent.
    std::map<std::string, std::vector<Polygon>> local_pieces;
    for (const auto& [name, model] : out.shapes)
        local_pieces[name] = decompose(model->outline, f, "shape '" + name + "'");
    std::vector<std::vector<Polygon>> placed(out.agents.size());
    std::vector<double> reach(out.agents.size());
    for (std::size_t i = 0; i < out.agents.size(); ++i) {
        const ScenarioAgent& a = out.agents[i];
        place_pieces(local_pieces[a.shape], Pose{a.position, a.heading}, placed[i]);
        const ShapeModel& m = *out.shapes[a.shape];
        reach[i] = m.reach();
        for (std::size_t k = 0; k < obstacle_pieces.size(); ++k) {
            if (outlines_overlap(placed[i], obstacle_pieces[k]))
                throw InputError(f, where[i] + "/position",
                                 "agent starts inside obstacle " + std::to_string(k));
            if (a.goal && contains_point(out.scenario.obstacles[k].vertices, *a.goal))
                throw InputError(f, where[i] + "/goal",
                                 "goal inside obstacle " + std::to_string(k));
            for (std::size_t v = 0; v < a.via.size(); ++v)
                if (contains_point(out.scenario.obstacles[k].vertices, a.via[v]))
                    throw InputError(f, where[i] + "/via/" + std::to_string(v),
                                     "waypoint inside obstacle " + std::to_string(k));
        }
    }
    // Candidate pairs by a sweep over bounding discs (not all n^2 pairs), in (i, k) order.
    std::vector<Vec2> centres;
    for (const ScenarioAgent& a : out.agents) centres.push_back(a.position);
    std::vector<std::pair<int, int>> pairs;
    BroadPhase().pairs(centres, reach, 0.0, pairs);
    for (const auto& [i, k] : pairs)
        if (outlines_overlap(placed[i], placed[k]))
            throw InputError(f, where[k] + "/position", "overlaps " + where[i] + " at the start");
    return out;
}

LoadedScenario load_scenario(const std::filesystem::path& file,
                             const std::filesystem::path& fallback_shapes_dir) {
    return prepare_scenario(parse_scenario(read_input_file(file), file.string()), file,
                            fallback_shapes_dir);
}

void save_scenario(const Scenario& s, const std::filesystem::path& file) {
    write_file_atomically(file, scenario_to_json(s));
}

}  // namespace matrvo
