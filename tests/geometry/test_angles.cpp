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

TEST(WrapPi, InRangeAnglesComeBackUnchanged) {
    // The remainder is exact: no rounding for an angle already in [-pi, pi].
    for (const double a : {0.0, 0.1, -0.1, 1e-300, -3.0, 3.14159, kPi, -kPi})
        EXPECT_EQ(wrap_pi(a), a) << a;
}

TEST(WrapPi, KnownAnswers) {
    EXPECT_NEAR(wrap_pi(kTwoPi + 0.5), 0.5, 1e-15);
    EXPECT_NEAR(wrap_pi(-kTwoPi - 0.5), -0.5, 1e-15);
    EXPECT_NEAR(wrap_pi(1.5 * kPi), -0.5 * kPi, 1e-15);
    EXPECT_NEAR(wrap_pi(-1.5 * kPi), 0.5 * kPi, 1e-15);
    EXPECT_NEAR(std::abs(wrap_pi(3.0 * kPi)), kPi, 1e-15);
}

TEST(WrapPi, AgreesWithLongDoubleReductionAndStaysInRange) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1e3, 1e3);
    for (int i = 0; i < 20000; ++i) {
        const double a = u(rng);
        const double w = wrap_pi(a);
        ASSERT_LE(std::abs(w), kPi) << a;
        const long double k =
            std::round((static_cast<long double>(a) - w) / static_cast<long double>(kTwoPi));
        // a - w is a whole number of (double) 2 pi turns, to the precision of a.
        EXPECT_NEAR(static_cast<double>(a - w - k * static_cast<long double>(kTwoPi)), 0.0, 1e-12)
            << a;
    }
}

TEST(Wrap2Pi, KnownAnswersAndRange) {
    EXPECT_EQ(wrap_2pi(0.0), 0.0);
    EXPECT_NEAR(wrap_2pi(-0.5), kTwoPi - 0.5, 1e-15);
    EXPECT_NEAR(wrap_2pi(kTwoPi + 0.25), 0.25, 1e-15);
    // Just below zero the sum rounds to 2 pi itself, which is outside [0, 2 pi): it becomes 0.
    EXPECT_EQ(wrap_2pi(-1e-17), 0.0);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-100.0, 100.0);
    for (int i = 0; i < 10000; ++i) {
        const double w = wrap_2pi(u(rng));
        ASSERT_GE(w, 0.0);
        ASSERT_LT(w, kTwoPi);
    }
}
