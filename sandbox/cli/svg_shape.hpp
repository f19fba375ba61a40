#pragma once
// One shape's picture for `sandbox ctmat --svg`: the outline, its CTMAT tuples (hulls), the
// medial circles, the minimum enclosing disc and ellipse, and a legend with the area ratios.
#include <string>

#include "matrvo/shape_model.hpp"

namespace matrvo::cli {

struct AreaRatios {
    double ctmat = 0.0;
    double disc = 0.0;
    double ellipse = 0.0;
};

std::string shape_svg(const ShapeModel& model, const AreaRatios& ratios);

}  // namespace matrvo::cli
