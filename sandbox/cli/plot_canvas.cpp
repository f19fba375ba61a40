#include "cli/plot_canvas.hpp"

#include <cairo-svg.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>

#include "geometry/angles.hpp"
#include "matrvo/input_error.hpp"

namespace matrvo::cli::plot {

namespace {

const char* const kFont = "sans-serif";
constexpr double kTickFont = 12.0;
constexpr double kLabelFont = 14.0;

std::string lower_extension(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

// cairo's stream writers append to a std::string; the file itself is written by
// AtomicFile.
cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

void paint(cairo_surface_t* surface, int width, int height,
           const std::function<void(cairo_t*)>& draw) {
    ContextPtr cr(cairo_create(surface), &cairo_destroy);
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_rectangle(cr.get(), 0, 0, width, height);
    cairo_fill(cr.get());
    cairo_select_font_face(cr.get(), kFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    draw(cr.get());
    if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(std::string("cairo: ") +
                                 cairo_status_to_string(cairo_status(cr.get())));
}

void check(cairo_status_t status, const char* what) {
    if (status != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(std::string("cairo: ") + what + ": " +
                                 cairo_status_to_string(status));
}

void set_colour(cairo_t* cr, const Rgb& c, double alpha = 1.0) {
    cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

std::string tick_label(double v) {
    if (std::abs(v) < 1e-12) return "0";
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%g", v);
    return buf;
}

double to_axis(const Scale& s, double v) {
    return s.log ? std::log10(v) : v;
}

}  // namespace

Format format_of(const std::filesystem::path& file) {
    const std::string ext = lower_extension(file);
    if (ext == ".svg") return Format::svg;
    if (ext == ".png") return Format::png;
    throw InputError(file.string(), "--plot",
                     "unknown picture format '" + ext + "' (expected .svg or .png)");
}

namespace {
// `file`, once it is known not to be `input` (checked before AtomicFile opens
// anything).
const std::filesystem::path& not_the_input(const std::filesystem::path& file,
                                           const std::filesystem::path& input) {
    refuse_overwriting(file, input, "--plot");
    return file;
}
}  // namespace

PlotFile::PlotFile(const std::filesystem::path& file, const std::filesystem::path& input)
    : path_(file), format_(format_of(file)), file_(not_the_input(file, input), "--plot") {}

void PlotFile::write(int width, int height, const std::function<void(cairo_t*)>& draw) {
    file_.write(render(format_, width, height, draw));
    file_.commit();
}

std::string render(Format format, int width, int height,
                   const std::function<void(cairo_t*)>& draw) {
    std::string bytes;
    if (format == Format::svg) {
        SurfacePtr s(cairo_svg_surface_create_for_stream(&append_bytes, &bytes, width, height),
                     &cairo_surface_destroy);
        cairo_svg_surface_set_document_unit(s.get(), CAIRO_SVG_UNIT_PX);
        paint(s.get(), width, height, draw);
        cairo_surface_finish(s.get());  // the SVG's end is written here
        check(cairo_surface_status(s.get()), "SVG");
    } else {
        SurfacePtr s(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height),
                     &cairo_surface_destroy);
        check(cairo_surface_status(s.get()), "image");
        paint(s.get(), width, height, draw);
        check(cairo_surface_write_to_png_stream(s.get(), &append_bytes, &bytes), "PNG");
    }
    return bytes;
}

Rgb palette(std::size_t i) {
    // Tableau 10: distinguishable, and still readable on white.
    static constexpr Rgb kColours[] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17},
                                       {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76},
                                       {0.50, 0.50, 0.50}, {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81},
                                       {0.84, 0.15, 0.16}};
    return kColours[i % std::size(kColours)];
}

std::vector<double> linear_ticks(double lo, double hi, int max_count) {
    std::vector<double> out;
    if (!(hi > lo) || max_count < 1) return out;
    const double raw = (hi - lo) / max_count;
    const double decade = std::pow(10.0, std::floor(std::log10(raw)));
    double step = decade;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * decade >= raw) {
            step = m * decade;
            break;
        }
    for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1.0)
        out.push_back(k * step);
    return out;
}

std::vector<double> log_ticks(double lo, double hi) {
    std::vector<double> out;
    if (!(lo > 0) || !(hi > lo)) return out;
    const int d0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
    const int d1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
    const bool fine = d1 - d0 <= 3;
    for (int d = d0; d <= d1; ++d)
        for (double m : {1.0, 2.0, 5.0}) {
            if (m != 1.0 && !fine) continue;
            const double v = m * std::pow(10.0, d);
            if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) out.push_back(v);
        }
    return out;
}

