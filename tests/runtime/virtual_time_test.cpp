// The virtual clock: nothing sleeps, every frame keeps its virtual time.
#include <gtest/gtest.h>

#include "harness.h"

namespace glgrade::testing {
namespace {

using nlohmann::json;

// Lab 7, variant 2: the animation is a loop inside display() with Sleep(70); frame i shows
// red = 10 * i from virtual time 70 * i.
const char* kSleepLoop =
    "static int i = 0;\n"
    "void CALLBACK display(void) {\n"
    "  for (;;) { glClearColor((i % 25) * 10 / 255.0f, 0, 0, 1); glClear(GL_COLOR_BUFFER_BIT);\n"
    "    glFlush(); Sleep(70); i++; }\n"
    "}\n"
    "void main(void) { auxInitDisplayMode(AUX_SINGLE | AUX_RGB); auxInitPosition(0,0,40,40);\n"
    "  auxInitWindow(\"anim\"); auxMainLoop(display); }\n";

TEST(VirtualTimeTest, SleepLoopInsideDisplayFinishesAndEachFrameKeepsItsTime) {
  Program p;
  p.files["cub.c"] = std::string("#include \"glos.h\"\n#include <GL/glaux.h>\n") + kSleepLoop;
  p.script = json::parse(R"({"steps": [{"capture": "t0", "at_ms": 0}, {"wait_ms": 700},
      {"capture": "t700", "at_ms": 700}, {"capture": "t1045", "at_ms": 1045}]})");
  RunOut r = run(p);
  ASSERT_EQ(r.run["outcome"], "finished") << r.run.dump(1);
  EXPECT_EQ(r.frames.at("t0").at(1, 1)[0], 0);
  EXPECT_EQ(r.frames.at("t700").at(1, 1)[0], 100);   // frame 10 is shown from 700 ms
  EXPECT_EQ(r.frames.at("t1045").at(1, 1)[0], 140);  // frame 14 from 980 ms to 1050 ms
  EXPECT_EQ(r.run["captures"][2]["virtual_ms"], 1045.0);
}

TEST(VirtualTimeTest, ClocksStartAtZeroAndAdvanceOnlyWithTheProgramsSleeps) {
  Program p;
  p.files["clock.c"] =
      "#include <windows.h>\n#include <stdio.h>\n#include <time.h>\n"
      "int main(void) { DWORD a = GetTickCount(); Sleep(500); DWORD b = timeGetTime();\n"
      "  long c = (long)(clock() * 1000 / CLOCKS_PER_SEC); time_t t = time(NULL);\n"
      "  printf(\"%lu %lu %ld %ld\\n\", (unsigned long)a, (unsigned long)b, c, (long)t);\n"
      "  return 0; }\n";
  RunOut r = run(p);
  EXPECT_EQ(r.run["stdout"], "0 500 500 0\n");
  EXPECT_EQ(r.run["outcome"], "exited");
}

TEST(VirtualTimeTest, BusyWaitOnTheClockEnds) {
  Program p;
  p.files["busy.c"] =
      "#include <windows.h>\n#include <stdio.h>\n"
      "int main(void) { DWORD t = GetTickCount(); while (GetTickCount() - t < 100) {}\n"
      "  printf(\"done\\n\"); return 0; }\n";
  RunOut r = run(p);
  EXPECT_EQ(r.run["stdout"], "done\n");
}

const char* kIdleCounter =
    "static int calls = 0;\n"
    "void CALLBACK idle(void) { calls++; printf(\"%d@%lu\\n\", calls, (unsigned "
    "long)GetTickCount()); }\n"
    "void CALLBACK display(void) { glClear(GL_COLOR_BUFFER_BIT); glFlush(); }\n"
    "void main(void) { auxInitDisplayMode(AUX_SINGLE | AUX_RGB); auxInitPosition(0,0,20,20);\n"
    "  auxInitWindow(\"idle\"); auxIdleFunc(idle); auxMainLoop(display); }\n";

TEST(VirtualTimeTest, EachIdleCallTakesOneTickOfVirtualTime) {
  Program p;
  p.files["idle.c"] = std::string("#include <GL/glaux.h>\n#include <stdio.h>\n") + kIdleCounter;
  p.script = json::parse(R"({"steps": [{"idle": 3}, {"capture": "c"}]})");
  RunOut r = run(p);
  EXPECT_EQ(r.run["stdout"], "1@0\n2@10\n3@20\n");
  EXPECT_NEAR(r.run["captures"][0]["virtual_ms"].get<double>(), 30, 0.5);
}

TEST(VirtualTimeTest, WaitingCallsTheIdleFunctionAsTimePasses) {
  Program p;
  p.files["idle.c"] = std::string("#include <GL/glaux.h>\n#include <stdio.h>\n") + kIdleCounter;
  p.script = json::parse(R"({"idle_tick_ms": 25, "steps": [{"wait_ms": 100}]})");
  RunOut r = run(p);
  EXPECT_EQ(r.run["stdout"], "1@0\n2@25\n3@50\n4@75\n");
}

TEST(VirtualTimeTest, ProgramStuckInDisplayWithEventsPendingTimesOut) {
  Program p;
  p.files["cub.c"] = std::string("#include \"glos.h\"\n#include <GL/glaux.h>\n") + kSleepLoop;
  p.script = json::parse(R"({"steps": [{"key": "LEFT"}, {"capture": "c"}]})");
  RunOut r = run(p);
  EXPECT_EQ(r.run["outcome"], "timed_out");
  EXPECT_EQ(r.run["verdict"], "time_limit");
  EXPECT_NE(r.run["verdict_detail"].get<std::string>().find("step 1"), std::string::npos);
}

