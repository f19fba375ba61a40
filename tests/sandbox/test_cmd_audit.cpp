// `sandbox audit`: the JSON table is complete and consistent.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace {

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(MATRVO_ASSETS_DIR) / "scenarios";

std::pair<int, std::string> run_audit(const std::string& args) {
    const std::string cmd = std::string("\"") + MATRVO_SANDBOX_EXE + "\" audit " + args + " 2>&1";
    std::string out;
    FILE* p = popen(cmd.c_str(), "r");
    std::array<char, 4096> buf;
    std::size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
    const int status = pclose(p);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(CmdAudit, JsonRowsForEveryMethodAndRepresentation) {
    const auto [code, out] =
        run_audit((kScenarios / "antipodal_bicycle.json").string() + " --steps 60 --json");
    ASSERT_EQ(code, 0) << out;
    const auto j = nlohmann::json::parse(out);
    std::set<std::pair<std::string, std::string>> seen;
    for (const auto& row : j["rows"]) {
        seen.emplace(row["method"], row["representation"]);
        const auto predicted = row["predicted"].get<std::size_t>();
        const auto fp = row["false_positives"].get<std::size_t>();
        EXPECT_LE(fp, predicted);
        EXPECT_LE(predicted, row["checked"].get<std::size_t>());
        EXPECT_DOUBLE_EQ(row["fp_ratio"].get<double>(),
                         predicted ? static_cast<double>(fp) / static_cast<double>(predicted) : 0.0);
        EXPECT_EQ(row["false_negatives"], 0);
        if (row["representation"] == "exact") {
            EXPECT_EQ(fp, 0u);
        }
    }
    EXPECT_EQ(seen.size(), 12u);  // 3 methods x (disc, ellipse, ctmat, exact)
    for (const char* m : {"orca", "ervo", "matrvo"}) EXPECT_TRUE(j["exact_collisions"].contains(m));
}

TEST(CmdAudit, MethodSubsetAndBadMethod) {
    auto [code, out] =
        run_audit((kScenarios / "hallway.json").string() + " --methods matrvo --steps 5 --json");
    ASSERT_EQ(code, 0) << out;
    const auto j = nlohmann::json::parse(out);
    EXPECT_EQ(j["rows"].size(), 4u);
    EXPECT_EQ(j["exact_collisions"].size(), 1u);
    std::tie(code, out) = run_audit((kScenarios / "hallway.json").string() + " --methods orca,rvo");
    EXPECT_EQ(code, 2);
    EXPECT_NE(out.find("--methods: unknown method 'rvo'"), std::string::npos) << out;
}

}  // namespace
