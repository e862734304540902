// The bounds of an event script (docs/script.md): every string, the whole text, the steps, the
// captures and the events a script may ask for are refused up front, on both sides of each
// bound, with a message that quotes no more than a short prefix of what it refuses.
#include <gtest/gtest.h>

#include <string>

#include "script/script.h"

namespace glgrade::script {
namespace {

using nlohmann::json;

std::string error_of(const std::string& text) {
  try {
    parse_text(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

json steps_of(size_t n, const json& step) {
  json steps = json::array();
  for (size_t i = 0; i < n; ++i) steps.push_back(step);
  return {{"steps", steps}};
}

json captures(size_t n) {
  json steps = json::array();
  for (size_t i = 0; i < n; ++i) steps.push_back({{"capture", "c" + std::to_string(i)}});
  return {{"steps", steps}};
}

// A capture becomes NAME.png in the output folder: a name the file system cannot hold (300
// bytes) would be a capture listed without its file.
TEST(ScriptBounds, CaptureNameOfThreeHundredCharactersIsRefusedUpFront) {
  const std::string e = error_of(json{{"steps", {{{"capture", std::string(300, 'a')}}}}}.dump());
  EXPECT_NE(e.find("step 1 (capture)"), std::string::npos) << e;
  EXPECT_NE(e.find(std::to_string(kMaxCaptureNameBytes)), std::string::npos) << e;
}

TEST(ScriptBounds, CaptureNameAtItsBoundIsAcceptedAndOneMoreIsNot) {
  const std::string at(kMaxCaptureNameBytes, 'n'), over(kMaxCaptureNameBytes + 1, 'n');
  EXPECT_EQ(error_of(json{{"steps", {{{"capture", at}}}}}.dump()), "");
  EXPECT_NE(error_of(json{{"steps", {{{"capture", over}}}}}.dump()), "");
}

TEST(ScriptBounds, TenMegabyteCaptureNameIsRefusedAndQuotedShort) {
  const std::string e =
      error_of(json{{"steps", {{{"capture", std::string(10 << 20, 'x')}}}}}.dump());
  EXPECT_NE(e, "");
  EXPECT_LT(e.size(), 300u) << e.substr(0, 300);
}

// Under the size of the whole script, but far over that of one string.
TEST(ScriptBounds, LongKeyNameAndUnknownFieldAreQuotedShort) {
  const std::string key = error_of(json{{"steps", {{{"key", std::string(100000, 'K')}}}}}.dump());
  EXPECT_NE(key.find("step 1"), std::string::npos) << key.substr(0, 300);
  EXPECT_LT(key.size(), 300u) << key.substr(0, 300);
  const std::string field =
      error_of(json{{"steps", {{{"capture", "a"}, {std::string(900, 'f'), 1}}}}}.dump());
  EXPECT_NE(field.find("unknown field"), std::string::npos) << field.substr(0, 300);
  EXPECT_LT(field.size(), 300u) << field.substr(0, 300);
}

TEST(ScriptBounds, EveryStringHasABoundDescriptionsIncluded) {
  EXPECT_EQ(
      error_of(json{{"description", std::string(kMaxStringBytes, 'd')}, {"steps", json::array()}}
                   .dump()),
      "");
  const std::string e = error_of(json{
      {"description", std::string(kMaxStringBytes + 1, 'd')},
      {"steps", json::array()}}.dump());
  EXPECT_NE(e.find(std::to_string(kMaxStringBytes)), std::string::npos) << e;
}

TEST(ScriptBounds, WholeScriptHasABoundInBytes) {
  // Valid JSON padded with spaces to exactly the bound, then one byte more.
  std::string at = R"({"steps": []})";
  at.append(kMaxScriptBytes - at.size(), ' ');
  EXPECT_EQ(error_of(at), "");
  const std::string e = error_of(at + " ");
  EXPECT_NE(e.find("larger than"), std::string::npos) << e;
}

// What the host accepts, the runner (which reads the normalised copy under the same bound)
// accepts too: the largest steps, as many as allowed, still fit once normalised.
TEST(ScriptBounds, TheNormalisedFormOfAnAcceptedScriptIsWithinTheBound) {
  const json drag = {
      {"drag",
       {{"button", "middle"}, {"from", {-4096, -4096}}, {"to", {-4096, -4096}}, {"steps", 1}}}};
  const json s = steps_of(kMaxEvents / 3, drag);  // 3 events each
  ASSERT_EQ(error_of(s.dump()), "");
  const std::string normalised = to_json(parse_text(s.dump())).dump();
  EXPECT_LE(normalised.size(), kMaxScriptBytes);
  EXPECT_EQ(error_of(normalised), "");
}

TEST(ScriptBounds, StepCountHasABound) {
  EXPECT_EQ(error_of(steps_of(kMaxSteps, {{"mouse", "down"}, {"x", 1}, {"y", 1}}).dump()), "");
  const std::string e =
      error_of(steps_of(kMaxSteps + 1, {{"mouse", "down"}, {"x", 1}, {"y", 1}}).dump());
  EXPECT_NE(e.find(std::to_string(kMaxSteps)), std::string::npos) << e;
}

// The results channel carries at most this many frames; a script asking for more would end
// with the student's run blamed for the script.
TEST(ScriptBounds, CaptureCountHasABound) {
  EXPECT_EQ(error_of(captures(kMaxCaptures).dump()), "");
  const std::string e = error_of(captures(kMaxCaptures + 1).dump());
  EXPECT_NE(e.find("step " + std::to_string(kMaxCaptures + 1)), std::string::npos) << e;
  EXPECT_NE(e.find(std::to_string(kMaxCaptures) + " captures"), std::string::npos) << e;
}

TEST(ScriptBounds, DuplicateCaptureNamesAreFoundFarApart) {
  json s = captures(kMaxCaptures - 1);
  s["steps"].push_back({{"capture", "c0"}});
  const std::string e = error_of(s.dump());
  EXPECT_NE(e.find("step " + std::to_string(kMaxCaptures)), std::string::npos) << e;
  EXPECT_NE(e.find("twice"), std::string::npos) << e;
}

// What the program is asked to handle (key presses, mouse events, idle calls, the idle calls a
// wait can cost) has one budget, so that a script the grader wrote cannot make the student's
// run exceed its time limit.
TEST(ScriptBounds, EventsHaveOneBudgetAcrossSteps) {
  const int half = static_cast<int>(kMaxEvents / 2);
  EXPECT_EQ(error_of(json{{"steps", {{{"idle", half}}, {{"idle", half}}}}}.dump()), "");
  const std::string e =
      error_of(json{{"steps", {{{"idle", half}}, {{"idle", half}}, {{"key", "a"}}}}}.dump());
  EXPECT_NE(e.find("step 3"), std::string::npos) << e;
  EXPECT_NE(e.find(std::to_string(static_cast<long>(kMaxEvents))), std::string::npos) << e;
}

TEST(ScriptBounds, ResizesHaveABound) {
  EXPECT_EQ(error_of(steps_of(kMaxResizes, {{"resize", {300, 200}}}).dump()), "");
  const std::string e = error_of(steps_of(kMaxResizes + 1, {{"resize", {300, 200}}}).dump());
  EXPECT_NE(e.find("step " + std::to_string(kMaxResizes + 1)), std::string::npos) << e;
}

TEST(ScriptBounds, WaitsCostTheIdleCallsTheyMayCause) {
  // idle_tick_ms 10: kMaxEvents ticks are kMaxEvents * 10 ms of waiting.
  const double at = kMaxEvents * 10.0;
  EXPECT_EQ(error_of(json{{"steps", {{{"wait_ms", at}}}}}.dump()), "");
  EXPECT_NE(error_of(json{{"steps", {{{"wait_ms", at + 10}}}}}.dump()), "");
  EXPECT_NE(error_of(json{{"idle_tick_ms", 5}, {"steps", {{{"wait_ms", at}}}}}.dump()), "");
  // An at_ms capture waits until its time too.
  EXPECT_NE(error_of(json{{"steps", {{{"capture", "late"}, {"at_ms", at + 10}}}}}.dump()), "");
}

TEST(ScriptBounds, ScriptCostIsReportedForTheReferenceShape) {
  const Script s = parse_text(R"({"steps": [{"capture": "a"}, {"key": "LEFT", "repeat": 3},
      {"drag": {"from": [0, 0], "to": [9, 9], "steps": 4}}, {"idle": 20}, {"wait_ms": 100},
      {"resize": [10, 10]}, {"mouse": "up", "x": 1, "y": 1}]})");
  // 3 keys + (4 moves + down + up) + 20 idle calls + 100 ms / 10 ms + 1 resize + 1 mouse.
  EXPECT_EQ(events(s), 3 + 6 + 20 + 10 + 1 + 1);
}

}  // namespace
}  // namespace glgrade::script
