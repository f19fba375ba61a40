#pragma once
// Agent outline files (assets/shapes/*.json). Minimal form: {"name": "car", "vertices": [[x, y],
// ...]} in metres, local frame, x forward; optional "mass" (kg) or "density" (kg/m^2).
// Errors are InputError naming the file, the field (/vertices/3) and the reason.
#include <filesystem>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "matrvo/shape_model.hpp"

namespace matrvo {

struct ShapeDef {
    std::string name;
    Polygon vertices;   // validated, counter-clockwise (clockwise input is reversed)
    double mass = 0.0;  // kg; 0 when neither mass nor density is given
    double density = 0.0;
};

ShapeDef parse_shape(const nlohmann::json& j, const std::string& file_for_errors);
ShapeDef load_shape_file(const std::filesystem::path& file);

// Outline + CTMAT + disc + ellipse.
ShapeModel make_shape_model(const ShapeDef& def, const CtmatOptions& options = {});

}  // namespace matrvo
