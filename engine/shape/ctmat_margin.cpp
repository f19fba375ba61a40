#include "shape/ctmat_margin.hpp"

#include <stdexcept>

namespace matrvo {

Ctmat inflated(const Ctmat& ctmat, double margin) {
    if (!(margin >= 0.0) || margin > 1e300)
        throw std::invalid_argument("CTMAT margin must be >= 0");
    Ctmat out = ctmat;
    for (Circle& c : out.circles) c.r += margin;
    return out;
}

}  // namespace matrvo