// The usual start of an animation lab: the clock read in main, after the window opened.
class ClockReadInMainTest : public ::testing::TestWithParam<const char*> {};

TEST_P(ClockReadInMainTest, FirstCaptureIsStillOfTheFirstDisplay) {
  const std::string prog =
      std::string(
          "#include <windows.h>\n#include <time.h>\n#include <GL/glaux.h>\n"
          "static long start;\n"
          "void CALLBACK display(void) { glClearColor(0, 1, 0, 1);"
          " glClear(GL_COLOR_BUFFER_BIT); glFlush(); }\n"
          "void main(void) { auxInitDisplayMode(AUX_SINGLE | AUX_RGB);"
          " auxInitPosition(0, 0, 20, 20); auxInitWindow(\"t\");\n  start = (long)") +
      GetParam() + ";\n  auxMainLoop(display); }\n";
  for (const char* script : {"", R"({"steps": [{"capture": "initial"}]})",
                             R"({"steps": [{"capture": "initial", "at_ms": 0}]})"}) {
    Program p;
    p.files["anim.c"] = prog;
    if (*script) p.script = json::parse(script);
    RunOut r = run(p);
    ASSERT_EQ(r.run["verdict"], "ok") << r.run.dump(1);
    EXPECT_EQ(r.frames.at("initial").at(5, 5), (std::array<int, 3>{0, 255, 0})) << script;
    EXPECT_EQ(r.run["captures"][0]["frame"], 1) << script;
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryClock, ClockReadInMainTest, ::testing::Values("GetTickCount()", "clock()", "time(NULL)"),
    [](const auto& info) {
      return std::string(info.param).substr(0, std::string(info.param).find('('));
    });

TEST(VirtualTimeTest, ClockReadAtTheTopOfTheFirstDisplayDoesNotCaptureItHalfDrawn) {
  Program p;
  p.files["anim.c"] =
      "#include <windows.h>\n#include <GL/glaux.h>\nstatic DWORD t;\n"
      "void CALLBACK display(void) { t = GetTickCount(); glClearColor(0, 1, 0, 1);"
      " glClear(GL_COLOR_BUFFER_BIT); glFlush(); }\n"
      "void main(void) { auxInitDisplayMode(AUX_SINGLE | AUX_RGB); auxInitPosition(0, 0, 20, 20);\n"
      "  auxInitWindow(\"t\"); auxMainLoop(display); }\n";
  RunOut r = run(p);
  EXPECT_EQ(r.frames.at("initial").at(5, 5), (std::array<int, 3>{0, 255, 0}));
}

// Lab 7, variant 2, with an end: 30 frames, red = 8 * i, then display() returns.
const char* kFiniteSleepLoop =
    "#include \"glos.h\"\n#include <GL/glaux.h>\n"
    "void CALLBACK display(void) { int i;\n"
    "  for (i = 0; i < 30; i++) { glClearColor(i * 8 / 255.0f, 0, 0, 1);"
    " glClear(GL_COLOR_BUFFER_BIT); glFlush(); Sleep(70); }\n}\n"
    "void main(void) { auxInitDisplayMode(AUX_SINGLE | AUX_RGB); auxInitPosition(0,0,40,40);\n"
    "  auxInitWindow(\"anim\"); auxMainLoop(display); }\n";

TEST(VirtualTimeTest, SettleLetsALoopInsideDisplayRunToItsEndBeforeTheNextStep) {
  Program p;
  p.files["cub.c"] = kFiniteSleepLoop;
  p.script = json::parse(R"({"steps": [{"capture": "early"}, {"settle": {"max_ms": 60000}},
      {"capture": "last"}, {"key": "ESCAPE"}]})");
  RunOut r = run(p);
  ASSERT_EQ(r.run["outcome"], "finished") << r.run.dump(1);
  EXPECT_EQ(r.frames.at("early").at(1, 1)[0], 0);
  EXPECT_EQ(r.frames.at("last").at(1, 1)[0], 29 * 8);
  EXPECT_EQ(r.run["captures"][1]["virtual_ms"], 30 * 70.0);
}

TEST(VirtualTimeTest, SettleInTheEventLoopAlreadyIsDoneAtOnce) {
  Program p;
  p.files["idle.c"] = std::string("#include <GL/glaux.h>\n#include <stdio.h>\n") + kIdleCounter;
  p.script = json::parse(R"({"steps": [{"settle": {"max_ms": 5000}}, {"capture": "c"}]})");
  RunOut r = run(p);
  ASSERT_EQ(r.run["outcome"], "finished") << r.run.dump(1);
  EXPECT_EQ(r.run["captures"][0]["virtual_ms"], 0.0);
  EXPECT_EQ(r.run["stdout"], "");  // no idle call: no time had to pass
}

TEST(VirtualTimeTest, SettleOnALoopThatNeverReturnsTimesOutNamingTheStep) {
  Program p;
  p.files["cub.c"] = std::string("#include \"glos.h\"\n#include <GL/glaux.h>\n") + kSleepLoop;
  p.script = json::parse(R"({"steps": [{"capture": "a"}, {"settle": {"max_ms": 1000}},
      {"capture": "b"}]})");
  RunOut r = run(p);
  EXPECT_EQ(r.run["outcome"], "timed_out");
  EXPECT_EQ(r.run["verdict"], "time_limit");
  const std::string why = r.run["verdict_detail"];
  EXPECT_NE(why.find("step 2 (settle)"), std::string::npos) << why;
  EXPECT_EQ(r.run["captures"].size(), 1u);
  EXPECT_GE(r.run["virtual_ms"].get<double>(), 1000);
  EXPECT_LE(r.run["virtual_ms"].get<double>(), 1000 + 2 * 70);
}

}  // namespace
}  // namespace glgrade::testing
