#include "geometry/angles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace matrvo;

TEST(AngleBin, KnownBins) {
    const int bins = 72;
    const double bin = kPi / 36.0;  // 5 degrees
    EXPECT_EQ(angle_bin(0.0, bin, bins), 0);
    EXPECT_EQ(angle_bin(1.5 * bin, bin, bins), 1);
    EXPECT_EQ(angle_bin(-0.5 * bin, bin, bins), 71);  // -2.5 degrees is 357.5
    EXPECT_EQ(angle_bin(kPi, bin, bins), 36);
    EXPECT_EQ(angle_bin(6.0 * kTwoPi + 10.5 * bin, bin, bins), 10);
    // Reduced into [0, 2 pi) an angle just below zero rounds up to 2 pi: the last bin, not
    // one past it.
    EXPECT_EQ(angle_bin(-1e-17, bin, bins), 71);
}

TEST(AngleBin, UnevenLastBinTakesTheRest) {
    // 7 bins of 1 rad cover [0, 7) > 2 pi: 6.2 rad is in bin 6.
    EXPECT_EQ(angle_bin(6.2, 1.0, 7), 6);
    EXPECT_EQ(angle_bin(-0.1, 1.0, 7), 6);
}

TEST(AngleBin, AgreesWithLongDoubleReduction) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-50.0, 50.0);
    const int bins = 36;
    const double bin = kTwoPi / bins;
    int checked = 0;
    for (int i = 0; i < 20000; ++i) {
        const double a = u(rng);
        long double r = std::fmod(static_cast<long double>(a), static_cast<long double>(kTwoPi));
        if (r < 0) r += static_cast<long double>(kTwoPi);
        const long double k = r / static_cast<long double>(bin);
        // Skip angles within rounding of a bin edge, where either neighbour is right.
        if (std::abs(k - std::round(k)) < 1e-9L) continue;
        EXPECT_EQ(angle_bin(a, bin, bins), static_cast<int>(k) % bins) << a;
        ++checked;
    }
    EXPECT_GT(checked, 19000);
}