Scale log_scale(double min_value, double max_value) {
    if (!(min_value > 0)) min_value = max_value > 0 ? max_value / 10 : 1.0;
    if (!(max_value > min_value)) max_value = min_value * 10;
    // Out to the next 1, 2 or 5 times a power of ten, so that the ends carry
    // ticks.
    auto down = [](double v) {
        const double d = std::pow(10.0, std::floor(std::log10(v)));
        for (double m : {5.0, 2.0, 1.0})
            if (m * d <= v) return m * d;
        return d;
    };
    auto up = [](double v) {
        const double d = std::pow(10.0, std::floor(std::log10(v)));
        for (double m : {1.0, 2.0, 5.0, 10.0})
            if (m * d >= v) return m * d;
        return 10 * d;
    };
    return Scale{down(min_value), up(max_value), true};
}

Scale zero_based_scale(double min_value, double max_value) {
    const double lo = std::min(0.0, min_value);
    double hi = std::max(max_value, lo + 1e-9);
    const std::vector<double> t = linear_ticks(lo, hi, 6);
    if (!t.empty() && t.size() >= 2) {
        const double step = t[1] - t[0];
        hi = std::ceil(hi / step - 1e-9) * step;
        if (hi <= max_value) hi += step;  // room above the tallest bar
    }
    return Scale{lo, hi, false};
}

std::pair<Scale, Scale> equal_aspect(const Rect& frame, const Vec2& lo, const Vec2& hi,
                                     double pad) {
    const Vec2 centre = 0.5 * (lo + hi);
    const double w = std::max(hi.x() - lo.x(), 1e-6) + 2 * pad;
    const double h = std::max(hi.y() - lo.y(), 1e-6) + 2 * pad;
    // Metres per pixel: the larger of the two, so that both extents fit.
    const double mpp = std::max(w / frame.w, h / frame.h);
    const double hw = 0.5 * mpp * frame.w, hh = 0.5 * mpp * frame.h;
    return {Scale{centre.x() - hw, centre.x() + hw, false},
            Scale{centre.y() - hh, centre.y() + hh, false}};
}

Axes::Axes(cairo_t* cr, const Rect& frame, const Scale& x, const Scale& y)
    : cr_(cr), frame_(frame), x_(x), y_(y) {}

double Axes::px(double x) const {
    const double a = to_axis(x_, x_.lo), b = to_axis(x_, x_.hi);
    return frame_.x + (to_axis(x_, x) - a) / (b - a) * frame_.w;
}

double Axes::py(double y) const {
    const double a = to_axis(y_, y_.lo), b = to_axis(y_, y_.hi);
    return frame_.y + frame_.h - (to_axis(y_, y) - a) / (b - a) * frame_.h;
}

void Axes::draw_axes(const std::string& x_label, const std::string& y_label,
                     std::span<const double> x_ticks, std::span<const std::string> x_tick_labels) {
    const std::vector<double> xt =
        x_ticks.empty() ? (x_.log ? log_ticks(x_.lo, x_.hi) : linear_ticks(x_.lo, x_.hi, 10))
                        : std::vector<double>();
    const std::span<const double> xs = x_ticks.empty() ? std::span<const double>(xt) : x_ticks;
    const std::vector<double> ys = y_.log ? log_ticks(y_.lo, y_.hi) : linear_ticks(y_.lo, y_.hi, 6);
    cairo_t* cr = cr_;
    cairo_save(cr);
    // Grid first, under everything.
    cairo_set_line_width(cr, 1.0);
    set_colour(cr, Rgb{0.9, 0.9, 0.9});
    for (double v : ys) {
        cairo_move_to(cr, frame_.x, std::round(py(v)) + 0.5);
        cairo_line_to(cr, frame_.x + frame_.w, std::round(py(v)) + 0.5);
    }
    if (x_ticks.empty())
        for (double v : xs) {
            cairo_move_to(cr, std::round(px(v)) + 0.5, frame_.y);
            cairo_line_to(cr, std::round(px(v)) + 0.5, frame_.y + frame_.h);
        }
    cairo_stroke(cr);
    set_colour(cr, kBlack);
    cairo_rectangle(cr, frame_.x + 0.5, frame_.y + 0.5, frame_.w, frame_.h);
    cairo_stroke(cr);
    // Ticks and their labels.
    for (std::size_t k = 0; k < xs.size(); ++k) {
        const double x = px(xs[k]);
        cairo_move_to(cr, x, frame_.y + frame_.h);
        cairo_line_to(cr, x, frame_.y + frame_.h + 5);
        cairo_stroke(cr);
        const std::string label = k < x_tick_labels.size() ? x_tick_labels[k] : tick_label(xs[k]);
        draw_text(cr, x, frame_.y + frame_.h + 19, label, kTickFont, 0.5);
    }
    for (double v : ys) {
        const double y = py(v);
        cairo_move_to(cr, frame_.x - 5, y);
        cairo_line_to(cr, frame_.x, y);
        cairo_stroke(cr);
        draw_text(cr, frame_.x - 8, y + 4, tick_label(v), kTickFont, 1.0);
    }
    draw_text(cr, frame_.x + frame_.w / 2, frame_.y + frame_.h + 40, x_label, kLabelFont, 0.5);
    cairo_save(cr);
    cairo_translate(cr, frame_.x - 58, frame_.y + frame_.h / 2);
    cairo_rotate(cr, -kPi / 2);
    draw_text(cr, 0, 0, y_label, kLabelFont, 0.5);
    cairo_restore(cr);
    cairo_restore(cr);
}

