// libFuzzer target: shape JSON -> validated outline -> CTMAT (docs/fuzzing.md).
// Oracle: the union of the CTMAT tuples contains the outline (Theorem 1): every vertex, and
// samples along every edge, lie inside; the exact boundary check agrees. Bad input must be
// refused with InputError; any other exception, a sanitizer report or a violated containment is
// a crash.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "matrvo/ctmat_measure.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/shape_file.hpp"
#include "matrvo/tuple.hpp"

namespace {

// Containment tolerance: the construction is exact up to rounding of metre-scale coordinates.
constexpr double kTol = 1e-7;
constexpr int kEdgeSamples = 16;

bool inside_union(const std::vector<matrvo::Tuple>& tuples, const matrvo::Vec2& p) {
    for (const matrvo::Tuple& t : tuples)
        if (matrvo::tuple_contains(t, p, kTol)) return true;
    return false;
}

void check_containment(const matrvo::ShapeModel& m) {
    const std::vector<matrvo::Tuple> tuples = matrvo::ctmat_tuples(m.ctmat);
    if (tuples.empty()) __builtin_trap();
    const std::size_t n = m.outline.size();
    for (std::size_t i = 0; i < n; ++i) {
        const matrvo::Vec2& a = m.outline[i];
        const matrvo::Vec2& b = m.outline[(i + 1) % n];
        for (int k = 0; k < kEdgeSamples; ++k)
            if (!inside_union(tuples, a + (b - a) * (double(k) / kEdgeSamples))) __builtin_trap();
    }
    if (!matrvo::ctmat_covers_boundary(m.ctmat, m.outline, kTol)) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded()) return 0;  // not JSON: the file loader's job, not this target's
    matrvo::ShapeDef def;
    try {
        def = matrvo::parse_shape(j, "fuzz.json");
    } catch (const matrvo::InputError&) {
        return 0;
    }
    // The Gamma threshold of the CLI's --phi, chosen from the input size. --max-tuples is left
    // at 0: merging tuples down to a cap costs seconds per input under the sanitizers.
    matrvo::CtmatOptions options;
    options.phi = 0.25 + 0.25 * static_cast<double>(size % 7);
    check_containment(matrvo::make_shape_model(def, options));
    return 0;
}
