// lanes_negative: the sign bits of an Eigen::Array2d against the plain comparisons, for every
// pair of a set of values that includes zeros of both signs, infinities and NaN.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "geometry/lane_mask.hpp"

namespace matrvo {
namespace {

TEST(LaneMask, BitKIsSetExactlyWhenLaneKIsBelowZero) {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<double> values{-2.5, -1e-300, -0.0, 0.0, 1e-300, 3.0, -inf, inf, nan};
    for (const double a : values)
        for (const double b : values) {
            const Eigen::Array2d x(a, b);
            const unsigned expected = (a < 0.0 ? 1u : 0u) | (b < 0.0 ? 2u : 0u);
            EXPECT_EQ(lanes_negative(x), expected) << a << " " << b;
        }
    EXPECT_EQ(lanes_negative(Eigen::Array2d(-1.0, 2.0)), 1u);  // by hand: lane 0 only
    EXPECT_EQ(lanes_negative(Eigen::Array2d(1.0, -2.0)), 2u);
    EXPECT_EQ(lanes_negative(Eigen::Array2d(-0.0, nan)),
              0u);  // -0 is not below 0; NaN is unordered
}

}  // namespace
}  // namespace matrvo
