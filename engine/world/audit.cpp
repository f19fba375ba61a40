#include "matrvo/audit.hpp"

#include <cmath>

#include "world/proxy_contact.hpp"

namespace matrvo {

Representation own_representation(Method m) {
    switch (m) {
        case Method::orca:
            return Representation::disc;
        case Method::ervo:
            return Representation::ellipse;
        default:
            return Representation::ctmat;
    }
}

std::string_view representation_name(Representation r) {
    switch (r) {
        case Representation::disc:
            return "disc";
        case Representation::ellipse:
            return "ellipse";
        case Representation::ctmat:
            return "ctmat";
        case Representation::exact:
            return "exact";
    }
    return "exact";
}

namespace {

void tally(AuditCounts& c, bool predicted, bool exact, bool overlap, bool exact_overlap) {
    ++c.checked;
    c.predicted += predicted;
    c.false_positives += predicted && !exact;
    c.false_negatives += !predicted && exact;
    c.overlaps += overlap;
    c.overlap_false_positives += overlap && !exact_overlap;
}

}  // namespace

void Auditor::observe(const World& world) {
    const std::size_t n = world.agent_count();
    const double tau = world.scenario().params.tau;
    placed_.resize(n);
    centres_.resize(n);
    radii_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Pose p = world.pose(i);
        const ShapeModel& m = world.shape(i);
        Placed& q = placed_[i];
        const double cs = std::cos(p.angle), sn = std::sin(p.angle);
        q.circles.resize(m.ctmat.circles.size());
        for (std::size_t k = 0; k < m.ctmat.circles.size(); ++k)
            q.circles[k] =
                Circle{p.position + rotate(m.ctmat.circles[k].c, cs, sn), m.ctmat.circles[k].r};
        q.disc = place_circle(m.disc, p.position, p.angle);
        q.ellipse = place_ellipse(m.ellipse, p.position, p.angle);
        centres_[i] = q.disc.c;
        radii_[i] = q.disc.r;
    }
    // Neighbour range as in the steering: bounding discs within neighbour_dist of each other.
    broad_.pairs(centres_, radii_, world.scenario().params.neighbour_dist, pairs_);
    for (const auto& [i, j] : pairs_) {
        const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
        const Vec2 va = world.velocity(a), vb = world.velocity(b);
        const auto& pa = world.placed_pieces(a);
        const auto& pb = world.placed_pieces(b);
        const bool exact = outlines_collide_within(pa, va, pb, vb, tau);
        const bool exact_overlap = outlines_overlap(pa, pb);
        const PlacedCtmat ca{placed_[a].circles, world.shape(a).ctmat.tuples};
        const PlacedCtmat cb{placed_[b].circles, world.shape(b).ctmat.tuples};
        tally(counts_[0], discs_collide_within(placed_[a].disc, va, placed_[b].disc, vb, tau),
              exact, discs_overlap(placed_[a].disc, placed_[b].disc), exact_overlap);
        tally(counts_[1],
              ellipses_collide_within(placed_[a].ellipse, va, placed_[b].ellipse, vb, tau), exact,
              ellipses_overlap(placed_[a].ellipse, placed_[b].ellipse), exact_overlap);
        tally(counts_[2], ctmats_collide_within(ca, va, cb, vb, tau), exact, ctmats_overlap(ca, cb),
              exact_overlap);
        tally(counts_[3], exact, exact, exact_overlap, exact_overlap);
    }
}

AuditResult run_audit(const LoadedScenario& scenario, Method method, int steps, int threads,
                      const std::function<void(int, int)>& progress) {
    World world(scenario, WorldOptions{method, threads});
    Auditor auditor;
    for (int t = 0; t < steps; ++t) {
        auditor.observe(world);
        world.step();
        if (progress) progress(t + 1, steps);
    }
    AuditResult r;
    r.method = method;
    r.steps = steps;
    r.agents = world.agent_count();
    r.reached_goal = world.agents_at_goal();
    for (Representation rep : kRepresentations)
        r.counts[static_cast<int>(rep)] = auditor.counts(rep);
    r.exact_collision_ticks = world.stats().exact_collision_ticks;
    r.exact_collision_pairs = world.stats().exact_collision_pairs.size();
    r.obstacle_collision_ticks = world.stats().obstacle_collision_ticks;
    r.liveness = world.liveness().summary();
    r.liveness_params = world.liveness().params();
    return r;
}

}  // namespace matrvo
