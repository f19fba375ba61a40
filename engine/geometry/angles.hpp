#pragma once
// Angles: the one home of pi and of the angle utilities every layer uses.
#include <algorithm>
#include <cmath>
#include <numbers>

namespace matrvo {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The angle in [-pi, pi] equal to `a` modulo 2 pi, computed exactly (IEEE remainder: no rounding
// at all, so an angle already in range comes back unchanged, bit for bit).
inline double wrap_pi(double a) {
    return std::remainder(a, kTwoPi);
}

// The angle in [0, 2 pi) equal to `a` modulo 2 pi (one rounding, for negative input).
inline double wrap_2pi(double a) {
    a = std::fmod(a, kTwoPi);
    if (a < 0.0) a += kTwoPi;
    return a >= kTwoPi ? 0.0 : a;
}

// The bin of an angle when [0, 2 pi) is cut into `bins` bins of width `bin` (bins * bin >= 2 pi):
// the angle is reduced into [0, 2 pi) exactly (fmod), and a reduced angle that rounds up to
// 2 pi falls into the last bin.
inline int angle_bin(double angle, double bin, int bins) {
    double a = std::fmod(angle, kTwoPi);
    if (a < 0.0) a += kTwoPi;
    return std::clamp(static_cast<int>(a / bin), 0, bins - 1);
}

}  // namespace matrvo
