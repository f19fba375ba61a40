// matrvo.Shape: an outline validated by the engine's own shape-file rules (the same InputError
// messages as a shape file, with <input> for the file), its CTMAT, disc and ellipse, and the
// area ratios of `sandbox ctmat`.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <numbers>
#include <string>

#include "bindings.hpp"
#include "matrvo/ctmat_measure.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/limits.hpp"
#include "matrvo/polygon.hpp"
#include "matrvo/shape_file.hpp"

namespace matrvo::python {
namespace {

using Vertices = std::vector<std::vector<double>>;

// The vertex list as the JSON a shape file would hold, so that parse_shape applies every check
// and words every message exactly as it does for a file.
nlohmann::json shape_json(const Vertices& vertices, const std::string& name,
                          std::optional<double> mass, std::optional<double> density) {
    nlohmann::json j{{"name", name}, {"vertices", nlohmann::json::array()}};
    for (const auto& v : vertices) j["vertices"].push_back(v);
    if (mass) j["mass"] = *mass;
    if (density) j["density"] = *density;
    return j;
}

// The ranges of `sandbox ctmat --phi / --max-tuples / --spacing`, so that no build runs for
// minutes on a spacing far finer than the outline needs.
CtmatOptions ctmat_options(const ShapeDef& def, const std::string& file, double phi, int max_tuples,
                           double sample_spacing) {
    if (!std::isfinite(phi) || phi <= 0.0) throw InputError(file, "phi", "must be > 0 and finite");
    if (max_tuples < 0 || max_tuples > limits::kMaxTuples)
        throw InputError(file, "max_tuples", "must be in 0.." + std::to_string(limits::kMaxTuples));
    if (!std::isfinite(sample_spacing) || sample_spacing < 0.0 ||
        sample_spacing > limits::kMaxShapeDiameter)
        throw InputError(file, "sample_spacing",
                         "must be in [0, " + std::to_string(limits::kMaxShapeDiameter) + "] m");
    if (sample_spacing > 0.0 &&
        perimeter(def.vertices) / sample_spacing > limits::kMaxBoundarySamples)
        throw InputError(file, "sample_spacing",
                         "gives more than " + std::to_string(limits::kMaxBoundarySamples) +
                             " boundary samples; use at least " +
                             std::to_string(perimeter(def.vertices) / limits::kMaxBoundarySamples) +
                             " m");
    CtmatOptions o;
    o.phi = phi;
    o.max_tuples = max_tuples;
    o.sample_spacing = sample_spacing;
    return o;
}

std::shared_ptr<ShapeModel> model(const ShapeDef& def, const std::string& file, double phi,
                                  int max_tuples, double sample_spacing) {
    const CtmatOptions o = ctmat_options(def, file, phi, max_tuples, sample_spacing);
    py::gil_scoped_release unlocked;  // the CTMAT build touches no Python object
    return std::make_shared<ShapeModel>(make_shape_model(def, o));
}

// Proxy area / outline area, as `sandbox ctmat` reports them (1.0 would be exact).
nlohmann::json area_ratio(const ShapeModel& m) {
    return {{"ctmat", ctmat_area(m.ctmat) / m.area},
            {"disc", std::numbers::pi * m.disc.r * m.disc.r / m.area},
            {"ellipse", std::numbers::pi * m.ellipse.a * m.ellipse.b / m.area}};
}

// One entry of `sandbox ctmat --json`'s "shapes" list, without the timing (build_ms).
nlohmann::json shape_dict(const ShapeModel& m) {
    nlohmann::json polygon = nlohmann::json::array(), circles = nlohmann::json::array(),
                   tuples = nlohmann::json::array();
    for (const Vec2& v : m.outline) polygon.push_back({v.x(), v.y()});
    for (const Circle& c : m.ctmat.circles)
        circles.push_back({{"x", c.c.x()}, {"y", c.c.y()}, {"r", c.r}});
    for (const TupleIndex& t : m.ctmat.tuples) tuples.push_back({t.i, t.j});
    return {{"name", m.name},
            {"polygon", polygon},
            {"circles", circles},
            {"tuples", tuples},
            {"area", m.area},
            {"mass", m.mass},
            {"area_ratio", area_ratio(m)},
            {"disc", {{"x", m.disc.c.x()}, {"y", m.disc.c.y()}, {"r", m.disc.r}}},
            {"ellipse",
             {{"x", m.ellipse.c.x()},
              {"y", m.ellipse.c.y()},
              {"a", m.ellipse.a},
              {"b", m.ellipse.b},
              {"angle", m.ellipse.angle}}}};
}

py::array_t<double> circles_array(const Ctmat& c) {
    py::array_t<double> out({static_cast<py::ssize_t>(c.circles.size()), py::ssize_t{3}});
    auto w = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < c.circles.size(); ++i) {
        const auto k = static_cast<py::ssize_t>(i);
        w(k, 0) = c.circles[i].c.x();
        w(k, 1) = c.circles[i].c.y();
        w(k, 2) = c.circles[i].r;
    }
    return out;
}

py::array_t<int> tuples_array(const Ctmat& c) {
    py::array_t<int> out({static_cast<py::ssize_t>(c.tuples.size()), py::ssize_t{2}});
    auto w = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < c.tuples.size(); ++i) {
        const auto k = static_cast<py::ssize_t>(i);
        w(k, 0) = c.tuples[i].i;
        w(k, 1) = c.tuples[i].j;
    }
    return out;
}

}  // namespace

