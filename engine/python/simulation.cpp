// matrvo.Simulation: the steering simulation without physics (it integrates positions itself),
// agents and obstacles addressed by handles. A stale or null handle raises ValueError with the
// engine's message; per-agent state also comes as numpy arrays in the order of agents().
#include <pybind11/stl.h>

#include <string>

#include "bindings.hpp"
#include "geometry/outline_check.hpp"
#include "matrvo/scenario.hpp"
#include "matrvo/simulation.hpp"

namespace matrvo::python {
namespace {

Method method_from(const std::string& name) {
    const auto m = parse_method(name);
    if (!m)
        throw std::invalid_argument("unknown method '" + name + "' (expected " + method_names() +
                                    ")");
    return *m;
}

HeadingPolicy heading_policy_from(const std::string& name) {
    for (HeadingPolicy p : {HeadingPolicy::fixed, HeadingPolicy::velocity, HeadingPolicy::fit})
        if (heading_policy_name(p) == name) return p;
    throw std::invalid_argument("unknown heading_policy '" + name +
                                "' (expected fixed, velocity, fit)");
}

// The motion parameters an agent may be given by keyword; the rest keep AgentParams' defaults
// (their one home), so nothing here repeats a default value.
struct NumberField {
    const char* name;
    double AgentParams::*member;
};
constexpr NumberField kNumberFields[] = {
    {"max_speed", &AgentParams::max_speed},           {"pref_speed", &AgentParams::pref_speed},
    {"responsibility", &AgentParams::responsibility}, {"goal_radius", &AgentParams::goal_radius},
    {"max_turn_rate", &AgentParams::max_turn_rate},   {"brake_decel", &AgentParams::brake_decel}};

void apply_params(AgentParams& p, const py::kwargs& kw) {
    for (const auto& [key, value] : kw) {
        const std::string k = py::cast<std::string>(key);
        if (k == "heading_policy") {
            p.heading_policy = heading_policy_from(py::cast<std::string>(value));
            continue;
        }
        bool known = false;
        for (const NumberField& f : kNumberFields)
            if (k == f.name) {
                p.*f.member = py::cast<double>(value);
                known = true;
            }
        if (!known)
            throw py::type_error("add_agent() got an unexpected keyword argument '" + k + "'");
    }
}

AgentId add_agent(Simulation& sim, const std::shared_ptr<ShapeModel>& shape, const Point& position,
                  double heading, const Point& velocity, const std::optional<Point>& goal,
                  const py::kwargs& kw) {
    AgentDef d;
    apply_params(d, kw);
    d.shape = shape;
    d.position = to_vec(position);
    d.heading = heading;
    d.velocity = to_vec(velocity);
    if (goal) d.goal = to_vec(*goal);
    return sim.add_agent(d);
}

Polygon polygon_from(const std::vector<Point>& vertices) {
    Polygon poly;
    for (const Point& p : vertices) poly.push_back(to_vec(p));
    return poly;
}

// Rows in the order of sim.agents(), so that row k belongs to agents()[k].
template <class F>
py::array_t<double> per_agent_points(const Simulation& sim, F value) {
    std::vector<Vec2> out;
    for (AgentId id : sim.agents()) out.push_back(value(id));
    return points_array(out);
}

py::array_t<double> headings(const Simulation& sim) {
    const std::vector<AgentId> ids = sim.agents();
    py::array_t<double> out(static_cast<py::ssize_t>(ids.size()));
    auto w = out.mutable_unchecked<1>();
    for (std::size_t i = 0; i < ids.size(); ++i)
        w(static_cast<py::ssize_t>(i)) = sim.heading(ids[i]);
    return out;
}

std::optional<py::tuple> optional_point(const std::optional<Vec2>& v) {
    if (!v) return std::nullopt;
    return to_tuple(*v);
}

void bind_params(py::module_& m) {
    py::class_<LivenessParams>(m, "LivenessParams", "The liveness layer (docs/liveness_layer.md)")
        .def(py::init<>())
        .def_readwrite("enabled", &LivenessParams::enabled)
        .def_readwrite("window", &LivenessParams::window)
        .def_readwrite("stall_distance", &LivenessParams::stall_distance)
        .def_readwrite("turn_rate", &LivenessParams::turn_rate)
        .def_readwrite("max_turn", &LivenessParams::max_turn)
        .def_readwrite("priority_gain", &LivenessParams::priority_gain)
        .def_readwrite("park_gain", &LivenessParams::park_gain)
        .def_readwrite("retreat_weight", &LivenessParams::retreat_weight)
        .def_readwrite("free_tolerance", &LivenessParams::free_tolerance)
        .def_readwrite("near_goal", &LivenessParams::near_goal)
        .def_readwrite("seed", &LivenessParams::seed);

    py::class_<SimParams>(m, "SimParams", "Steering parameters (matrvo/sim_params.hpp)")
        .def(py::init<>())
        .def_property(
            "method", [](const SimParams& p) { return std::string(method_name(p.method)); },
            [](SimParams& p, const std::string& name) { p.method = method_from(name); },
            "orca | ervo | matrvo | matrvo-pre")
        .def_readwrite("tau", &SimParams::tau)
        .def_readwrite("tau_obstacle", &SimParams::tau_obstacle)
        .def_readwrite("neighbour_dist", &SimParams::neighbour_dist)
        .def_readwrite("max_neighbours", &SimParams::max_neighbours)
        .def_readwrite("threads", &SimParams::threads)
        .def_readwrite("sidestep", &SimParams::sidestep)
        .def_readwrite("ctmat_margin", &SimParams::ctmat_margin)
        .def_readwrite("ctmat_margin_time", &SimParams::ctmat_margin_time)
        .def_readwrite("horizon_backoff", &SimParams::horizon_backoff)
        .def_readwrite("liveness", &SimParams::liveness);
}

template <class Id>
void bind_handle(py::module_& m, const char* name) {
    py::class_<Id>(m, name, "A handle; valid until removed (then every call with it raises)")
        .def_readonly("index", &Id::index)
        .def_readonly("generation", &Id::generation)
        .def("is_null", &Id::is_null)
        .def("__eq__", [](const Id& a, const Id& b) { return a == b; })
        .def("__hash__",
             [](const Id& a) { return py::hash(py::make_tuple(a.index, a.generation)); })
        .def("__repr__", [name](const Id& a) {
            return std::string("<matrvo.") + name + " " + std::to_string(a.index) + "/" +
                   std::to_string(a.generation) + ">";
        });
}

}  // namespace

void bind_simulation(py::module_& m) {
    bind_params(m);
    bind_handle<AgentId>(m, "AgentId");
    bind_handle<ObstacleId>(m, "ObstacleId");

    py::class_<Simulation>(m, "Simulation",
                           "Steering without physics: step(dt) computes every new velocity from "
                           "the current state, then moves every agent.")
        .def(py::init([](const std::optional<SimParams>& params,
                         const std::optional<std::string>& method) {
                 SimParams p = params.value_or(SimParams{});
                 if (method) p.method = method_from(*method);
                 return std::make_unique<Simulation>(p);
             }),
             py::arg("params") = py::none(), py::arg("method") = py::none())
        .def_property(
            "params", [](const Simulation& s) { return s.params(); }, &Simulation::set_params,
            "A copy of the parameters; assign a SimParams to change them between steps")
        .def("add_agent", &add_agent, py::arg("shape"), py::arg("position"),
             py::arg("heading") = 0.0, py::arg("velocity") = Point{0.0, 0.0},
             py::arg("goal") = py::none(),
             "Keywords max_speed, pref_speed, responsibility, goal_radius, max_turn_rate, "
             "brake_decel, heading_policy ('fixed', 'velocity', 'fit') override the defaults.")
        .def("remove_agent", &Simulation::remove_agent)
        .def("valid", py::overload_cast<AgentId>(&Simulation::valid, py::const_))
        .def("agents", &Simulation::agents, "Live agents, the row order of the arrays")
        .def("__len__", &Simulation::agent_count)
        .def("shape",
             [](const Simulation& s, AgentId id) {
                 return std::const_pointer_cast<ShapeModel>(s.def(id).shape);
             })
        .def("position", [](const Simulation& s, AgentId id) { return to_tuple(s.position(id)); })
        .def("velocity", [](const Simulation& s, AgentId id) { return to_tuple(s.velocity(id)); })
        .def("heading", &Simulation::heading)
        .def("new_velocity",
             [](const Simulation& s, AgentId id) { return to_tuple(s.new_velocity(id)); })
        .def("new_heading", &Simulation::new_heading)
        .def("preferred_velocity",
             [](const Simulation& s, AgentId id) { return to_tuple(s.preferred_velocity(id)); })
        .def("neighbours", &Simulation::neighbours)
        .def("goal", [](const Simulation& s, AgentId id) { return optional_point(s.goal(id)); })
        .def(
            "set_goal",
            [](Simulation& s, AgentId id, const std::optional<Point>& g) {
                s.set_goal(id, g ? std::optional<Vec2>(to_vec(*g)) : std::nullopt);
            },
            py::arg("id"), py::arg("goal"))
        .def("reached_goal", &Simulation::reached_goal)
        .def(
            "set_state",
            [](Simulation& s, AgentId id, const Point& p, double heading, const Point& v) {
                s.set_state(id, to_vec(p), heading, to_vec(v));
            },
            py::arg("id"), py::arg("position"), py::arg("heading"), py::arg("velocity"))
        .def(
            "set_preferred_velocity",
            [](Simulation& s, AgentId id, const std::optional<Point>& v) {
                s.set_preferred_velocity(id, v ? std::optional<Vec2>(to_vec(*v)) : std::nullopt);
            },
            py::arg("id"), py::arg("velocity"))
        .def("set_responsibility", &Simulation::set_responsibility)
        .def("set_max_speed", &Simulation::set_max_speed)
        .def(
            "positions",
            [](const Simulation& s) {
                return per_agent_points(s, [&](AgentId id) { return s.position(id); });
            },
            "(n, 2) float64, rows in the order of agents()")
        .def(
            "velocities",
            [](const Simulation& s) {
                return per_agent_points(s, [&](AgentId id) { return s.velocity(id); });
            },
            "(n, 2) float64, rows in the order of agents()")
        .def("headings", &headings, "(n,) float64 radians, in the order of agents()")
        .def(
            "add_obstacle",
            [](Simulation& s, const std::vector<Point>& vertices) {
                const Polygon poly = polygon_from(vertices);
                // The outline rules of a scenario's obstacles, not just the count and finiteness
                // the Simulation checks: a self-crossing obstacle has no inside to avoid.
                check_outline(poly, "", "/vertices");
                return s.add_obstacle(poly);
            },
            py::arg("vertices"), "A simple polygon in the world frame (InputError if not).")
        .def("remove_obstacle", &Simulation::remove_obstacle)
        .def("step", &Simulation::step, py::arg("dt"))
        .def("compute_velocities", &Simulation::compute_velocities, py::arg("dt"))
        .def("integrate", &Simulation::integrate, py::arg("dt"))
        .def_property_readonly("time", &Simulation::time);
}

}  // namespace matrvo::python
