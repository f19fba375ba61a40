// point_segment_distance and segment_segment_distance against hand-computed answers and against
// a brute force over sampled points of the segments.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "geometry/segment_distance.hpp"

namespace matrvo {
namespace {

TEST(SegmentDistance, KnownAnswers) {
    const Vec2 o(0, 0), x(2, 0);
    EXPECT_DOUBLE_EQ(point_segment_distance(Vec2(1, 3), o, x), 3.0);   // foot inside
    EXPECT_DOUBLE_EQ(point_segment_distance(Vec2(5, 4), o, x), 5.0);   // past the end: 3-4-5
    EXPECT_DOUBLE_EQ(point_segment_distance(Vec2(-3, 4), o, o), 5.0);  // a point segment
    EXPECT_DOUBLE_EQ(segment_segment_distance(o, x, Vec2(1, -1), Vec2(1, 1)), 0.0);   // crossing
    EXPECT_DOUBLE_EQ(segment_segment_distance(o, x, Vec2(1, 0), Vec2(1, 1)), 0.0);    // touching
    EXPECT_DOUBLE_EQ(segment_segment_distance(o, x, Vec2(0.5, 1), Vec2(3, 1)), 1.0);  // parallel
    EXPECT_DOUBLE_EQ(segment_segment_distance(o, x, Vec2(5, 4), Vec2(9, 4)), 5.0);    // end to end
    EXPECT_DOUBLE_EQ(segment_segment_distance(o, x, Vec2(3, -1), Vec2(3, 1)), 1.0);   // T, apart
}

TEST(SegmentDistance, AgreesWithSampledSegments) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    constexpr int kSamples = 400;
    for (int n = 0; n < 300; ++n) {
        const Vec2 a0(u(rng), u(rng)), a1(u(rng), u(rng)), b0(u(rng), u(rng)), b1(u(rng), u(rng));
        double sampled = std::numeric_limits<double>::infinity(), sampled_point = sampled;
        for (int i = 0; i <= kSamples; ++i) {
            const Vec2 p = a0 + (a1 - a0) * (double(i) / kSamples);
            sampled_point =
                std::min(sampled_point, (b0 + (b1 - b0) * (double(i) / kSamples) - a0).norm());
            for (int j = 0; j <= kSamples; ++j)
                sampled = std::min(sampled, (b0 + (b1 - b0) * (double(j) / kSamples) - p).norm());
        }
        const double step = ((a1 - a0).norm() + (b1 - b0).norm()) / kSamples;
        const double d = segment_segment_distance(a0, a1, b0, b1);
        EXPECT_LE(d, sampled + 1e-12) << n;
        EXPECT_GE(d, sampled - step) << n;
        EXPECT_NEAR(d, segment_segment_distance(b1, b0, a1, a0), 1e-12) << n;  // symmetric
        const double dp = point_segment_distance(a0, b0, b1);
        EXPECT_LE(dp, sampled_point + 1e-12) << n;
        EXPECT_GE(dp, sampled_point - (b1 - b0).norm() / kSamples) << n;
    }
}

}  // namespace
}  // namespace matrvo
