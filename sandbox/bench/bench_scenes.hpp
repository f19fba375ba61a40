#pragma once
// Scene generators for the steering benchmarks (sandbox bench, bench_kernels): the antipodal
// circle and a dense lattice crossing, for any number of agents and any list of shapes (cycled
// through the agents, so mixed scenes hold every kind in equal numbers).
#include <memory>
#include <span>
#include <vector>

#include "matrvo/agent_def.hpp"

namespace matrvo {

class ShapeLibrary;
using ShapePtr = std::shared_ptr<const ShapeModel>;

// Agents on a circle, neighbours `spacing` metres apart along it, each heading to the
// diametrically opposite point (the paper's antipodal circle).
std::vector<AgentDef> antipodal_ring(std::span<const ShapePtr> shapes, int n, double spacing = 5.0);

// A square lattice (rows of ceil(sqrt(n))) whose pitch is the largest agent extent plus `gap`;
// in a checkerboard pattern half the agents cross it toward +x, half toward +y, so that every
// agent meets crossing traffic from its first step.
std::vector<AgentDef> lattice_crossing(std::span<const ShapePtr> shapes, int n, double gap = 1.0);

// The mixed outlines of the benchmarks and the soak (sedan, bicycle, pedestrian, wheelchair,
// l_robot, motorcycle from `library`, CTMAT capped at 3 tuples: 1 to 3 per agent).
std::vector<ShapePtr> mixed_bench_shapes(const ShapeLibrary& library);

}  // namespace matrvo
