#pragma once
// The signs of the two lanes of an Eigen::Array2d as a two-bit mask, for the visibility mask of
// the tuple-pair kernel. With SSE2 one vector comparison and a movemask, on the array's register
// as it is, instead of two scalar comparisons and their shifts; the same result either way (an
// ordered comparison: false for NaN).
#include <Eigen/Core>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace matrvo {

// Bit k set when x(k) < 0.
inline unsigned lanes_negative(const Eigen::Array2d& x) {
#if defined(__SSE2__)
    return unsigned(
        _mm_movemask_pd(_mm_cmplt_pd(x.template packet<Eigen::Aligned16>(0), _mm_setzero_pd())));
#else
    return unsigned(x(0) < 0.0) | unsigned(x(1) < 0.0) << 1;
#endif
}

}  // namespace matrvo
