// The `matrvo` Python module: shapes and CTMAT, the steering Simulation, and scenario runs and
// audits returning the same documents as `sandbox run --json` / `sandbox audit --json`
// (docs/python.md).
#include "bindings.hpp"

namespace matrvo::python {

py::array_t<double> points_array(const std::vector<Vec2>& points) {
    py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
    auto w = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto k = static_cast<py::ssize_t>(i);
        w(k, 0) = points[i].x();
        w(k, 1) = points[i].y();
    }
    return out;
}

py::object to_python(const nlohmann::json& j) {
    using T = nlohmann::json::value_t;
    switch (j.type()) {
        case T::null:
            return py::none();
        case T::boolean:
            return py::bool_(j.get<bool>());
        case T::number_integer:
            return py::int_(j.get<std::int64_t>());
        case T::number_unsigned:
            return py::int_(j.get<std::uint64_t>());
        case T::number_float:
            return py::float_(j.get<double>());
        case T::string:
            return py::str(j.get_ref<const std::string&>());
        case T::array: {
            py::list out;
            for (const auto& v : j) out.append(to_python(v));
            return out;
        }
        case T::object: {
            py::dict out;
            for (const auto& [k, v] : j.items()) out[py::str(k)] = to_python(v);
            return out;
        }
        default:
            throw std::invalid_argument("to_python: unsupported JSON value");
    }
}

}  // namespace matrvo::python

PYBIND11_MODULE(matrvo, m) {
    m.doc() =
        "Reciprocal collision avoidance between agents of any 2D outline: CTMAT shapes, the "
        "steering Simulation, and scenario runs and audits (docs/python.md).";
    using namespace matrvo::python;
    bind_errors(m);
    bind_shapes(m);
    bind_simulation(m);
    bind_scenario(m);
}
