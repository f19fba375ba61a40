// matrvo.Scenario, load_scenario, run_scenario, audit_scenario: a scenario file run or audited
// the way `sandbox run` / `sandbox audit` do it, the result the same document as their --json
// (docs/python.md lists the keys). The documents are built here rather than shared with the
// CLI, which is not part of the library.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <string>

#include "bindings.hpp"
#include "geometry/input_file.hpp"
#include "matrvo/audit.hpp"
#include "matrvo/limits.hpp"
#include "matrvo/report_json.hpp"
#include "matrvo/scenario.hpp"
#include "matrvo/world.hpp"

namespace matrvo::python {
namespace {

namespace fs = std::filesystem;

// What matrvo.Scenario holds (shared, so that the Python object can be passed around freely).
struct ScenarioHandle {
    LoadedScenario loaded;
};

using json = nlohmann::json;

std::shared_ptr<ScenarioHandle> load(const fs::path& file, std::optional<std::uint64_t> seed,
                                     std::optional<bool> liveness,
                                     const std::optional<fs::path>& shapes_dir) {
    Scenario s = parse_scenario(read_input_file(file), file.string());
    if (seed) s.seed = *seed;
    if (liveness) s.params.liveness.enabled = *liveness;
    const fs::path fallback = shapes_dir.value_or(fs::path(MATRVO_DEFAULT_SHAPES_DIR));
    return std::make_shared<ScenarioHandle>(ScenarioHandle{prepare_scenario(s, file, fallback)});
}

// The ranges of the CLI's --steps and --threads, worded like its messages.
void check_range(const char* name, long long v, long long lo, long long hi) {
    if (v < lo || v > hi)
        throw std::invalid_argument(std::string(name) + ": " + std::to_string(v) +
                                    " is out of range (" + std::to_string(lo) + ".." +
                                    std::to_string(hi) + ")");
}

int steps_of(const LoadedScenario& sc, std::optional<int> steps) {
    if (!steps) return sc.scenario.steps();
    check_range("steps", *steps, 1, limits::kMaxSteps);
    return *steps;
}

// `sandbox run`: the scenario's steps, or until every agent is at its goal at once.
py::object run(const ScenarioHandle& h, const std::optional<std::string>& method_arg,
               std::optional<int> steps_arg, int threads) {
    const LoadedScenario& sc = h.loaded;
    Method method = sc.scenario.params.method;
    if (method_arg) {
        const auto m = parse_method(*method_arg);
        if (!m)
            throw std::invalid_argument("method: unknown method '" + *method_arg + "' (expected " +
                                        method_names() + ")");
        method = *m;
    }
    check_range("threads", threads, 1, limits::kMaxThreads);
    const int steps = steps_of(sc, steps_arg);
    json doc;
    {
        py::gil_scoped_release unlocked;  // the run touches no Python object
        World world(sc, WorldOptions{method, threads});
        for (int t = 0; t < steps && world.agents_at_goal() != world.agent_count(); ++t)
            world.step();
        doc = run_json(sc, world, threads);
    }
    return to_python(doc);
}

std::vector<Method> methods_from(const std::vector<std::string>& names) {
    if (names.empty()) throw std::invalid_argument("methods: empty list");
    std::vector<Method> out;
    for (const std::string& n : names) {
        const auto m = parse_method(n);
        if (!m)
            throw std::invalid_argument("methods: unknown method '" + n + "' (expected " +
                                        method_names() + ")");
        out.push_back(*m);
    }
    return out;
}

py::object audit(const ScenarioHandle& h, const std::vector<std::string>& method_names_arg,
                 std::optional<int> steps_arg, int threads) {
    const std::vector<Method> methods = methods_from(method_names_arg);
    check_range("threads", threads, 1, limits::kMaxThreads);
    const int steps = steps_of(h.loaded, steps_arg);
    json doc;
    {
        py::gil_scoped_release unlocked;
        std::vector<AuditResult> results;
        for (Method m : methods) results.push_back(run_audit(h.loaded, m, steps, threads));
        doc = audit_json(h.loaded, results);
    }
    return to_python(doc);
}

py::dict agent_dict(const ScenarioAgent& a) {
    py::dict d;
    d["shape"] = a.shape;
    d["position"] = to_tuple(a.position);
    d["heading"] = a.heading;
    d["goal"] = a.goal ? py::object(to_tuple(*a.goal)) : py::object(py::none());
    py::list via;
    for (const Vec2& v : a.via) via.append(to_tuple(v));
    d["via"] = via;
    return d;
}

// The CLI's default method list of `sandbox audit`.
const std::vector<std::string> kAuditMethods{"orca", "ervo", "matrvo"};

}  // namespace

void bind_scenario(py::module_& m) {
    py::class_<ScenarioHandle, std::shared_ptr<ScenarioHandle>>(
        m, "Scenario", "A validated scenario: its shapes resolved and its generators expanded")
        .def_property_readonly("file", [](const ScenarioHandle& h) { return h.loaded.file; })
        .def_property_readonly("name",
                               [](const ScenarioHandle& h) { return h.loaded.scenario.name; })
        .def_property_readonly(
            "description", [](const ScenarioHandle& h) { return h.loaded.scenario.description; })
        .def_property_readonly("params",
                               [](const ScenarioHandle& h) { return h.loaded.scenario.params; })
        .def_property_readonly("time_step",
                               [](const ScenarioHandle& h) { return h.loaded.scenario.time_step; })
        .def_property_readonly(
            "steps", [](const ScenarioHandle& h) { return h.loaded.scenario.steps(); },
            "ticks of a full run (max_steps, or duration / time_step)")
        .def_property_readonly("seed",
                               [](const ScenarioHandle& h) { return h.loaded.scenario.seed; })
        .def_property_readonly(
            "shapes",
            [](const ScenarioHandle& h) {
                py::dict d;
                for (const auto& [name, s] : h.loaded.shapes)
                    d[py::str(name)] = std::const_pointer_cast<ShapeModel>(s);
                return d;
            },
            "{name: Shape} of every shape the scenario names")
        .def_property_readonly(
            "agents",
            [](const ScenarioHandle& h) {
                py::list out;
                for (const ScenarioAgent& a : h.loaded.agents) out.append(agent_dict(a));
                return out;
            },
            "every agent (explicit, then generated): shape, position, heading, goal, via")
        .def("__len__", [](const ScenarioHandle& h) { return h.loaded.agents.size(); })
        .def("__repr__", [](const ScenarioHandle& h) {
            return "<matrvo.Scenario '" + h.loaded.scenario.name +
                   "': " + std::to_string(h.loaded.agents.size()) + " agents>";
        });

    m.def("load_scenario", &load, py::arg("file"), py::kw_only(), py::arg("seed") = py::none(),
          py::arg("liveness") = py::none(), py::arg("shapes_dir") = py::none(),
          "Reads and validates a scenario file (InputError naming the file, JSON path and "
          "reason). seed and liveness override the file's, as `sandbox run --seed / --liveness`; "
          "shapes_dir is searched last for the shapes it names.");

    const auto from_file = [](const fs::path& file) { return load(file, {}, {}, {}); };
    m.def("run_scenario", &run, py::arg("scenario"), py::kw_only(), py::arg("method") = py::none(),
          py::arg("steps") = py::none(), py::arg("threads") = 1,
          "Runs the Box2D world like `sandbox run`; returns the dict of its --json.");
    m.def(
        "run_scenario",
        [from_file](const fs::path& file, const std::optional<std::string>& method,
                    std::optional<int> steps,
                    int threads) { return run(*from_file(file), method, steps, threads); },
        py::arg("scenario"), py::kw_only(), py::arg("method") = py::none(),
        py::arg("steps") = py::none(), py::arg("threads") = 1);
    m.def("audit_scenario", &audit, py::arg("scenario"), py::kw_only(),
          py::arg("methods") = kAuditMethods, py::arg("steps") = py::none(), py::arg("threads") = 1,
          "The false-positive audit like `sandbox audit`; returns the dict of its --json.");
    m.def(
        "audit_scenario",
        [from_file](const fs::path& file, const std::vector<std::string>& methods,
                    std::optional<int> steps,
                    int threads) { return audit(*from_file(file), methods, steps, threads); },
        py::arg("scenario"), py::kw_only(), py::arg("methods") = kAuditMethods,
        py::arg("steps") = py::none(), py::arg("threads") = 1);
}

}  // namespace matrvo::python
