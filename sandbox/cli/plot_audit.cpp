#include "cli/plot_audit.hpp"

#include <algorithm>
#include <cstdio>

#include "cli/plot_canvas.hpp"
#include "matrvo/method.hpp"

namespace matrvo::cli::plot {

namespace {

// The three proxies; the exact outlines have no false positives by definition.
constexpr Representation kProxies[] = {Representation::disc, Representation::ellipse,
                                       Representation::ctmat};
constexpr double kGroupWidth = 0.8;  // of one x unit per method

std::string percent(double ratio) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.1f%%", 100.0 * ratio);
    return buf;
}

std::string exact_label(const AuditResult& r) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "exact: %zu pair-ticks, %zu pairs", r.exact_collision_ticks,
                  r.exact_collision_pairs);
    return buf;
}

double tallest(std::span<const AuditResult> results) {
    double m = 0.0;
    for (const AuditResult& r : results)
        for (Representation rep : kProxies)
            m = std::max(m, 100.0 * r.counts[static_cast<int>(rep)].fp_ratio());
    return m;
}

void draw_group(Axes& ax, double centre, const AuditResult& r, Representation steers,
                double y_top) {
    const double w = kGroupWidth / std::size(kProxies);
    for (std::size_t k = 0; k < std::size(kProxies); ++k) {
        const AuditCounts& c = r.counts[static_cast<int>(kProxies[k])];
        const double x0 = centre - kGroupWidth / 2 + w * static_cast<double>(k);
        const double fp = 100.0 * c.fp_ratio();
        ax.bar(x0 + 0.05 * w, x0 + 0.95 * w, fp, palette(k), kProxies[k] == steers ? 2.5 : 0.6);
        ax.text(Vec2(x0 + w / 2, fp + 0.012 * y_top), c.predicted ? percent(c.fp_ratio()) : "-",
                11);
    }
    const bool collided = r.exact_collision_ticks > 0;
    const double y = 0.93 * y_top;
    ax.marker(Vec2(centre - 0.3, y), collided ? kRed : kGrey,
              collided ? Marker::cross : Marker::dot, collided ? 11 : 7);
    ax.text(Vec2(centre - 0.25, y - 0.012 * y_top), exact_label(r), 11, 0.0);
}

void draw_audit(cairo_t* cr, const std::string& scenario, std::span<const AuditResult> results,
                std::span<const Representation> steers) {
    // The legend gets a margin of its own on the right: over the plot it would hide a bar.
    const Rect frame{80, 60, kAuditWidth - 380.0, kAuditHeight - 130.0};
    const double n = static_cast<double>(results.size());
    const Scale ys = zero_based_scale(0.0, std::max(tallest(results) * 1.2, 5.0));
    Axes ax(cr, frame, Scale{-0.5, n - 0.5, false}, ys);
    std::vector<double> ticks;
    std::vector<std::string> labels;
    for (std::size_t k = 0; k < results.size(); ++k) {
        ticks.push_back(static_cast<double>(k));
        labels.emplace_back(method_name(results[k].method));
    }
    ax.draw_axes("method simulated", "false positives / predicted (%)", ticks, labels);
    for (std::size_t k = 0; k < results.size(); ++k)
        draw_group(ax, static_cast<double>(k), results[k], steers[k], ys.hi);

    std::vector<LegendEntry> legend;
    for (std::size_t k = 0; k < std::size(kProxies); ++k)
        legend.push_back(
            {std::string(representation_name(kProxies[k])), palette(k), false, false, true});
    legend.push_back({"bold outline: the one it steers with", kBlack, false});
    legend.push_back(
        {"exact collisions (none: grey dot)", kRed, false, false, false, true, Marker::cross});
    draw_legend(cr, frame.x + frame.w + 16, frame.y, legend, 0.0);
    char sub[160];
    std::snprintf(sub, sizeof(sub), "%zu agents, %d steps; pair-ticks within neighbour range",
                  results.empty() ? std::size_t{0} : results.front().agents,
                  results.empty() ? 0 : results.front().steps);
    draw_title(cr, kAuditWidth, "False-positive ratio per representation: " + scenario, sub);
}

}  // namespace

void write_audit_plot(PlotFile& file, const std::string& scenario,
                      std::span<const AuditResult> results,
                      std::span<const Representation> steers) {
    file.write(kAuditWidth, kAuditHeight,
               [&](cairo_t* cr) { draw_audit(cr, scenario, results, steers); });
}

}  // namespace matrvo::cli::plot
