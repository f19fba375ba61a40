#pragma once
// The physics-validated collision audit (paper Table 1, made precise; definition in
// docs/audit.md). Every tick, for every pair of agents within neighbour range, each
// representation and the exact outlines answer the same question: "at the current velocities,
// do these two collide within tau?" (linear sweep, headings held). A false positive is a
// pair-tick where the representation says yes and the exact outlines say no.
#include <array>
#include <cstddef>
#include <functional>
#include <string_view>
#include <vector>

#include "matrvo/broad_phase.hpp"
#include "matrvo/world.hpp"

namespace matrvo {

enum class Representation { disc, ellipse, ctmat, exact };
inline constexpr std::array<Representation, 4> kRepresentations{
    Representation::disc, Representation::ellipse, Representation::ctmat, Representation::exact};
std::string_view representation_name(Representation r);
// The representation each method steers with (the paper's Table 1 pairs them this way): the
// disc for orca, the ellipse for ervo, the CTMAT for matrvo and matrvo-pre.
Representation own_representation(Method m);

struct AuditCounts {
    std::size_t checked = 0;          // pair-ticks asked
    std::size_t predicted = 0;        // "collide within tau"
    std::size_t false_positives = 0;  // predicted, exact says no
    std::size_t false_negatives = 0;  // not predicted, exact says yes (0 for a conservative proxy)
    std::size_t overlaps = 0;         // pair-ticks where the representation overlaps now
    std::size_t overlap_false_positives = 0;  // overlaps now, exact outlines do not
    double fp_ratio() const {
        return predicted ? static_cast<double>(false_positives) / static_cast<double>(predicted)
                         : 0.0;
    }
};

// Per-tick observer: call observe(world) before each world.step().
class Auditor {
  public:
    void observe(const World& world);
    const AuditCounts& counts(Representation r) const { return counts_[static_cast<int>(r)]; }

  private:
    struct Placed {
        std::vector<Circle> circles;
        Circle disc;
        Ellipse ellipse;
    };
    std::array<AuditCounts, 4> counts_{};
    std::vector<Placed> placed_;
    std::vector<Vec2> centres_;
    std::vector<double> radii_;
    std::vector<std::pair<int, int>> pairs_;
    BroadPhase broad_;
};

struct AuditResult {
    Method method = Method::matrvo;
    int steps = 0;
    std::size_t agents = 0;
    std::size_t reached_goal = 0;
    std::array<AuditCounts, 4> counts{};
    std::size_t exact_collision_ticks = 0;
    std::size_t exact_collision_pairs = 0;
    std::size_t obstacle_collision_ticks = 0;
    LivenessSummary liveness;  // docs/liveness.md
    LivenessMetricParams liveness_params;
};

// Runs `steps` ticks of the scenario with `method`, auditing every tick. `progress` (may be
// empty) is called after each tick with (tick, steps).
AuditResult run_audit(const LoadedScenario& scenario, Method method, int steps, int threads,
                      const std::function<void(int, int)>& progress = {});

}  // namespace matrvo