void Axes::clip() {
    cairo_save(cr_);
    cairo_rectangle(cr_, frame_.x, frame_.y, frame_.w, frame_.h);
    cairo_clip(cr_);
}

void Axes::unclip() {
    cairo_restore(cr_);
}

void Axes::polyline(std::span<const Vec2> points, const Rgb& colour, double width, bool dashed) {
    if (points.size() < 2) return;
    cairo_save(cr_);
    cairo_set_line_width(cr_, width);
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
    if (dashed) {
        const double dash[] = {6.0, 4.0};
        cairo_set_dash(cr_, dash, 2, 0.0);
    }
    set_colour(cr_, colour);
    // Points closer than half a pixel to the last one drawn add bytes, not
    // detail.
    double lx = px(points[0].x()), ly = py(points[0].y());
    cairo_move_to(cr_, lx, ly);
    for (std::size_t k = 1; k < points.size(); ++k) {
        const double x = px(points[k].x()), y = py(points[k].y());
        if (k + 1 < points.size() && std::hypot(x - lx, y - ly) < 0.5) continue;
        cairo_line_to(cr_, x, y);
        lx = x;
        ly = y;
    }
    cairo_stroke(cr_);
    cairo_restore(cr_);
}

void Axes::polygon(std::span<const Vec2> points, const Rgb& colour, double fill_alpha,
                   double stroke_width) {
    if (points.size() < 3) return;
    cairo_save(cr_);
    cairo_move_to(cr_, px(points[0].x()), py(points[0].y()));
    for (std::size_t k = 1; k < points.size(); ++k)
        cairo_line_to(cr_, px(points[k].x()), py(points[k].y()));
    cairo_close_path(cr_);
    if (fill_alpha > 0) {
        set_colour(cr_, colour, fill_alpha);
        cairo_fill_preserve(cr_);
    }
    if (stroke_width > 0) {
        set_colour(cr_, colour);
        cairo_set_line_width(cr_, stroke_width);
        cairo_stroke(cr_);
    }
    cairo_new_path(cr_);
    cairo_restore(cr_);
}

void Axes::marker(const Vec2& at, const Rgb& colour, Marker shape, double size) {
    draw_marker(cr_, px(at.x()), py(at.y()), colour, shape, size);
}

void Axes::bar(double x0, double x1, double y, const Rgb& colour, double outline_width) {
    const double base = y_.log ? y_.lo : std::max(y_.lo, 0.0);
    const double top = py(y), bottom = py(base);
    cairo_save(cr_);
    cairo_rectangle(cr_, px(x0), top, px(x1) - px(x0), bottom - top);
    set_colour(cr_, colour);
    cairo_fill_preserve(cr_);
    set_colour(cr_, kBlack);
    cairo_set_line_width(cr_, outline_width);
    if (outline_width > 0) cairo_stroke(cr_);
    cairo_new_path(cr_);
    cairo_restore(cr_);
}

void Axes::text(const Vec2& at, const std::string& s, double size, double align) {
    draw_text(cr_, px(at.x()), py(at.y()), s, size, align);
}

