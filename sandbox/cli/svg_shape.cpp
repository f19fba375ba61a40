#include "cli/svg_shape.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cli/svg_writer.hpp"

namespace matrvo::cli {
namespace {

// Everything drawn must be inside the picture: the proxies usually reach beyond the outline.
Box2 drawing_box(const ShapeModel& m) {
    std::vector<Vec2> pts = m.outline;
    auto add_disc = [&pts](const Circle& c) {
        pts.push_back(c.c - Vec2(c.r, c.r));
        pts.push_back(c.c + Vec2(c.r, c.r));
    };
    add_disc(m.disc);
    for (const Circle& c : m.ctmat.circles) add_disc(c);
    const Ellipse& e = m.ellipse;
    const double cs = std::cos(e.angle), sn = std::sin(e.angle);
    const Vec2 half(std::hypot(e.a * cs, e.b * sn), std::hypot(e.a * sn, e.b * cs));
    pts.push_back(e.c - half);
    pts.push_back(e.c + half);
    Box2 b = bounding_box(pts);
    const double pad = 0.02 * std::max(b.size().x(), b.size().y());
    b.min -= Vec2(pad, pad);
    b.max += Vec2(pad, pad);
    return b;
}

std::string fixed3(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    return buf;
}

}  // namespace

std::string shape_svg(const ShapeModel& m, const AreaRatios& r) {
    const Box2 box = drawing_box(m);
    const double span_x = std::max(box.size().x(), 1e-3), span_y = std::max(box.size().y(), 1e-3);
    const double scale = std::min(900.0 / span_x, 700.0 / span_y);
    SvgCanvas svg(box, scale, 20.0, 64.0, 820.0);  // wide enough for the legend

    const SvgStyle outline{"#777777", "black", 1.5, 0.3, ""};
    const SvgStyle tuple{"#1f77b4", "#1f77b4", 1.2, 0.12, ""};
    const SvgStyle medial{"none", "#2ca02c", 0.8, 1.0, "4 3"};
    const SvgStyle axis{"none", "#2ca02c", 1.5, 1.0, ""};
    const SvgStyle centre{"#2ca02c", "none", 0.0, 1.0, ""};
    const SvgStyle disc{"none", "#d62728", 1.5, 1.0, "8 4"};
    const SvgStyle ellipse{"none", "#ff7f0e", 1.5, 1.0, "8 4"};

    // Proxies first (largest), then the filled outline, the translucent tuples over it, the
    // outline's edge again so that it stays visible, and the medial axis on top.
    svg.circle(m.disc, disc, "disc");
    svg.ellipse(m.ellipse, ellipse, "ellipse");
    svg.polygon(m.outline, outline, "outline");
    const auto& cs = m.ctmat.circles;
    for (const TupleIndex& t : m.ctmat.tuples) {
        if (t.i < 0 || t.j < 0 || t.i >= static_cast<int>(cs.size()) ||
            t.j >= static_cast<int>(cs.size()))
            continue;
        svg.tuple_hull(cs[t.i], cs[t.j], tuple, "tuple");
    }
    svg.polygon(m.outline, SvgStyle{"none", "black", 1.5, 1.0, ""});
    for (const TupleIndex& t : m.ctmat.tuples)
        if (t.i != t.j && t.i >= 0 && t.j >= 0 && t.i < static_cast<int>(cs.size()) &&
            t.j < static_cast<int>(cs.size()))
            svg.segment(cs[t.i].c, cs[t.j].c, axis);
    for (const Circle& c : cs) {
        svg.circle(c, medial, "medial");
        svg.circle(Circle{c.c, 2.5 / scale}, centre, "centre");
    }

    // Title and legend in the top band.
    svg.text_px(Vec2(20, 24),
                m.name + "  (area " + fixed3(m.area) + " m\u00b2, " +
                    std::to_string(m.ctmat.tuples.size()) + " tuples, " +
                    std::to_string(cs.size()) + " circles)",
                16, "black", true);
    struct Item {
        SvgStyle style;
        std::string label;
    };
    const Item items[] = {
        {outline, "outline"},
        {tuple, "CTMAT tuples, ratio " + fixed3(r.ctmat)},
        {medial, "medial circles"},
        {disc, "disc, ratio " + fixed3(r.disc)},
        {ellipse, "ellipse, ratio " + fixed3(r.ellipse)},
    };
    double x = 20;
    for (const Item& it : items) {
        svg.swatch_px(Vec2(x, 52), it.style);
        svg.text_px(Vec2(x + 24, 52), it.label, 12, "#222222");
        x += 30 + 7.0 * static_cast<double>(it.label.size());
    }
    return svg.str();
}

}  // namespace matrvo::cli
