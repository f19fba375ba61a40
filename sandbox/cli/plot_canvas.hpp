#pragma once
// The drawing shared by the three charts of `--plot FILE.svg|png` (run, audit,
// bench): the output file, axes with ticks and labels (linear or logarithmic),
// lines, markers, polygons, bars, a legend and a title. Everything is drawn
// through cairo once; the surface decides the format (an SVG surface for .svg,
// an image surface written as PNG for .png), so both formats show the same
// picture. The bytes go through the project's AtomicFile, like every other
// output.
#include <cairo.h>

#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "geometry/atomic_file.hpp"
#include "matrvo/types.hpp"

namespace matrvo::cli::plot {

enum class Format { svg, png };

// The format of a --plot target, by its extension (.svg or .png, any case).
// Throws InputError(file, "--plot") for anything else.
Format format_of(const std::filesystem::path& file);

// A --plot target, opened when the command starts so that a bad extension, a
// target that is not a regular file, one that is the command's input or a
// directory that cannot be written fails before the work (exit 2) instead of
// after it. Nothing replaces the target until write() succeeds; destroyed
// without write(), it leaves no temporary behind.
class PlotFile {
  public:
    PlotFile(const std::filesystem::path& file, const std::filesystem::path& input);
    const std::filesystem::path& path() const { return path_; }
    // Draws a width x height picture with `draw` and renames it over the target.
    void write(int width, int height, const std::function<void(cairo_t*)>& draw);

  private:
    std::filesystem::path path_;
    Format format_;
    AtomicFile file_;
};

// The encoded picture (SVG text or PNG bytes) of `draw` on a white width x
// height canvas.
std::string render(Format format, int width, int height, const std::function<void(cairo_t*)>& draw);

struct Rgb {
    double r = 0, g = 0, b = 0;
};
// Colour i of a palette of well separated hues (cycles after ten).
Rgb palette(std::size_t i);
inline constexpr Rgb kBlack{0, 0, 0};
inline constexpr Rgb kGrey{0.55, 0.55, 0.55};
inline constexpr Rgb kRed{0.85, 0.05, 0.05};

struct Rect {
    double x = 0, y = 0, w = 0, h = 0;  // pixels, top-left origin
};

// One axis: the data range it shows and whether it is logarithmic (then lo >
// 0).
struct Scale {
    double lo = 0, hi = 1;
    bool log = false;
};

// Ticks at 1, 2 or 5 times a power of ten inside [lo, hi], at most about
// `max_count`.
std::vector<double> linear_ticks(double lo, double hi, int max_count);
// Decades inside [lo, hi], with 2 and 5 between them when the range spans at
// most three.
std::vector<double> log_ticks(double lo, double hi);
// A logarithmic range from the data's smallest and largest positive values, out
// to whole decades (or to the 2 / 5 in between for a narrow range).
Scale log_scale(double min_value, double max_value);
// A linear range from 0 (or the data's minimum if negative) to a tick above the
// maximum.
Scale zero_based_scale(double min_value, double max_value);
// The x and y ranges that show [lo, hi] (data units) in `frame` at the same
// scale on both axes, centred, with a margin of `pad` data units.
std::pair<Scale, Scale> equal_aspect(const Rect& frame, const Vec2& lo, const Vec2& hi, double pad);

enum class Marker { dot, square, diamond, triangle, cross };

struct LegendEntry {
    std::string label;
    Rgb colour;
    bool line = true;     // a short line sample
    bool dashed = false;  // ... dashed
    bool filled = false;  // a filled box (bars)
    bool has_marker = false;
    Marker marker = Marker::dot;
    double fill_alpha = 1.0;  // of the filled box
};

// A plotting area inside a frame of the canvas, mapping data to pixels.
class Axes {
  public:
    Axes(cairo_t* cr, const Rect& frame, const Scale& x, const Scale& y);
    double px(double x) const;
    double py(double y) const;
    const Rect& frame() const { return frame_; }

    // Grid, frame, ticks and their labels, axis labels. `x_ticks` empty: computed
    // from the scale.
    void draw_axes(const std::string& x_label, const std::string& y_label,
                   std::span<const double> x_ticks = {},
                   std::span<const std::string> x_tick_labels = {});
    // Restricts the following drawing to the frame (until unclip()).
    void clip();
    void unclip();

    void polyline(std::span<const Vec2> points, const Rgb& colour, double width,
                  bool dashed = false);
    void polygon(std::span<const Vec2> points, const Rgb& colour, double fill_alpha,
                 double stroke_width);
    void marker(const Vec2& at, const Rgb& colour, Marker shape, double size);
    void bar(double x0, double x1, double y, const Rgb& colour, double outline_width);
    void text(const Vec2& at, const std::string& s, double size, double align = 0.5);

  private:
    cairo_t* cr_;
    Rect frame_;
    Scale x_, y_;
};

// Marker `shape` of `size` pixels centred on the pixel (x, y).
void draw_marker(cairo_t* cr, double x, double y, const Rgb& colour, Marker shape, double size);
// Text of `size` pixels at (x, y) (baseline), aligned: 0 left, 0.5 centred, 1
// right.
void draw_text(cairo_t* cr, double x, double y, const std::string& s, double size,
               double align = 0.0, const Rgb& colour = kBlack);
// A boxed legend whose top edge is at `top` and whose left (anchor 0) or right
// (anchor 1) edge is at x.
void draw_legend(cairo_t* cr, double x, double top, std::span<const LegendEntry> entries,
                 double anchor = 1.0);
// A title centred at the top of a canvas `width` wide, and a smaller subtitle
// below it.
void draw_title(cairo_t* cr, double width, const std::string& title,
                const std::string& subtitle = {});

}  // namespace matrvo::cli::plot