void draw_marker(cairo_t* cr, double x, double y, const Rgb& colour, Marker shape, double size) {
    const double r = size / 2;
    cairo_save(cr);
    cairo_new_path(cr);
    switch (shape) {
        case Marker::dot:
            cairo_arc(cr, x, y, r, 0, kTwoPi);
            break;
        case Marker::square:
            cairo_rectangle(cr, x - r, y - r, size, size);
            break;
        case Marker::diamond:
            cairo_move_to(cr, x, y - r);
            cairo_line_to(cr, x + r, y);
            cairo_line_to(cr, x, y + r);
            cairo_line_to(cr, x - r, y);
            cairo_close_path(cr);
            break;
        case Marker::triangle:
            cairo_move_to(cr, x, y - r);
            cairo_line_to(cr, x + r, y + r);
            cairo_line_to(cr, x - r, y + r);
            cairo_close_path(cr);
            break;
        case Marker::cross:
            cairo_move_to(cr, x - r, y - r);
            cairo_line_to(cr, x + r, y + r);
            cairo_move_to(cr, x - r, y + r);
            cairo_line_to(cr, x + r, y - r);
            set_colour(cr, colour);
            cairo_set_line_width(cr, std::max(1.5, size / 5));
            cairo_stroke(cr);
            cairo_restore(cr);
            return;
    }
    set_colour(cr, colour);
    cairo_fill_preserve(cr);
    set_colour(cr, kBlack);
    cairo_set_line_width(cr, 0.8);
    cairo_stroke(cr);
    cairo_restore(cr);
}

void draw_text(cairo_t* cr, double x, double y, const std::string& s, double size, double align,
               const Rgb& colour) {
    if (s.empty()) return;
    cairo_save(cr);
    cairo_set_font_size(cr, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    set_colour(cr, colour);
    cairo_move_to(cr, x - align * e.x_advance, y);
    cairo_show_text(cr, s.c_str());
    cairo_new_path(cr);
    cairo_restore(cr);
}

void draw_legend(cairo_t* cr, double x, double top, std::span<const LegendEntry> entries,
                 double anchor) {
    if (entries.empty()) return;
    constexpr double kRow = 18, kSample = 26, kPad = 8, kSize = 12;
    cairo_save(cr);
    cairo_set_font_size(cr, kSize);
    double text_w = 0;
    for (const LegendEntry& e : entries) {
        cairo_text_extents_t ext;
        cairo_text_extents(cr, e.label.c_str(), &ext);
        text_w = std::max(text_w, ext.x_advance);
    }
    const double w = kPad * 3 + kSample + text_w;
    const double h = kPad * 2 + kRow * static_cast<double>(entries.size());
    const double x0 = x - anchor * w;
    cairo_rectangle(cr, x0, top, w, h);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_fill_preserve(cr);
    set_colour(cr, kGrey);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    for (std::size_t k = 0; k < entries.size(); ++k) {
        const LegendEntry& e = entries[k];
        const double y = top + kPad + kRow * (static_cast<double>(k) + 0.5);
        const double sx = x0 + kPad;
        if (e.filled) {
            cairo_rectangle(cr, sx + 4, y - 6, kSample - 8, 12);
            set_colour(cr, e.colour, e.fill_alpha);
            cairo_fill_preserve(cr);
            set_colour(cr, e.colour);
            cairo_set_line_width(cr, 0.6);
            cairo_stroke(cr);
        } else if (e.line) {
            cairo_save(cr);
            if (e.dashed) {
                const double dash[] = {5.0, 3.0};
                cairo_set_dash(cr, dash, 2, 0.0);
            }
            cairo_move_to(cr, sx, y);
            cairo_line_to(cr, sx + kSample, y);
            set_colour(cr, e.colour);
            cairo_set_line_width(cr, 2.0);
            cairo_stroke(cr);
            cairo_restore(cr);
        }
        if (e.has_marker) draw_marker(cr, sx + kSample / 2, y, e.colour, e.marker, 9);
        draw_text(cr, sx + kSample + kPad, y + 4, e.label, kSize);
    }
    cairo_restore(cr);
}

void draw_title(cairo_t* cr, double width, const std::string& title, const std::string& subtitle) {
    cairo_save(cr);
    cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    draw_text(cr, width / 2, 26, title, 17, 0.5);
    cairo_restore(cr);
    draw_text(cr, width / 2, 46, subtitle, 13, 0.5, Rgb{0.25, 0.25, 0.25});
}

}  // namespace matrvo::cli::plot
