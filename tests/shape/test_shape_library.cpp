// Shape library: lookup by name field and by file stem, caching, errors, thread safety.
#include "matrvo/shape_library.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "matrvo/input_error.hpp"

namespace matrvo {
namespace {

namespace fs = std::filesystem;

class ShapeLibraryTest : public ::testing::Test {
  protected:
    fs::path dir = fs::path(MATRVO_TEST_TMP) / "shape_library";
    void SetUp() override {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void write(const std::string& file, const std::string& text) {
        std::ofstream(dir / file) << text;
    }
    static std::string square(const std::string& name, double s = 1.0) {
        const std::string v = std::to_string(s);
        return R"({"name": ")" + name + R"(", "vertices": [[0,0],[)" + v + R"(,0],[)" + v + "," +
               v + R"(],[0,)" + v + "]]}";
    }
};

TEST_F(ShapeLibraryTest, FindsByNameFieldAndByStem) {
    write("a.json", square("alpha"));
    write("beta.json", square("beta"));
    write("notes.txt", "not a shape");
    ShapeLibrary lib(dir);
    EXPECT_EQ(lib.find("alpha"), dir / "a.json");
    EXPECT_EQ(lib.find("beta"), dir / "beta.json");
    EXPECT_EQ(lib.names(), (std::vector<std::string>{"alpha", "beta"}));
    EXPECT_TRUE(lib.contains("alpha"));
    EXPECT_FALSE(lib.contains("gamma"));
    // The stem works too when the name field differs.
    EXPECT_EQ(lib.find("a"), dir / "a.json");
}

TEST_F(ShapeLibraryTest, UnknownNameListsKnownOnes) {
    write("a.json", square("alpha"));
    ShapeLibrary lib(dir);
    try {
        lib.get("zebra");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), dir.string());
        EXPECT_NE(e.reason().find("unknown shape \"zebra\""), std::string::npos) << e.what();
        EXPECT_NE(e.reason().find("alpha"), std::string::npos) << e.what();
    }
    EXPECT_THROW(lib.get("../a"), InputError);  // no escape from the directory
}

TEST_F(ShapeLibraryTest, AmbiguousNameIsAnError) {
    write("a.json", square("same"));
    write("b.json", square("same", 2.0));
    ShapeLibrary lib(dir);
    try {
        lib.find("same");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(e.reason().find("a.json"), std::string::npos);
        EXPECT_NE(e.reason().find("b.json"), std::string::npos);
    }
    EXPECT_TRUE(lib.names().empty());
}

TEST_F(ShapeLibraryTest, InvalidFileReportsItsOwnError) {
    write("broken.json", R"({"name": "broken", "vertices": [[0,0],[1,0]]})");
    ShapeLibrary lib(dir);
    EXPECT_TRUE(lib.names().empty());
    try {
        lib.get("broken");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), (dir / "broken.json").string());
        EXPECT_EQ(e.field(), "/vertices");
    }
}

TEST_F(ShapeLibraryTest, CachesModelsPerOptions) {
    write("a.json", square("alpha"));
    ShapeLibrary lib(dir);
    const auto m1 = lib.get("alpha");
    const auto m2 = lib.get("alpha");
    EXPECT_EQ(m1.get(), m2.get());  // one shared model
    EXPECT_EQ(m1->name, "alpha");
    EXPECT_DOUBLE_EQ(m1->area, 1.0);
    CtmatOptions other;
    other.phi = 0.8;
    const auto m3 = lib.get("alpha", other);
    EXPECT_NE(m1.get(), m3.get());
    EXPECT_EQ(lib.load(dir / "a.json").get(), m1.get());  // same file, same options
    EXPECT_EQ(lib.load(dir / "." / "a.json").get(), m1.get());
    lib.clear();
    EXPECT_NE(lib.get("alpha").get(), m1.get());
}

TEST_F(ShapeLibraryTest, ConcurrentGetsShareOneModel) {
    write("a.json", square("alpha"));
    ShapeLibrary lib(dir);
    std::vector<std::shared_ptr<const ShapeModel>> got(8);
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < got.size(); ++i)
        threads.emplace_back([&, i] { got[i] = lib.get("alpha"); });
    for (auto& t : threads) t.join();
    for (const auto& m : got) EXPECT_EQ(m.get(), got[0].get());
}

TEST(ShippedLibrary, EveryShippedShapeHasAModel) {
    ShapeLibrary lib(fs::path(MATRVO_ASSETS_DIR) / "shapes");
    const auto names = lib.names();
    EXPECT_GE(names.size(), 10u);
    for (const char* n : {"sedan", "suv", "bus", "truck_trailer", "bicycle", "motorcycle",
                          "pedestrian", "wheelchair", "l_robot", "forklift"}) {
        SCOPED_TRACE(n);
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end());
        const auto m = lib.get(n);
        EXPECT_EQ(m->name, n);
        EXPECT_GT(m->mass, 0.0);
        EXPECT_FALSE(m->ctmat.tuples.empty());
    }
}

}  // namespace
}  // namespace matrvo
