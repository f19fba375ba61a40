// Shape file parsing and validation: every accepted and rejected case, and the shipped outlines.
#include "matrvo/shape_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "matrvo/input_error.hpp"
#include "matrvo/polygon.hpp"

namespace matrvo {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const json kSquare = json::parse(R"({"name": "sq", "vertices": [[0,0],[1,0],[1,1],[0,1]]})");

// Parses `text` and expects an InputError on `field` whose reason contains `reason_part`.
void expect_error(const json& j, const std::string& field, const std::string& reason_part) {
    try {
        parse_shape(j, "f.json");
        ADD_FAILURE() << "accepted: " << j.dump();
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "f.json");
        EXPECT_EQ(e.field(), field) << e.what();
        EXPECT_NE(e.reason().find(reason_part), std::string::npos) << e.what();
    }
}

json with_vertices(const json& vs) {
    json j = {{"name", "x"}};
    j["vertices"] = vs;
    return j;
}

TEST(ShapeFile, MinimalFormLoads) {
    const ShapeDef d = parse_shape(kSquare, "sq.json");
    EXPECT_EQ(d.name, "sq");
    ASSERT_EQ(d.vertices.size(), 4u);
    EXPECT_EQ(d.vertices[1], Vec2(1, 0));
    EXPECT_EQ(d.mass, 0.0);
    EXPECT_EQ(d.density, 0.0);
}

TEST(ShapeFile, ClockwiseIsNormalisedToCounterClockwise) {
    const json j = with_vertices({{0, 0}, {0, 2}, {3, 2}, {3, 0}});
    const ShapeDef d = parse_shape(j, "f.json");
    EXPECT_GT(signed_area(d.vertices), 0.0);
    EXPECT_DOUBLE_EQ(signed_area(d.vertices), 6.0);
    // Same vertex set, reversed order.
    for (const auto& v : j["vertices"])
        EXPECT_NE(std::find(d.vertices.begin(), d.vertices.end(), Vec2(v[0], v[1])),
                  d.vertices.end());
}

TEST(ShapeFile, MassAndDensity) {
    json j = kSquare;
    j["mass"] = 80;
    EXPECT_DOUBLE_EQ(parse_shape(j, "f").mass, 80.0);
    j.erase("mass");
    j["density"] = 20.0;
    const ShapeDef d = parse_shape(j, "f");
    EXPECT_DOUBLE_EQ(d.density, 20.0);
    EXPECT_DOUBLE_EQ(d.mass, 20.0);  // unit square
    j["mass"] = 3;
    expect_error(j, "/density", "not both");
}

TEST(ShapeFile, RejectsNonObjectAndMissingFields) {
    expect_error(json::array({1, 2}), "", "JSON object");
    expect_error(json{{"vertices", kSquare["vertices"]}}, "/name", "missing");
    expect_error(json{{"name", "x"}}, "/vertices", "missing");
    json j = kSquare;
    j["name"] = 5;
    expect_error(j, "/name", "string");
    j["name"] = "";
    expect_error(j, "/name", "empty");
    j["name"] = "a\nb";
    expect_error(j, "/name", "control");
}

TEST(ShapeFile, RejectsWrongVertexTypes) {
    expect_error(with_vertices("abc"), "/vertices", "array");
    expect_error(with_vertices(json::object()), "/vertices", "array");
    expect_error(with_vertices({{0, 0}, {1, 0}}), "/vertices", "at least 3");
    expect_error(with_vertices({{0, 0}, {1, 0}, "x"}), "/vertices/2", "[x, y]");
    expect_error(with_vertices({{0, 0}, {1, 0, 2}, {1, 1}}), "/vertices/1", "array of 3");
    expect_error(with_vertices({{0, 0}, {1}, {1, 1}}), "/vertices/1", "array of 1");
    expect_error(with_vertices({{0, 0}, {1, "0"}, {1, 1}}), "/vertices/1/1", "number");
    expect_error(with_vertices({{0, 0}, {1, 0}, {true, 1}}), "/vertices/2/0", "number");
    expect_error(with_vertices({{0, 0}, {1, 0}, {1, nullptr}}), "/vertices/2/1", "number");
}

TEST(ShapeFile, RejectsNonFiniteAndHugeNumbers) {
    // JSON has no NaN literal; a NaN or infinity can only arrive through a json value built in
    // code, or through a literal too large for a double.
    expect_error(with_vertices({{0, 0}, {1, 0}, {NAN, 1}}), "/vertices/2/0", "not finite");
    expect_error(with_vertices({{0, 0}, {INFINITY, 0}, {1, 1}}), "/vertices/1/0", "not finite");
    expect_error(with_vertices({{0, 0}, {1e5, 0}, {1, 1}}), "/vertices/1/0", "out of range");
    expect_error(with_vertices({{0, 0}, {1, 0}, {1, -1e300}}), "/vertices/2/1", "out of range");
}

