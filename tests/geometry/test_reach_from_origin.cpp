// reach_from_origin: known answers by hand, and containment of the disc's points checked
// against the disc about the origin it names.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "matrvo/types.hpp"

namespace matrvo {
namespace {

TEST(ReachFromOrigin, KnownAnswersAndEveryPointOfTheDiscWithin) {
    EXPECT_DOUBLE_EQ(reach_from_origin(Circle{Vec2(3, 4), 1.0}), 6.0);    // |(3, 4)| = 5, + 1
    EXPECT_DOUBLE_EQ(reach_from_origin(Circle{Vec2::Zero(), 2.5}), 2.5);  // centred
    const Circle d{Vec2(-1.5, 0.8), 0.7};
    const double reach = reach_from_origin(d);
    double farthest = 0.0;
    for (int k = 0; k < 3600; ++k) {
        const double a = 2.0 * std::numbers::pi * k / 3600;
        farthest = std::max(farthest, (d.c + d.r * Vec2(std::cos(a), std::sin(a))).norm());
    }
    EXPECT_LE(farthest, reach + 1e-12);
    EXPECT_NEAR(farthest, reach, 1e-6);  // and no larger than needed
}

}  // namespace
}  // namespace matrvo
