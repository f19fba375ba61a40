#pragma once
// Agent generators of a scenario (ring, two perpendicular streams, lattice, random box groups).
// Deterministic: the same generator, shapes and seed give the same agents on every platform
// (the random source is a fixed SplitMix64 sequence, not a std:: distribution).
#include <cstdint>
#include <string>
#include <vector>

#include "matrvo/scenario.hpp"

namespace matrvo {

// Expands one generator. `shapes` must hold every shape it names (their discs space agents in
// box groups). `where` is the JSON path used in errors (/generators/2). Throws InputError.
std::vector<ScenarioAgent> expand_generator(const Generator& g, const AgentParams& defaults,
                                            const ShapeSet& shapes, std::uint64_t seed,
                                            const std::string& file, const std::string& where);

// Heading pointing from `from` to `to` (0 if they coincide).
double heading_toward(const Vec2& from, const Vec2& to);

}  // namespace matrvo