void bind_shapes(py::module_& m) {
    py::class_<ShapeModel, std::shared_ptr<ShapeModel>>(
        m, "Shape",
        "An agent outline (metres, local frame, x forward) with its CTMAT, minimum enclosing "
        "disc and ellipse. Immutable.")
        .def(py::init([](const Vertices& vertices, const std::string& name,
                         std::optional<double> mass, std::optional<double> density, double phi,
                         int max_tuples, double sample_spacing) {
                 const ShapeDef def = parse_shape(shape_json(vertices, name, mass, density), "");
                 return model(def, "", phi, max_tuples, sample_spacing);
             }),
             py::arg("vertices"), py::arg("name") = "shape", py::arg("mass") = py::none(),
             py::arg("density") = py::none(), py::arg("phi") = CtmatOptions{}.phi,
             py::arg("max_tuples") = CtmatOptions{}.max_tuples,
             py::arg("sample_spacing") = CtmatOptions{}.sample_spacing,
             "Validates the vertices like a shape file (InputError on failure) and builds the "
             "CTMAT.")
        .def_readonly("name", &ShapeModel::name)
        .def_property_readonly(
            "outline", [](const ShapeModel& s) { return points_array(s.outline); },
            "(n, 2) float64, counter-clockwise")
        .def_readonly("area", &ShapeModel::area, "m^2")
        .def_readonly("mass", &ShapeModel::mass, "kg (0 when neither mass nor density was given)")
        .def_property_readonly(
            "circles", [](const ShapeModel& s) { return circles_array(s.ctmat); },
            "(k, 3) float64: x, y, r of the medial circles")
        .def_property_readonly(
            "tuples", [](const ShapeModel& s) { return tuples_array(s.ctmat); },
            "(t, 2) int: circle indices of each tuple (i == j: one circle)")
        .def_property_readonly(
            "disc",
            [](const ShapeModel& s) {
                return py::make_tuple(s.disc.c.x(), s.disc.c.y(), s.disc.r);
            },
            "(x, y, r) of the minimum enclosing disc")
        .def_property_readonly(
            "ellipse",
            [](const ShapeModel& s) {
                const Ellipse& e = s.ellipse;
                return py::make_tuple(e.c.x(), e.c.y(), e.a, e.b, e.angle);
            },
            "(x, y, a, b, angle) of the minimum enclosing ellipse")
        .def_property_readonly(
            "ctmat_area", [](const ShapeModel& s) { return ctmat_area(s.ctmat); },
            "area of the union of the tuples, m^2")
        .def_property_readonly(
            "area_ratio", [](const ShapeModel& s) { return to_python(area_ratio(s)); },
            "{'ctmat', 'disc', 'ellipse'}: proxy area / outline area")
        .def(
            "covers_boundary",
            [](const ShapeModel& s, double tol) {
                return ctmat_covers_boundary(s.ctmat, s.outline, tol);
            },
            py::arg("tol") = 0.0, "Whether the tuples' union contains the outline (Theorem 1).")
        .def(
            "to_dict", [](const ShapeModel& s) { return to_python(shape_dict(s)); },
            "The entry of `sandbox ctmat --json` for this shape (without build_ms).")
        .def("__repr__", [](const ShapeModel& s) {
            return "<matrvo.Shape '" + s.name + "': " + std::to_string(s.outline.size()) +
                   " vertices, " + std::to_string(s.ctmat.tuples.size()) + " tuples>";
        });

    m.def(
        "load_shape",
        [](const std::filesystem::path& file, double phi, int max_tuples, double sample_spacing) {
            const ShapeDef def = load_shape_file(file);
            return model(def, file.string(), phi, max_tuples, sample_spacing);
        },
        py::arg("file"), py::arg("phi") = CtmatOptions{}.phi,
        py::arg("max_tuples") = CtmatOptions{}.max_tuples,
        py::arg("sample_spacing") = CtmatOptions{}.sample_spacing,
        "A shape file (assets/shapes/*.json); InputError naming the file, field and reason.");
}

}  // namespace matrvo::python
