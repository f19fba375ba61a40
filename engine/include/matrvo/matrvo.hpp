#pragma once
// The whole public API of the engine (docs/architecture.md):
//   shapes and CTMAT     shape_model, shape_file, shape_library, ctmat_builder, ctmat_measure
//   steering             simulation (agent_def, method, half_plane, liveness_params)
//   scenarios            scenario, generators, corpus
//   physics and audit    world, audit, scene_run, route_planner, route_follower,
//                        liveness_metrics
//   geometry             types, tuple, polygon, broad_phase, exact_contact
#include "matrvo/agent_def.hpp"
#include "matrvo/audit.hpp"
#include "matrvo/broad_phase.hpp"
#include "matrvo/corpus.hpp"
#include "matrvo/ctmat_builder.hpp"
#include "matrvo/ctmat_measure.hpp"
#include "matrvo/exact_contact.hpp"
#include "matrvo/generators.hpp"
#include "matrvo/half_plane.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/limits.hpp"
#include "matrvo/liveness_metrics.hpp"
#include "matrvo/liveness_params.hpp"
#include "matrvo/method.hpp"
#include "matrvo/polygon.hpp"
#include "matrvo/route_follower.hpp"
#include "matrvo/route_planner.hpp"
#include "matrvo/scenario.hpp"
#include "matrvo/scene_run.hpp"
#include "matrvo/shape_file.hpp"
#include "matrvo/shape_library.hpp"
#include "matrvo/shape_model.hpp"
#include "matrvo/sim_params.hpp"
#include "matrvo/simulation.hpp"
#include "matrvo/tuple.hpp"
#include "matrvo/types.hpp"
#include "matrvo/world.hpp"
