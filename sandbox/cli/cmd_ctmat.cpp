// `sandbox ctmat SHAPE.json... [--phi F] [--max-tuples K] [--spacing S] [--json] [--svg DIR]`:
// builds each outline's CTMAT (paper Sec. 3) and its disc/ellipse proxies and reports how
// tightly each representation fits: area ratio = proxy area / polygon area.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "cli/option_checks.hpp"
#include "cli/svg_shape.hpp"
#include "cli/svg_writer.hpp"
#include "command.hpp"
#include "geometry/atomic_file.hpp"
#include "matrvo/ctmat_measure.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/limits.hpp"
#include "matrvo/polygon.hpp"
#include "matrvo/shape_file.hpp"

namespace matrvo::cli {
namespace {

namespace fs = std::filesystem;
using ordered_json = nlohmann::ordered_json;

struct CtmatArgs {
    std::vector<std::string> files;
    double phi = 1.0;
    int max_tuples = 0;
    double spacing = 0.0;
    bool json = false;
    std::string svg_dir;
};

struct Result {
    ShapeModel model;
    AreaRatios ratios;
    double build_ms = 0.0;
};

// A directory given on the command line stands for its *.json files, in name order; one without
// any is an error (InputError naming it), not an empty table. Anything else is a shape file,
// checked when it is read (a FIFO, a device: "not a regular file").
std::vector<fs::path> shape_files(const std::string& arg) {
    std::error_code ec;
    if (!fs::is_directory(arg, ec)) return {fs::path(arg)};
    std::vector<fs::path> in_dir;
    for (const auto& e : fs::directory_iterator(arg, ec))
        if (e.path().extension() == ".json") in_dir.push_back(e.path());
    if (ec) throw InputError(arg, "", "cannot list the directory: " + ec.message());
    if (in_dir.empty()) throw InputError(arg, "", "a directory without shape files (*.json)");
    std::sort(in_dir.begin(), in_dir.end());
    return in_dir;
}

// `--spacing S` asks for perimeter / S boundary samples; past limits::kMaxBoundarySamples the
// build would take minutes, so the shape is refused (naming the smallest spacing it takes).
void check_sample_count(const ShapeDef& def, double spacing, const fs::path& file) {
    if (spacing <= 0.0) return;  // automatic: 2 % of the diameter
    const double p = perimeter(def.vertices);
    if (p / spacing <= limits::kMaxBoundarySamples) return;
    throw InputError(file.string(), "--spacing",
                     detail::format_number(spacing) + " m gives " +
                         detail::format_number(std::ceil(p / spacing)) +
                         " boundary samples on this outline (perimeter " +
                         detail::format_number(p) + " m); the limit is " +
                         std::to_string(limits::kMaxBoundarySamples) + ", a spacing of at least " +
                         detail::format_number(p / limits::kMaxBoundarySamples) + " m");
}

// Model build time (CTMAT + disc + ellipse). A single run of a millisecond task is noisy, so
// quick builds are repeated and the fastest run is reported.
Result build(const ShapeDef& def, const CtmatOptions& opt) {
    using clock = std::chrono::steady_clock;
    Result r;
    double best = 1e300;
    for (int run = 0; run < 5; ++run) {
        const auto t0 = clock::now();
        ShapeModel m = make_shape_model(def, opt);
        const double ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
        if (run == 0) r.model = std::move(m);
        best = std::min(best, ms);
        if (best > 20.0 || run >= 2) break;
    }
    r.build_ms = best;
    const double a = r.model.area;
    r.ratios.ctmat = ctmat_area(r.model.ctmat) / a;
    r.ratios.disc = std::numbers::pi * r.model.disc.r * r.model.disc.r / a;
    r.ratios.ellipse = std::numbers::pi * r.model.ellipse.a * r.model.ellipse.b / a;
    return r;
}

ordered_json to_json(const Result& r) {
    const ShapeModel& m = r.model;
    ordered_json s;
    s["name"] = m.name;
    ordered_json poly = ordered_json::array();
    for (const Vec2& v : m.outline) poly.push_back({v.x(), v.y()});
    s["polygon"] = std::move(poly);
    ordered_json circles = ordered_json::array();
    for (const Circle& c : m.ctmat.circles)
        circles.push_back({{"x", c.c.x()}, {"y", c.c.y()}, {"r", c.r}});
    s["circles"] = std::move(circles);
    ordered_json tuples = ordered_json::array();
    for (const TupleIndex& t : m.ctmat.tuples) tuples.push_back({t.i, t.j});
    s["tuples"] = std::move(tuples);
    s["area"] = m.area;
    s["mass"] = m.mass;
    s["area_ratio"] = {
        {"ctmat", r.ratios.ctmat}, {"disc", r.ratios.disc}, {"ellipse", r.ratios.ellipse}};
    s["disc"] = {{"x", m.disc.c.x()}, {"y", m.disc.c.y()}, {"r", m.disc.r}};
    s["ellipse"] = {{"x", m.ellipse.c.x()},
                    {"y", m.ellipse.c.y()},
                    {"a", m.ellipse.a},
                    {"b", m.ellipse.b},
                    {"angle", m.ellipse.angle}};
    s["build_ms"] = r.build_ms;
    return s;
}

void print_header() {
    std::printf("%-16s %6s %7s %10s %7s %7s %7s %9s\n", "shape", "tuples", "circles", "area m^2",
                "CTMAT", "disc", "ellipse", "build ms");
}

void print_row(const Result& r) {
    std::printf("%-16s %6zu %7zu %10.4f %7.3f %7.3f %7.3f %9.3f\n", r.model.name.c_str(),
                r.model.ctmat.tuples.size(), r.model.ctmat.circles.size(), r.model.area,
                r.ratios.ctmat, r.ratios.disc, r.ratios.ellipse, r.build_ms);
    std::fflush(stdout);
}

// DIR/<name>.svg; a second shape of the same name gets <name>-2.svg rather than overwriting
// the first one's picture from this run.
fs::path svg_path(const fs::path& dir, const std::string& name, std::set<std::string>& used) {
    const std::string stem = safe_file_stem(name);
    std::string file = stem + ".svg";
    for (int k = 2; used.count(file); ++k) file = stem + "-" + std::to_string(k) + ".svg";
    used.insert(file);
    return dir / file;
}

int run_ctmat(const CtmatArgs& args) {
    CtmatOptions opt;
    opt.phi = args.phi;
    opt.max_tuples = args.max_tuples;
    opt.sample_spacing = args.spacing;

    fs::path svg_dir;
    if (!args.svg_dir.empty()) {
        svg_dir = args.svg_dir;
        std::error_code ec;
        fs::create_directories(svg_dir, ec);
        if (!fs::is_directory(svg_dir, ec))
            throw InputError(args.svg_dir, "--svg", "cannot create the output directory");
    }

    int rc = 0;
    ordered_json doc = {{"shapes", ordered_json::array()}};
    std::set<std::string> used_svg;
    if (!args.json) print_header();
    std::vector<fs::path> files;
    for (const std::string& arg : args.files) {
        try {
            const std::vector<fs::path> more = shape_files(arg);
            files.insert(files.end(), more.begin(), more.end());
        } catch (const InputError& e) {
            std::cerr << "error: " << e.what() << "\n";
            rc = 2;
        }
    }
    for (const fs::path& file : files) {
        try {
            const ShapeDef def = load_shape_file(file);
            check_sample_count(def, args.spacing, file);
            const Result r = build(def, opt);
            if (args.json)
                doc["shapes"].push_back(to_json(r));
            else
                print_row(r);
            if (!svg_dir.empty()) {
                const fs::path svg = svg_path(svg_dir, r.model.name, used_svg);
                refuse_overwriting(svg, file, "--svg");
                write_file_atomically(svg, shape_svg(r.model, r.ratios), "--svg");
            }
        } catch (const InputError& e) {
            std::cerr << "error: " << e.what() << "\n";
            rc = std::max(rc, 2);
        } catch (const std::exception& e) {
            // Not the user's input: a failure of the builder or of the file system.
            std::cerr << "error: " << file.string() << ": " << e.what() << "\n";
            rc = rc == 0 ? 1 : rc;
        }
    }
    if (args.json) std::cout << doc.dump(2) << "\n";
    return rc;
}

Register reg([](CLI::App& app) {
    auto args = std::make_shared<CtmatArgs>();
    auto* sub = app.add_subcommand(
        "ctmat",
        "Build the CTMAT, disc and ellipse of shape outlines and report their area ratios");
    sub->add_option("shapes", args->files, "Shape files (JSON outlines) or directories of them")
        ->required();
    sub->add_option("--phi", args->phi, "Gamma filter threshold (paper Eq. 1)")
        ->check(number_in(0.0, 1e300, /*lo_open=*/true))
        ->capture_default_str();
    sub->add_option("--max-tuples", args->max_tuples,
                    "Merge tuples until at most K remain (0: no cap)")
        ->check(integer_in(0, limits::kMaxTuples))
        ->capture_default_str();
    sub->add_option("--spacing", args->spacing,
                    "Boundary sample spacing in metres (0: 2 % of the diameter); at most 2000 "
                    "samples per outline")
        ->check(number_in(0.0, limits::kMaxShapeDiameter))
        ->capture_default_str();
    sub->add_flag("--json", args->json, "Print one JSON document instead of the table");
    sub->add_option("--svg", args->svg_dir, "Write DIR/<name>.svg per shape (DIR is created)");
    sub->callback([args] { exit_code() = run_ctmat(*args); });
});

}  // namespace
}  // namespace matrvo::cli
