#include "matrvo/shape_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

#include "geometry/input_file.hpp"
#include "geometry/outline_check.hpp"
#include "matrvo/ctmat_builder.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/limits.hpp"
#include "matrvo/polygon.hpp"
#include "shape/proxies.hpp"

namespace matrvo {
namespace {

using limits::kMaxShapeCoordinate;
using limits::kMaxShapeDensity;
using limits::kMaxShapeDiameter;
using limits::kMaxShapeMass;
using limits::kMaxShapeVertices;
using limits::kMinShapeDiameter;

std::string path(int i) {
    return "/vertices/" + std::to_string(i);
}

std::string fmt(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

const char* type_name(const nlohmann::json& j) {
    return j.type_name();
}

double read_number(const nlohmann::json& j, const std::string& file, const std::string& field,
                   double max_abs) {
    // JSON has no NaN or infinity literal, but a number too large for a double parses to one.
    if (!j.is_number())
        throw InputError(file, field, std::string("expected a number, got ") + type_name(j));
    const double v = j.get<double>();
    if (!std::isfinite(v)) throw InputError(file, field, "number is not finite");
    if (std::abs(v) > max_abs)
        throw InputError(file, field,
                         "number " + fmt(v) + " is out of range (|value| <= " + fmt(max_abs) + ")");
    return v;
}

Polygon read_vertices(const nlohmann::json& j, const std::string& file) {
    if (!j.contains("vertices")) throw InputError(file, "/vertices", "missing field");
    const nlohmann::json& vs = j["vertices"];
    if (!vs.is_array())
        throw InputError(file, "/vertices",
                         std::string("expected an array of [x, y] pairs, got ") + type_name(vs));
    if (vs.size() < 3)
        throw InputError(file, "/vertices",
                         "a polygon needs at least 3 vertices, got " + std::to_string(vs.size()));
    if (vs.size() > kMaxShapeVertices)
        throw InputError(file, "/vertices",
                         "too many vertices (" + std::to_string(vs.size()) + " > " +
                             std::to_string(kMaxShapeVertices) + ")");
    Polygon poly;
    poly.reserve(vs.size());
    for (std::size_t k = 0; k < vs.size(); ++k) {
        const int i = static_cast<int>(k);
        const nlohmann::json& v = vs[k];
        if (!v.is_array() || v.size() != 2)
            throw InputError(file, path(i),
                             std::string("expected an [x, y] pair, got ") +
                                 (v.is_array() ? "an array of " + std::to_string(v.size())
                                               : std::string(type_name(v))));
        poly.emplace_back(read_number(v[0], file, path(i) + "/0", kMaxShapeCoordinate),
                          read_number(v[1], file, path(i) + "/1", kMaxShapeCoordinate));
    }
    return poly;
}

// The agent-specific checks (metres, not millimetres or kilometres) after the outline checks
// shared with obstacles.
void check_shape(const Polygon& poly, const std::string& file) {
    check_outline(poly, file, "/vertices");
    const double diam = diameter(poly);
    if (diam < kMinShapeDiameter)
        throw InputError(file, "/vertices",
                         "absurd size: diameter " + fmt(diam) + " m is below " +
                             fmt(100 * kMinShapeDiameter) + " cm (coordinates are metres)");
    if (diam > kMaxShapeDiameter)
        throw InputError(file, "/vertices",
                         "absurd size: diameter " + fmt(diam) + " m exceeds " +
                             fmt(kMaxShapeDiameter) + " m (coordinates are metres)");
}

double read_positive(const nlohmann::json& j, const char* key, const std::string& file,
                     double max_value, const char* unit) {
    const std::string field = std::string("/") + key;
    const double v = read_number(j[key], file, field, max_value);
    if (v <= 0.0)
        throw InputError(file, field,
                         std::string(key) + " must be positive, got " + fmt(v) + " " + unit);
    return v;
}

}  // namespace

ShapeDef parse_shape(const nlohmann::json& j, const std::string& file) {
    if (!j.is_object())
        throw InputError(file, "", std::string("expected a JSON object, got ") + type_name(j));
    ShapeDef def;
    if (!j.contains("name")) throw InputError(file, "/name", "missing field");
    if (!j["name"].is_string())
        throw InputError(file, "/name",
                         std::string("expected a string, got ") + type_name(j["name"]));
    def.name = j["name"].get<std::string>();
    if (def.name.empty()) throw InputError(file, "/name", "name is empty");
    if (std::any_of(def.name.begin(), def.name.end(),
                    [](unsigned char c) { return c < 0x20 || c == 0x7f; }))
        throw InputError(file, "/name", "name contains control characters");

    Polygon poly = read_vertices(j, file);
    check_shape(poly, file);
    if (signed_area(poly) < 0.0) std::reverse(poly.begin(), poly.end());
    def.vertices = std::move(poly);

    const bool has_mass = j.contains("mass") && !j["mass"].is_null();
    const bool has_density = j.contains("density") && !j["density"].is_null();
    if (has_mass && has_density)
        throw InputError(file, "/density", "give either mass or density, not both");
    if (has_mass) def.mass = read_positive(j, "mass", file, kMaxShapeMass, "kg");
    if (has_density) {
        def.density = read_positive(j, "density", file, kMaxShapeDensity, "kg/m^2");
        def.mass = def.density * area(def.vertices);
    }
    return def;
}

ShapeDef load_shape_file(const std::filesystem::path& file) {
    const std::string name = file.string();
    const std::string text = read_input_file(file);
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        // e.what() reads "[json.exception.parse_error.101] parse error at line 3, column 5: ..."
        // (or out_of_range.406 for a number too large for a double); keep the part after the
        // bracketed id.
        std::string msg = e.what();
        if (const auto p = msg.find("] "); p != std::string::npos) msg = msg.substr(p + 2);
        throw InputError(name, "", "not valid JSON: " + msg);
    }
    return parse_shape(j, name);
}

ShapeModel make_shape_model(const ShapeDef& def, const CtmatOptions& options) {
    ShapeModel m;
    m.name = def.name;
    m.outline = def.vertices;
    if (signed_area(m.outline) < 0.0) std::reverse(m.outline.begin(), m.outline.end());
    m.area = area(m.outline);
    m.mass = def.mass > 0.0 ? def.mass : def.density * m.area;
    m.ctmat = build_ctmat(m.outline, options);
    m.disc = min_enclosing_disc(m.outline);
    m.ellipse = min_enclosing_ellipse(m.outline);
    return m;
}

}  // namespace matrvo
