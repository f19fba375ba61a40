#pragma once
// The steering methods. They share the neighbour search, the linear program and every parameter;
// only the agent representation used to build the velocity constraints differs:
//   orca   - the minimum enclosing disc (van den Berg et al., ORCA),
//   ervo   - the minimum enclosing ellipse (precomputed ellipse Minkowski sums),
//   matrvo - the CTMAT tuples, one half-plane per tuple pair (paper Sec. 4),
//   matrvo_pre ("matrvo-pre") - the same, with the tuple-pair Minkowski sums looked up in the
//            precomputed tables of paper Sec. 5 (steer/minkowski_table.hpp).
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace matrvo {

enum class Method { orca, ervo, matrvo, matrvo_pre };

// "orca", "ervo", "matrvo", "matrvo-pre".
std::string_view method_name(Method m);
// Inverse of method_name; nullopt for an unknown name.
std::optional<Method> parse_method(std::string_view name);
// Every method, in declaration order.
std::span<const Method> all_methods();
// The comma-separated list of names, for help and error messages ("orca, ervo, matrvo,
// matrvo-pre").
std::string method_names();

}  // namespace matrvo
