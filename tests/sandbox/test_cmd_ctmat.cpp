// `sandbox ctmat` end to end: runs the built executable and checks its output against
// independent computations (containment of the outline by the printed circles and tuples,
// areas from the printed polygon, proxies containing every vertex).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "matrvo/shape_file.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct CliRun {
    int code = -1;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// One scratch directory per test: ctest runs tests as parallel processes.
fs::path tmp_dir() {
    const fs::path d = fs::path(MATRVO_TEST_TMP) / "cmd_ctmat" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(d);
    return d;
}

CliRun run_ctmat(const std::string& args) {
    const fs::path out = tmp_dir() / "stdout.txt", err = tmp_dir() / "stderr.txt";
    const std::string cmd = std::string("'") + MATRVO_SANDBOX_EXE + "' ctmat " + args + " >'" +
                            out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    CliRun r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

std::string shape(const std::string& name) {
    return (fs::path(MATRVO_ASSETS_DIR) / "shapes" / (name + ".json")).string();
}

std::vector<std::string> shipped_names() {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(fs::path(MATRVO_ASSETS_DIR) / "shapes"))
        if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

using Vec = std::array<double, 2>;
struct Disc {
    Vec c;
    double r;
};

// Distance from p to the convex hull of two discs, minus nothing: the hull is the union over
// t in [0, 1] of discs with centre and radius interpolated linearly, and |p - c(t)| - r(t) is
// convex in t, so a ternary search finds its minimum. Independent of the engine's tuple code.
double hull_excess(const Disc& a, const Disc& b, const Vec& p) {
    auto f = [&](double t) {
        const double cx = (1 - t) * a.c[0] + t * b.c[0], cy = (1 - t) * a.c[1] + t * b.c[1];
        return std::hypot(p[0] - cx, p[1] - cy) - ((1 - t) * a.r + t * b.r);
    };
    double lo = 0.0, hi = 1.0;
    for (int k = 0; k < 200; ++k) {
        const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
        if (f(m1) < f(m2))
            hi = m2;
        else
            lo = m1;
    }
    return std::min({f(0.0), f(1.0), f(0.5 * (lo + hi))});
}

// Area of the convex hull of two discs: with d the distance of the centres, the outer tangents
// make the angle alpha = asin((r1 - r2) / d) with the centre line and have length L = d cos alpha;
// the hull is a sector of disc 1 of angle pi + 2 alpha, one of disc 2 of angle pi - 2 alpha and two
// right trapezoids of parallel sides r1, r2 and height L. One disc inside the other: its area.
double hull_area(const Disc& a, const Disc& b) {
    const Disc& big = a.r >= b.r ? a : b;
    const Disc& small = a.r >= b.r ? b : a;
    const double d = std::hypot(a.c[0] - b.c[0], a.c[1] - b.c[1]);
    if (d + small.r <= big.r) return std::numbers::pi * big.r * big.r;
    const double alpha = std::asin((big.r - small.r) / d);
    const double len = d * std::cos(alpha);
    return 0.5 * big.r * big.r * (std::numbers::pi + 2 * alpha) +
           0.5 * small.r * small.r * (std::numbers::pi - 2 * alpha) + (big.r + small.r) * len;
}

TEST(CmdCtmatCheck, HullAreaKnownAnswers) {
    // Stadium: two unit discs 2 apart: pi + 2 x 2.
    EXPECT_NEAR(hull_area({{-1, 0}, 1}, {{1, 0}, 1}), std::numbers::pi + 4.0, 1e-12);
    // A disc inside the other, and one disc with itself.
    EXPECT_NEAR(hull_area({{0, 0}, 2}, {{0.5, 0}, 1}), 4 * std::numbers::pi, 1e-12);
    EXPECT_NEAR(hull_area({{3, 1}, 0.5}, {{3, 1}, 0.5}), 0.25 * std::numbers::pi, 1e-12);
    // Radii 2 and 1 at distance 2: alpha = 30 degrees, L = sqrt 3:
    // 2 (pi + pi/3) + 0.5 (pi - pi/3) + 3 sqrt 3 = 3 pi + 3 sqrt 3.
    EXPECT_NEAR(hull_area({{0, 0}, 2}, {{2, 0}, 1}), 3 * std::numbers::pi + 3 * std::sqrt(3.0),
                1e-12);
}

// Whole-document checks on one shape of the --json output.
void check_shape_json(const json& s) {
    SCOPED_TRACE(s.at("name").get<std::string>());
    std::vector<Vec> poly;
    for (const auto& v : s.at("polygon"))
        poly.push_back({v.at(0).get<double>(), v.at(1).get<double>()});
    ASSERT_GE(poly.size(), 3u);
    std::vector<Disc> circles;
    for (const auto& c : s.at("circles"))
        circles.push_back(
            {{c.at("x").get<double>(), c.at("y").get<double>()}, c.at("r").get<double>()});
    ASSERT_FALSE(circles.empty());
    std::vector<std::pair<int, int>> tuples;
    for (const auto& t : s.at("tuples")) {
        ASSERT_EQ(t.size(), 2u);
        const int i = t.at(0), j = t.at(1);
        ASSERT_GE(i, 0);
        ASSERT_GE(j, 0);
        ASSERT_LT(i, static_cast<int>(circles.size()));
        ASSERT_LT(j, static_cast<int>(circles.size()));
        tuples.emplace_back(i, j);
    }
    ASSERT_FALSE(tuples.empty());
    if (circles.size() == 1) {
        ASSERT_EQ(tuples.size(), 1u);
        EXPECT_EQ(tuples[0], std::make_pair(0, 0));
    }

    // The polygon is the validated outline: counter-clockwise, same vertices as the file
    // (possibly reversed), and its area is the printed one.
    double twice = 0.0, size = 0.0;
    for (std::size_t k = 0; k < poly.size(); ++k) {
        const Vec &p = poly[k], &q = poly[(k + 1) % poly.size()];
        twice += p[0] * q[1] - q[0] * p[1];
        for (const Vec& w : poly) size = std::max(size, std::hypot(p[0] - w[0], p[1] - w[1]));
    }
    EXPECT_GT(twice, 0.0);
    const double area = s.at("area").get<double>();
    EXPECT_NEAR(0.5 * twice, area, 1e-12 * area);

    // Theorem 1 on the printed numbers: every vertex and sampled edge point lies in a tuple.
    const double tol = 1e-9 * size;
    for (std::size_t k = 0; k < poly.size(); ++k) {
        const Vec &p = poly[k], &q = poly[(k + 1) % poly.size()];
        for (int m = 0; m < 40; ++m) {
            const double t = m / 40.0;
            const Vec x = {p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])};
            double best = 1e300;
            for (const auto& [i, j] : tuples)
                best = std::min(best, hull_excess(circles[i], circles[j], x));
            ASSERT_LE(best, tol) << "vertex " << k << " t " << t;
        }
    }

    // Proxies contain every vertex, and the ratios are the proxies' areas over the polygon's.
    const json& d = s.at("disc");
    const double dr = d.at("r");
    const json& e = s.at("ellipse");
    const double ea = e.at("a"), eb = e.at("b"), ang = e.at("angle");
    for (const Vec& v : poly) {
        EXPECT_LE(std::hypot(v[0] - d.at("x").get<double>(), v[1] - d.at("y").get<double>()),
                  dr * (1 + 1e-9));
        const double dx = v[0] - e.at("x").get<double>(), dy = v[1] - e.at("y").get<double>();
        const double u = std::cos(ang) * dx + std::sin(ang) * dy;
        const double w = -std::sin(ang) * dx + std::cos(ang) * dy;
        EXPECT_LE((u / ea) * (u / ea) + (w / eb) * (w / eb), 1 + 1e-9);
    }
    const json& ratio = s.at("area_ratio");
    EXPECT_NEAR(ratio.at("disc").get<double>(), std::numbers::pi * dr * dr / area, 1e-12);
    EXPECT_NEAR(ratio.at("ellipse").get<double>(), std::numbers::pi * ea * eb / area, 1e-12);
    // The union of tuples contains the polygon, so its area ratio is at least 1 (up to the
    // documented integration error); it is at least the largest tuple's and at most the sum of
    // the tuple areas.
    const double ctmat_ratio = ratio.at("ctmat").get<double>();
    EXPECT_GE(ctmat_ratio, 1.0 - 1e-3);
    double sum = 0.0, largest = 0.0;
    for (const auto& [i, j] : tuples) {
        const double a = hull_area(circles[i], circles[j]);
        sum += a;
        largest = std::max(largest, a);
    }
    EXPECT_LE(ctmat_ratio, sum / area * (1 + 1e-3));
    EXPECT_GE(ctmat_ratio, largest / area * (1 - 1e-3));
}

