// Session scripts that once escaped validation (a JSON error that was not an InputError, integer
// fields cast from floats or 64-bit values, replays without end, coordinates beyond float range).
// Inputs in tests/fuzz/regressions/ (docs/fuzzing.md); each must be refused naming the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "matrvo/input_error.hpp"
#include "ui/session.hpp"

namespace matrvo::ui {
namespace {

std::string refusal(const std::string& name) {
    const std::filesystem::path f = std::filesystem::path(MATRVO_FUZZ_REGRESSIONS_DIR) / name;
    try {
        load_session(f);
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), f.string());
        return e.field();
    }
    ADD_FAILURE() << name << " was accepted";
    return {};
}

TEST(SessionRegressions, NumberTooLargeForADoubleIsInvalidJson) {
    EXPECT_EQ(refusal("session_number_overflow.json"), "");
}

TEST(SessionRegressions, IntegerFieldsRefuseFloatsAndOutOfRangeValues) {
    EXPECT_EQ(refusal("session_float_frames.json"), "/events/0/frames");
    EXPECT_EQ(refusal("session_wide_button.json"), "/events/0/button");
}

TEST(SessionRegressions, TimesBeyondAnHourAreRefused) {
    EXPECT_EQ(refusal("session_endless_time.json"), "/events/0/t");
}

TEST(SessionRegressions, PositionsAndWheelBeyondFloatRangeAreRefused) {
    EXPECT_EQ(refusal("session_huge_position.json"), "/events/0/screen");
    EXPECT_EQ(refusal("session_huge_wheel.json"), "/events/0/delta");
}

TEST(SessionRegressions, LimitsAreInclusive) {
    // An hour, in frames and in seconds, and a position at the bound, are accepted.
    const Session s = parse_session(R"([{"type": "wait", "frames": 108000, "seconds": 3600},
        {"type": "move", "screen": [1e6, -1e6], "t": 3600}, {"type": "wheel", "delta": -1000}])",
                                    "inline");
    ASSERT_EQ(s.steps.size(), 3u);
    EXPECT_EQ(s.steps[0].frames, 108000);
    EXPECT_EQ(s.steps[1].target.p, Vec2(1e6, -1e6));
    EXPECT_EQ(s.steps[2].amount, -1000.0);
}

}  // namespace
}  // namespace matrvo::ui