TEST(ShapeFile, RejectsDuplicateConsecutivePoints) {
    expect_error(with_vertices({{0, 0}, {1, 0}, {1, 0}, {1, 1}}), "/vertices/2", "duplicate");
    expect_error(with_vertices({{0, 0}, {1, 0}, {1, 1}, {0, 0}}), "/vertices/3",
                 "repeats the first");
    expect_error(with_vertices({{0, 0}, {1, 0}, {1, 1e-8}, {1, 1}}), "/vertices/2", "duplicate");
}

TEST(ShapeFile, RejectsZeroArea) {
    expect_error(with_vertices({{0, 0}, {1, 0}, {2, 0}}), "/vertices", "zero area");
    expect_error(with_vertices({{0, 0}, {1, 1}, {3, 3}, {2, 2}}), "/vertices", "zero area");
    // Simple but absurdly thin: a triangle 1 m long and 1e-10 m high.
    expect_error(with_vertices({{0, 0}, {1, 0}, {0.5, 1e-10}}), "/vertices", "zero area");
}

TEST(ShapeFile, RejectsSelfIntersectionNamingEdges) {
    // Bow tie: edge 0 (v0->v1) crosses edge 2 (v2->v3).
    try {
        parse_shape(with_vertices({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), "f.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "/vertices/2");
        EXPECT_NE(e.reason().find("not simple"), std::string::npos);
        EXPECT_NE(e.reason().find("edge 0 (vertex 0 to 1)"), std::string::npos) << e.what();
        EXPECT_NE(e.reason().find("edge 2 (vertex 2 to 3)"), std::string::npos) << e.what();
    }
    // A vertex touching another edge, and a spike folding back on itself.
    expect_error(with_vertices({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}), "/vertices/2",
                 "not simple");
    expect_error(with_vertices({{0, 0}, {2, 0}, {2, 1}, {3, 1}, {2, 1}, {0, 1}}), "/vertices/4",
                 "vertex 4 repeats vertex 2");
    expect_error(with_vertices({{0, 0}, {3, 0}, {3, 1}, {4, 1}, {2, 1}, {0, 1}}), "/vertices/3",
                 "not simple");
}

// An agent's outline gets the checks of an obstacle's (geometry/outline_check.hpp): a keyhole
// that returns to a corner it already visited is named by the repeated vertex.
TEST(ShapeFile, RejectsAKeyholeNamingTheRepeatedVertex) {
    expect_error(with_vertices({{-1, -1},
                                {1, -1},
                                {1, 1},
                                {-1, 1},
                                {-1, -0.9},
                                {0.9, -0.9},
                                {0.9, 0.9},
                                {-0.9, 0.9},
                                {-0.9, -0.9},
                                {-1, -0.9}}),
                 "/vertices/9", "vertex 9 repeats vertex 4");
}

TEST(ShapeFile, RejectsAbsurdSize) {
    expect_error(with_vertices({{0, 0}, {0.005, 0}, {0, 0.005}}), "/vertices", "below 1 cm");
    expect_error(with_vertices({{0, 0}, {200, 0}, {0, 1}}), "/vertices", "exceeds 100 m");
    // Millimetres instead of metres (a 4.5 m car typed as 4500).
    expect_error(with_vertices({{-2250, -900}, {2250, -900}, {2250, 900}, {-2250, 900}}),
                 "/vertices", "exceeds 100 m");
}

TEST(ShapeFile, RejectsBadMassAndDensity) {
    json j = kSquare;
    j["mass"] = -1;
    expect_error(j, "/mass", "positive");
    j["mass"] = 0;
    expect_error(j, "/mass", "positive");
    j["mass"] = "heavy";
    expect_error(j, "/mass", "number");
    j.erase("mass");
    j["density"] = -3.5;
    expect_error(j, "/density", "positive");
}

// Random outlines on a coarse grid (many self-intersect, repeat points or are collinear): the
// parser either accepts a simple counter-clockwise polygon with the same vertex set or throws
// InputError, never anything else; and it accepts exactly the simple ones. The grid step is a
// power of two so that collinear points are exactly collinear: a fold that rounding bends by
// 1e-17 rad is a spike, refused on purpose (geometry/outline_check.hpp), not a simple polygon.
TEST(ShapeFile, RandomOutlinesAcceptedIffSimple) {
    std::mt19937 rng(17);
    std::uniform_int_distribution<int> g(0, 5), nv(3, 8);
    int accepted = 0, rejected = 0;
    for (int k = 0; k < 3000; ++k) {
        json vs = json::array();
        Polygon p;
        const int n = nv(rng);
        for (int i = 0; i < n; ++i) {
            p.emplace_back(0.125 * g(rng), 0.125 * g(rng));
            vs.push_back({p.back().x(), p.back().y()});
        }
        bool ok = false;
        try {
            const ShapeDef d = parse_shape(with_vertices(vs), "r.json");
            ok = true;
            ASSERT_EQ(d.vertices.size(), p.size());
            ASSERT_GT(signed_area(d.vertices), 0.0);
            ASSERT_NEAR(area(d.vertices), area(p), 1e-12);
        } catch (const InputError& e) {
            EXPECT_EQ(e.file(), "r.json");
        }
        ASSERT_EQ(ok, is_simple(p) && area(p) > 1e-6) << vs.dump();
        (ok ? accepted : rejected)++;
    }
    EXPECT_GT(accepted, 100);
    EXPECT_GT(rejected, 100);
}

// File-level errors name the file.
class ShapeFileOnDisk : public ::testing::Test {
  protected:
    fs::path dir = fs::path(MATRVO_TEST_TMP) / "shape_file";
    void SetUp() override { fs::create_directories(dir); }
    fs::path write(const std::string& name, const std::string& text) {
        const fs::path p = dir / name;
        std::ofstream(p) << text;
        return p;
    }
};

TEST_F(ShapeFileOnDisk, MissingFileAndBadJson) {
    try {
        load_shape_file(dir / "nope.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(e.file().find("nope.json"), std::string::npos);
        EXPECT_NE(e.reason().find("not found"), std::string::npos);
    }
    const fs::path bad = write("bad.json", "{\"name\": \"x\", \"vertices\": [[0,0],[1,0],]}");
    try {
        load_shape_file(bad);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), bad.string());
        EXPECT_NE(e.reason().find("not valid JSON"), std::string::npos) << e.what();
        EXPECT_NE(e.reason().find("line 1"), std::string::npos) << e.what();
    }
    EXPECT_THROW(load_shape_file(dir), InputError);  // a directory
    // A literal too large for a double is a JSON-level error (nlohmann refuses to parse it).
    const fs::path big = write("big.json", R"({"name":"x","vertices":[[0,0],[1e400,0],[1,1]]})");
    try {
        load_shape_file(big);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), big.string());
        EXPECT_NE(e.reason().find("1e400"), std::string::npos) << e.what();
    }
    const fs::path ok = write("ok.json", kSquare.dump());
    EXPECT_EQ(load_shape_file(ok).name, "sq");
}