// The containment check above is only as good as hull_excess: known answers for a stadium
// (discs of radius 1 at x = -1 and x = 1) and for a cone-like hull of unequal discs.
TEST(CmdCtmatCheck, HullExcessKnownAnswers) {
    const Disc a{{-1, 0}, 1}, b{{1, 0}, 1};
    EXPECT_NEAR(hull_excess(a, b, {0, 0}), -1.0, 1e-9);
    EXPECT_NEAR(hull_excess(a, b, {0, 1}), 0.0, 1e-9);
    EXPECT_NEAR(hull_excess(a, b, {0.5, 2}), 1.0, 1e-9);
    EXPECT_NEAR(hull_excess(a, b, {3, 0}), 1.0, 1e-9);
    EXPECT_NEAR(hull_excess(a, b, {-1, -1.5}), 0.5, 1e-9);
    // Big disc r = 2 at the origin, small r = 1 at (4, 0): the tangent line touches the big
    // disc at angle acos(1/4); a point just outside that line between the discs is outside.
    const Disc big{{0, 0}, 2}, small{{4, 0}, 1};
    const double ca = 0.25, sa = std::sqrt(1 - ca * ca);
    const Vec t1 = {2 * ca, 2 * sa}, t2 = {4 + ca, sa};  // tangent points
    const Vec mid = {0.5 * (t1[0] + t2[0]), 0.5 * (t1[1] + t2[1])};
    EXPECT_NEAR(hull_excess(big, small, mid), 0.0, 1e-9);
    EXPECT_NEAR(hull_excess(big, small, {mid[0] + 0.01 * ca, mid[1] + 0.01 * sa}), 0.01, 1e-9);
}

