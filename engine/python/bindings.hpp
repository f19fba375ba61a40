#pragma once
// The parts of the `matrvo` Python module, one per concept, registered by module.cpp. Shared
// conversions between Python values and engine types live here too, so that every part reads
// points and writes arrays the same way.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "matrvo/types.hpp"

namespace matrvo::python {

namespace py = pybind11;

void bind_errors(py::module_& m);      // errors.cpp: matrvo.InputError
void bind_shapes(py::module_& m);      // shapes.cpp: Shape, load_shape
void bind_simulation(py::module_& m);  // simulation.cpp: SimParams, AgentId, Simulation
void bind_scenario(py::module_& m);    // scenario.cpp: Scenario, load/run/audit

// A point as Python passes it: any sequence of two numbers ((x, y), [x, y], a numpy row).
using Point = std::array<double, 2>;
inline Vec2 to_vec(const Point& p) {
    return Vec2(p[0], p[1]);
}
inline py::tuple to_tuple(const Vec2& v) {
    return py::make_tuple(v.x(), v.y());
}

// An (n, 2) float64 array of points.
py::array_t<double> points_array(const std::vector<Vec2>& points);

// A JSON document as plain Python values (dict, list, int, float, str, bool, None), so that the
// dicts the module returns are built exactly like the CLI's --json documents.
py::object to_python(const nlohmann::json& j);

}  // namespace matrvo::python
