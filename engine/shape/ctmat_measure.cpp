#include "matrvo/ctmat_measure.hpp"

namespace matrvo {

std::vector<Tuple> ctmat_tuples(const Ctmat& ctmat) {
    std::vector<Tuple> out;
    out.reserve(ctmat.tuples.size());
    for (const TupleIndex& t : ctmat.tuples)
        out.push_back(Tuple{ctmat.circles[t.i], ctmat.circles[t.j]});
    return out;
}

double ctmat_area(const Ctmat& ctmat) {
    return tuples_union_area(ctmat_tuples(ctmat), 4096);
}

bool ctmat_covers_boundary(const Ctmat& ctmat, const Polygon& outline, double tol) {
    return tuples_cover_boundary(ctmat_tuples(ctmat), outline, tol);
}

}  // namespace matrvo