TEST(CmdCtmat, JsonForEveryShippedShapeContainsTheOutline) {
    std::string args = "--json";
    for (const auto& n : shipped_names()) args += " '" + shape(n) + "'";
    const CliRun r = run_ctmat(args);
    ASSERT_EQ(r.code, 0) << r.err;
    const json doc = json::parse(r.out);  // one document, nothing else on stdout
    ASSERT_EQ(doc.at("shapes").size(), shipped_names().size());
    for (const auto& s : doc.at("shapes")) check_shape_json(s);
}

TEST(CmdCtmat, JsonNumbersRoundTripTheValidatedOutline) {
    const CliRun r = run_ctmat("--json '" + shape("car_open_doors") + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    const json s = json::parse(r.out).at("shapes").at(0);
    const matrvo::ShapeDef def = matrvo::load_shape_file(shape("car_open_doors"));
    ASSERT_EQ(s.at("polygon").size(), def.vertices.size());
    for (std::size_t k = 0; k < def.vertices.size(); ++k) {
        EXPECT_EQ(s["polygon"][k][0].get<double>(), def.vertices[k].x());  // bit-exact
        EXPECT_EQ(s["polygon"][k][1].get<double>(), def.vertices[k].y());
    }
}

TEST(CmdCtmat, TableHasOneRowPerShapeMatchingTheJson) {
    const CliRun t = run_ctmat("'" + shape("sedan") + "' '" + shape("l_robot") + "'");
    ASSERT_EQ(t.code, 0) << t.err;
    const CliRun j = run_ctmat("--json '" + shape("sedan") + "' '" + shape("l_robot") + "'");
    ASSERT_EQ(j.code, 0) << j.err;
    const json doc = json::parse(j.out);
    std::istringstream lines(t.out);
    std::string header, line;
    std::getline(lines, header);
    EXPECT_NE(header.find("CTMAT"), std::string::npos);
    EXPECT_NE(header.find("ellipse"), std::string::npos);
    for (const auto& s : doc["shapes"]) {
        ASSERT_TRUE(std::getline(lines, line));
        std::istringstream row(line);
        std::string name;
        std::size_t tuples = 0, circles = 0;
        double area = 0, rc = 0, rd = 0, re = 0;
        row >> name >> tuples >> circles >> area >> rc >> rd >> re;
        EXPECT_EQ(name, s["name"].get<std::string>());
        EXPECT_EQ(tuples, s["tuples"].size());
        EXPECT_EQ(circles, s["circles"].size());
        EXPECT_NEAR(area, s["area"].get<double>(), 1e-4);
        EXPECT_NEAR(rc, s["area_ratio"]["ctmat"].get<double>(), 1e-3);
        EXPECT_NEAR(rd, s["area_ratio"]["disc"].get<double>(), 1e-3);
        EXPECT_NEAR(re, s["area_ratio"]["ellipse"].get<double>(), 1e-3);
    }
}

TEST(CmdCtmat, BadFileIsReportedAndTheOthersStillProcessed) {
    const fs::path bad = tmp_dir() / "bowtie.json";
    std::ofstream(bad) << R"({"name": "bowtie", "vertices": [[0,0],[1,1],[1,0],[0,1]]})";
    const fs::path missing = tmp_dir() / "does_not_exist.json";
    const CliRun r =
        run_ctmat("'" + bad.string() + "' '" + missing.string() + "' '" + shape("bus") + "'");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(bad.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("not simple"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(missing.string()), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("bus"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("bowtie"), std::string::npos);

    const CliRun j = run_ctmat("--json '" + bad.string() + "' '" + shape("bus") + "'");
    EXPECT_EQ(j.code, 2);
    const json doc = json::parse(j.out);  // still one valid document
    ASSERT_EQ(doc["shapes"].size(), 1u);
    EXPECT_EQ(doc["shapes"][0]["name"], "bus");
    // The bad input file is untouched.
    EXPECT_EQ(slurp(bad), R"({"name": "bowtie", "vertices": [[0,0],[1,1],[1,0],[0,1]]})");
}

TEST(CmdCtmat, BadOptionsFail) {
    EXPECT_NE(run_ctmat("--no-such-option '" + shape("sedan") + "'").code, 0);
    EXPECT_NE(run_ctmat("--phi -1 '" + shape("sedan") + "'").code, 0);
    EXPECT_NE(run_ctmat("--phi nan '" + shape("sedan") + "'").code, 0);
    EXPECT_NE(run_ctmat("--max-tuples x '" + shape("sedan") + "'").code, 0);
    EXPECT_NE(run_ctmat("").code, 0);  // no shape given
}

TEST(CmdCtmat, MaxTuplesCapsTheCount) {
    const CliRun r =
        run_ctmat("--json --max-tuples 1 '" + shape("l_robot") + "' '" + shape("forklift") + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    const json doc = json::parse(r.out);  // a named document: a range over a temporary's member
                                          // would outlive the temporary
    for (const auto& s : doc["shapes"]) {
        EXPECT_EQ(s["tuples"].size(), 1u);
        check_shape_json(s);
    }
}

TEST(CmdCtmat, SvgPicturesAreWrittenIntoANewDirectory) {
    const fs::path dir = tmp_dir() / "svg" / "nested";
    fs::remove_all(tmp_dir() / "svg");
    const CliRun r = run_ctmat("--svg '" + dir.string() + "' --json '" + shape("sedan") + "' '" +
                               shape("forklift") + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    const json doc = json::parse(r.out);
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(dir)) files.push_back(e.path().filename().string());
    std::sort(files.begin(), files.end());
    EXPECT_EQ(files, (std::vector<std::string>{"forklift.svg", "sedan.svg"}));  // no temp files
    for (const auto& s : doc["shapes"]) {
        const std::string svg = slurp(dir / (s["name"].get<std::string>() + ".svg"));
        EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
        EXPECT_NE(svg.find("</svg>"), std::string::npos);
        auto count = [&svg](const std::string& needle) {
            std::size_t n = 0;
            for (auto p = svg.find(needle); p != std::string::npos; p = svg.find(needle, p + 1))
                ++n;
            return n;
        };
        // One element per tuple and per medial circle, plus the proxies and a legend.
        EXPECT_EQ(count("class=\"tuple\""), s["tuples"].size());
        EXPECT_EQ(count("class=\"medial\""), s["circles"].size());
        EXPECT_EQ(count("class=\"disc\""), 1u);
        EXPECT_EQ(count("class=\"ellipse\""), 1u);
        EXPECT_EQ(count("class=\"outline\""), 1u);
        EXPECT_NE(svg.find("ellipse, ratio"), std::string::npos);
    }
}

TEST(CmdCtmat, DirectoryArgumentMeansItsShapeFiles) {
    const CliRun r =
        run_ctmat("--json '" + (fs::path(MATRVO_ASSETS_DIR) / "shapes").string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(json::parse(r.out)["shapes"].size(), shipped_names().size());
}

}  // namespace
