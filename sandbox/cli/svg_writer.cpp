#include "cli/svg_writer.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "matrvo/tuple.hpp"

namespace matrvo::cli {
namespace {

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
}

std::string pt(const Vec2& p) {
    return num(p.x()) + "," + num(p.y());
}

}  // namespace

SvgCanvas::SvgCanvas(const Box2& world, double scale, double margin, double top_band,
                     double min_width)
    : world_(world), scale_(scale), margin_(margin), top_(top_band) {
    const double drawing = world.size().x() * scale + 2 * margin;
    width_ = std::max(drawing, min_width);
    left_ = margin + 0.5 * (width_ - drawing);
    height_ = world.size().y() * scale + 2 * margin + top_band;
}

Vec2 SvgCanvas::to_px(const Vec2& w) const {
    // World y points up, SVG y points down.
    return Vec2(left_ + (w.x() - world_.min.x()) * scale_,
                top_ + margin_ + (world_.max.y() - w.y()) * scale_);
}

std::string SvgCanvas::attrs(const SvgStyle& s, const std::string& cls) {
    std::string a = " fill=\"" + s.fill + "\" stroke=\"" + s.stroke + "\" stroke-width=\"" +
                    num(s.stroke_px) + "\"";
    if (s.fill != "none" && s.fill_opacity < 1.0)
        a += " fill-opacity=\"" + num(s.fill_opacity) + "\"";
    if (!s.dash.empty()) a += " stroke-dasharray=\"" + s.dash + "\"";
    if (!cls.empty()) a += " class=\"" + cls + "\"";
    return a;
}

void SvgCanvas::polygon(const std::vector<Vec2>& pts, const SvgStyle& s, const std::string& cls) {
    body_ << "<polygon points=\"";
    for (std::size_t i = 0; i < pts.size(); ++i) body_ << (i ? " " : "") << pt(to_px(pts[i]));
    body_ << "\"" << attrs(s, cls) << " stroke-linejoin=\"round\"/>\n";
}

void SvgCanvas::circle(const Circle& c, const SvgStyle& s, const std::string& cls) {
    const Vec2 p = to_px(c.c);
    body_ << "<circle cx=\"" << num(p.x()) << "\" cy=\"" << num(p.y()) << "\" r=\""
          << num(c.r * scale_) << "\"" << attrs(s, cls) << "/>\n";
}

void SvgCanvas::ellipse(const Ellipse& e, const SvgStyle& s, const std::string& cls) {
    const Vec2 p = to_px(e.c);
    // A counter-clockwise world angle is clockwise in y-down pixels, hence the minus sign.
    const double deg = -e.angle * 180.0 / std::numbers::pi;
    body_ << "<ellipse cx=\"" << num(p.x()) << "\" cy=\"" << num(p.y()) << "\" rx=\""
          << num(e.a * scale_) << "\" ry=\"" << num(e.b * scale_) << "\" transform=\"rotate("
          << num(deg) << " " << pt(p) << ")\"" << attrs(s, cls) << "/>\n";
}

void SvgCanvas::tuple_hull(const Circle& a, const Circle& b, const SvgStyle& s,
                           const std::string& cls) {
    const auto tp = tuple_tangent_points(Tuple{a, b});
    if (!tp) {  // one disc contains the other
        circle(a.r >= b.r ? a : b, s, cls);
        return;
    }
    // Boundary: a1 -> b1 (tangent), arc of b to b2 around its far side, b2 -> a2 (tangent),
    // arc of a back to a1. The far arc of b spans more than half the circle iff the tangent
    // points sit behind b's centre as seen from a, i.e. (b1 - b.c) . (b.c - a.c) < 0.
    const Vec2 d = b.c - a.c;
    const bool b_large = (tp->b1 - b.c).dot(d) < 0.0;
    const bool a_large = (tp->a1 - a.c).dot(d) > 0.0;
    // Orientation of the path a1 -> b1 -> b2 decides the sweep direction. SVG's sweep flag 1
    // draws clockwise as seen on screen; the y flip keeps the picture's look, so a path that
    // is clockwise in the world is clockwise on screen too.
    const bool world_ccw = cross(tp->b1 - tp->a1, tp->b2 - tp->b1) > 0.0;
    const int sweep = world_ccw ? 0 : 1;
    const std::string rb = num(b.r * scale_), ra = num(a.r * scale_);
    body_ << "<path d=\"M " << pt(to_px(tp->a1)) << " L " << pt(to_px(tp->b1)) << " A " << rb << " "
          << rb << " 0 " << (b_large ? 1 : 0) << " " << sweep << " " << pt(to_px(tp->b2)) << " L "
          << pt(to_px(tp->a2)) << " A " << ra << " " << ra << " 0 " << (a_large ? 1 : 0) << " "
          << sweep << " " << pt(to_px(tp->a1)) << " Z\"" << attrs(s, cls) << "/>\n";
}

void SvgCanvas::segment(const Vec2& p, const Vec2& q, const SvgStyle& s) {
    const Vec2 a = to_px(p), b = to_px(q);
    body_ << "<line x1=\"" << num(a.x()) << "\" y1=\"" << num(a.y()) << "\" x2=\"" << num(b.x())
          << "\" y2=\"" << num(b.y()) << "\"" << attrs(s, {}) << "/>\n";
}

void SvgCanvas::text_px(const Vec2& px, const std::string& text, double size_px,
                        const std::string& color, bool bold) {
    body_ << "<text x=\"" << num(px.x()) << "\" y=\"" << num(px.y()) << "\" font-size=\""
          << num(size_px) << "\" font-family=\"DejaVu Sans, sans-serif\" fill=\"" << color << "\""
          << (bold ? " font-weight=\"bold\"" : "") << ">" << xml_escape(text) << "</text>\n";
}

void SvgCanvas::swatch_px(const Vec2& px, const SvgStyle& s) {
    body_ << "<rect x=\"" << num(px.x()) << "\" y=\"" << num(px.y() - 10) << "\" width=\"18\" "
          << "height=\"12\"" << attrs(s, {}) << "/>\n";
}

std::string SvgCanvas::str() const {
    std::ostringstream o;
    o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width_) << "\" height=\""
      << num(height_) << "\" viewBox=\"0 0 " << num(width_) << " " << num(height_) << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << body_.str() << "</svg>\n";
    return o.str();
}

std::string xml_escape(const std::string& s) {
    std::string o;
    for (const char c : s) {
        switch (c) {
            case '&':
                o += "&amp;";
                break;
            case '<':
                o += "&lt;";
                break;
            case '>':
                o += "&gt;";
                break;
            case '"':
                o += "&quot;";
                break;
            case '\'':
                o += "&apos;";
                break;
            default:
                o += c;
        }
    }
    return o;
}

std::string safe_file_stem(const std::string& name) {
    std::string s;
    for (const unsigned char c : name)
        s += (std::isalnum(c) || c == '.' || c == '_' || c == '-') ? static_cast<char>(c) : '_';
    if (s.empty() || s.find_first_not_of('.') == std::string::npos) s.insert(0, 1, '_');
    return s;
}

}  // namespace matrvo::cli