// Every shipped outline loads, is simple and counter-clockwise, has a mass, and has the
// dimensions its description promises (within a few centimetres of the real vehicle).
TEST(ShippedShapes, AllLoadWithRealisticDimensions) {
    struct Expect {
        const char* name;
        double length, width;
        bool convex;
    };
    const Expect expect[] = {
        {"sedan", 4.5, 1.8, true},           {"suv", 4.8, 1.95, true},
        {"bus", 12.0, 2.55, true},           {"truck_trailer", 16.5, 2.55, false},
        {"bicycle", 1.8, 0.6, false},        {"motorcycle", 2.2, 0.8, false},
        {"pedestrian", 0.3, 0.5, false},     {"wheelchair", 1.1, 0.7, false},
        {"l_robot", 1.0, 0.8, false},        {"forklift", 3.4, 1.1, false},
        {"car_open_doors", 4.5, 3.7, false}, {"delivery_robot", 0.7, 0.57, true},
        {"van", 5.3, 2.47, false},
    };
    int count = 0;
    for (const auto& e : expect) {
        SCOPED_TRACE(e.name);
        const ShapeDef d = load_shape_file(fs::path(MATRVO_ASSETS_DIR) / "shapes" /
                                           (std::string(e.name) + ".json"));
        EXPECT_EQ(d.name, e.name);
        EXPECT_TRUE(is_simple(d.vertices));
        EXPECT_GT(signed_area(d.vertices), 0.0);
        EXPECT_GT(d.mass, 0.0);
        const Box2 b = bounding_box(d.vertices);
        EXPECT_NEAR(b.size().x(), e.length, 0.03);
        EXPECT_NEAR(b.size().y(), e.width, 0.03);
        // Centred on the footprint.
        EXPECT_NEAR(b.center().norm(), 0.0, 1e-3);
        const bool convex = convex_hull(d.vertices).size() == d.vertices.size();
        EXPECT_EQ(convex, e.convex);
        ++count;
    }
    // No shipped file is left untested.
    int files = 0;
    for (const auto& f : fs::directory_iterator(fs::path(MATRVO_ASSETS_DIR) / "shapes"))
        files += f.path().extension() == ".json";
    EXPECT_EQ(files, count);
}

TEST(ShapeModel, CarriesOutlineAreaMassAndProxies) {
    json j = with_vertices({{-2, -1}, {-2, 1}, {2, 1}, {2, -1}});  // clockwise
    j["density"] = 10;
    const ShapeModel m = make_shape_model(parse_shape(j, "f"));
    EXPECT_DOUBLE_EQ(m.area, 8.0);
    EXPECT_DOUBLE_EQ(m.mass, 80.0);
    EXPECT_GT(signed_area(m.outline), 0.0);
    EXPECT_FALSE(m.ctmat.circles.empty());
    EXPECT_FALSE(m.ctmat.tuples.empty());
    for (const Vec2& v : m.outline) {
        EXPECT_LE((v - m.disc.c).norm(), m.disc.r * (1 + 1e-9));
        const Vec2 q =
            rotate(v - m.ellipse.c, std::cos(m.ellipse.angle), -std::sin(m.ellipse.angle));
        EXPECT_LE(std::pow(q.x() / m.ellipse.a, 2) + std::pow(q.y() / m.ellipse.b, 2), 1 + 1e-9);
    }
}

}  // namespace
}  // namespace matrvo
