// First version: a single enclosing circle (tuple [0, 0]); replaced by the full pipeline.
#include "shape/ctmat_builder.hpp"

#include "shape/proxies.hpp"

namespace matrvo {

Ctmat build_ctmat(const Polygon& outline, const CtmatOptions& /*options*/) {
    Ctmat out;
    out.circles.push_back(min_enclosing_disc(outline));
    out.tuples.push_back({0, 0});
    return out;
}

}  // namespace matrvo
