#pragma once
// A minimal SVG canvas in world coordinates (metres, y up): it maps a world box onto a pixel
// viewport (y down), so callers draw polygons, discs, ellipses, tuple hulls and text in the
// agent's local frame. Files are written with write_file_atomically (geometry/atomic_file.hpp).
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "matrvo/polygon.hpp"
#include "matrvo/types.hpp"

namespace matrvo::cli {

struct SvgStyle {
    std::string fill = "none";
    std::string stroke = "black";
    double stroke_px = 1.0;
    double fill_opacity = 1.0;
    std::string dash;  // SVG dash array in pixels, empty for solid
};

class SvgCanvas {
  public:
    // `world` is shown with `scale` pixels per metre, `margin` pixels around it and `top_band`
    // extra pixels above it for a title and a legend; the picture is at least `min_width`
    // pixels wide (the drawing is then centred).
    SvgCanvas(const Box2& world, double scale, double margin, double top_band,
              double min_width = 0.0);

    double width_px() const { return width_; }
    double height_px() const { return height_; }
    Vec2 to_px(const Vec2& w) const;

    void polygon(const std::vector<Vec2>& pts, const SvgStyle& s, const std::string& cls = {});
    void circle(const Circle& c, const SvgStyle& s, const std::string& cls = {});
    void ellipse(const Ellipse& e, const SvgStyle& s, const std::string& cls = {});
    // Convex hull of two discs (a CTMAT tuple): two tangent segments and two arcs; a disc when
    // one contains the other.
    void tuple_hull(const Circle& a, const Circle& b, const SvgStyle& s,
                    const std::string& cls = {});
    void segment(const Vec2& p, const Vec2& q, const SvgStyle& s);
    // Text and legend entries are placed in pixels (the top band).
    void text_px(const Vec2& px, const std::string& text, double size_px, const std::string& color,
                 bool bold = false);
    void swatch_px(const Vec2& px, const SvgStyle& s);

    std::string str() const;

  private:
    static std::string attrs(const SvgStyle& s, const std::string& cls);
    Box2 world_;
    double scale_, margin_, top_, left_;
    double width_, height_;
    std::ostringstream body_;
};

// XML text escaping for names and labels.
std::string xml_escape(const std::string& s);

// A file name made of [A-Za-z0-9._-] only (others become '_'), never empty or "."/"..".
std::string safe_file_stem(const std::string& name);

}  // namespace matrvo::cli
