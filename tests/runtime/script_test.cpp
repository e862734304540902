// The event script format (docs/script.md): accepted shapes, and bad scripts rejected with a
// message that names the step.
#include "script/script.h"

#include <gtest/gtest.h>

namespace glgrade::script {
namespace {

using nlohmann::json;

std::string error_of(const char* text) {
  try {
    parse_text(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ScriptTest, TheIssuesExampleParsesIntoTypedSteps) {
  Script s = parse_text(R"({"window": {"width": 400, "height": 400}, "steps": [
    {"capture": "initial"}, {"key": "LEFT", "repeat": 3}, {"capture": "moved"},
    {"mouse": "down", "button": "left", "x": 150, "y": 100},
    {"mouse": "up", "button": "left", "x": 150, "y": 100},
    {"drag": {"button": "left", "from": [10, 10], "to": [200, 10], "steps": 8}},
    {"idle": 20}, {"wait_ms": 700}, {"resize": [600, 300]},
    {"capture": "late", "at_ms": 1400}, {"key": "ESCAPE"}]})");
  ASSERT_EQ(s.steps.size(), 11u);
  EXPECT_EQ(*s.window_width, 400);
  EXPECT_EQ(std::get<Key>(s.steps[1]).code, 0x25);
  EXPECT_EQ(std::get<Key>(s.steps[1]).repeat, 3);
  EXPECT_EQ(std::get<Mouse>(s.steps[3]).y, 100);
  EXPECT_EQ(std::get<Drag>(s.steps[5]).to_x, 200);
  EXPECT_EQ(std::get<Idle>(s.steps[6]).calls, 20);
  EXPECT_EQ(std::get<Resize>(s.steps[8]).width, 600);
  EXPECT_EQ(*std::get<Capture>(s.steps[9]).at_ms, 1400);
  EXPECT_EQ(std::get<Key>(s.steps[10]).code, 0x1B);
  // Round trip through the normalised form the runner receives.
  EXPECT_EQ(to_json(parse(to_json(s))), to_json(s));
}

TEST(ScriptTest, KeysAreAuxNamesOrOneCharacter) {
  EXPECT_EQ(key_code("SPACE"), 0x20);
  EXPECT_EQ(key_code("RETURN"), 0x0D);
  EXPECT_EQ(key_code("a"), 'a');
  EXPECT_EQ(key_code("R"), 'R');
  EXPECT_EQ(key_code("LEFTT"), -1);
  EXPECT_EQ(key_code(""), -1);
}

TEST(ScriptTest, UnknownStepIsRejectedNamingTheStep) {
  EXPECT_NE(error_of(R"({"steps": [{"capture": "a"}, {"jump": 3}]})").find("step 2"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"steps": [{"capture": "a"}, {"jump": 3}]})").find("jump"),
            std::string::npos);
}

TEST(ScriptTest, BadValuesAreRejectedNamingTheStepAndTheField) {
  EXPECT_NE(error_of(R"({"steps": [{"key": "LEFTT"}]})").find("step 1 (key)"), std::string::npos);
  EXPECT_NE(error_of(R"({"steps": [{"key": "LEFT", "repeat": 0}]})").find("repeat"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"steps": [{"mouse": "click", "x": 1, "y": 1}]})").find("step 1 (mouse)"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"steps": [{"mouse": "down", "button": "left", "x": 1}]})").find("\"y\""),
            std::string::npos);
  EXPECT_NE(error_of(R"({"steps": [{"resize": [0, 10]}]})").find("width"), std::string::npos);
  EXPECT_NE(error_of(R"({"steps": [{"wait_ms": -5}]})").find("wait_ms"), std::string::npos);
  EXPECT_NE(error_of(R"({"steps": [{"capture": "../x"}]})").find("capture"), std::string::npos);
  EXPECT_NE(error_of(R"({"steps": [{"capture": "a", "at": 3}]})").find("\"at\""),
            std::string::npos);
  EXPECT_NE(error_of(R"({"steps": [{"capture": "a"}, {"capture": "a"}]})").find("twice"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"window": {"width": 10}, "steps": []})").find("height"),
            std::string::npos);
  EXPECT_NE(error_of("{not json").find("JSON"), std::string::npos);
}

TEST(ScriptTest, LimitsAcceptTheirBoundsAndRejectBeyond) {
  EXPECT_EQ(error_of(R"({"steps": [{"resize": [4096, 1]}]})"), "");
  EXPECT_NE(error_of(R"({"steps": [{"resize": [4097, 1]}]})"), "");
  EXPECT_EQ(error_of(R"({"steps": [{"key": "a", "repeat": 10000}]})"), "");
  EXPECT_NE(error_of(R"({"steps": [{"key": "a", "repeat": 10001}]})"), "");
}

TEST(ScriptTest, DefaultScriptIsOneInitialCapture) {
  Script s = default_script();
  ASSERT_EQ(s.steps.size(), 1u);
  EXPECT_EQ(std::get<Capture>(s.steps[0]).name, "initial");
}

TEST(ScriptTest, SettleWaitsAtMostItsBoundWhichDefaultsToAMinute) {
  Script s = parse_text(R"({"steps": [{"settle": {"max_ms": 5000}}, {"settle": {}}]})");
  ASSERT_EQ(s.steps.size(), 2u);
  EXPECT_EQ(std::get<Settle>(s.steps[0]).max_ms, 5000);
  EXPECT_EQ(std::get<Settle>(s.steps[1]).max_ms, 60000);
  EXPECT_EQ(to_json(parse(to_json(s))), to_json(s));
  EXPECT_NE(error_of(R"({"steps": [{"settle": 5}]})").find("step 1 (settle)"), std::string::npos);
  EXPECT_NE(error_of(R"({"steps": [{"settle": {"max": 5}}]})").find("\"max\""), std::string::npos);
  EXPECT_NE(error_of(R"({"steps": [{"settle": {"max_ms": -1}}]})").find("max_ms"),
            std::string::npos);
}

}  // namespace
}  // namespace glgrade::script
