// GLAUX runtime semantics (GLAUX-API.md, "What the runtime does"), probed in pixels.
#include <gtest/gtest.h>

#include "harness.h"

namespace glgrade::testing {
namespace {

using nlohmann::json;

const std::array<int, 3> kRed = {255, 0, 0}, kGreen = {0, 255, 0}, kBlue = {0, 0, 255},
                         kBlack = {0, 0, 0}, kWhite = {255, 255, 255}, kYellow = {255, 255, 0};

// Logical -100..100 on both axes over the 200x200 window.
const char* kReshape =
    "void CALLBACK myReshape(GLsizei w, GLsizei h) {\n"
    "  glViewport(0, 0, w, h); glMatrixMode(GL_PROJECTION); glLoadIdentity();\n"
    "  glOrtho(-100, 100, -100, 100, -100, 100); glMatrixMode(GL_MODELVIEW); glLoadIdentity();\n"
    "}\n";

std::string with_reshape(const std::string& g) {
  return std::string(kReshape) + g;
}

const char* kSquare =
    "glBegin(GL_QUADS); glVertex2f(-20,-20); glVertex2f(20,-20); glVertex2f(20,20);"
    " glVertex2f(-20,20); glEnd();";

TEST(RuntimeTest, ThreeLeftPressesMoveTheRedSquareThirtyUnitsLeft) {
  Program p;
  p.files["patrat.c"] = aux_program(
      with_reshape("static float x = 0;\nvoid CALLBACK left(void) { x -= 10; }\n"),
      std::string("glClearColor(1,1,1,1); glClear(GL_COLOR_BUFFER_BIT); glLoadIdentity();"
                  " glTranslatef(x, 0, 0); glColor3f(1,0,0);") +
          kSquare + " glFlush();",
      "auxReshapeFunc(myReshape); auxKeyFunc(AUX_LEFT, left);");
  p.script = json::parse(R"({"steps": [{"capture": "initial"}, {"key": "LEFT", "repeat": 3},
                                      {"capture": "moved"}]})");
  RunOut r = run(p);
  ASSERT_EQ(r.run["outcome"], "finished") << r.run.dump(1);
  auto before = r.frames.at("initial").bbox(kRed);
  auto after = r.frames.at("moved").bbox(kRed);
  EXPECT_EQ(before, (std::array<int, 4>{80, 80, 119, 119}));
  EXPECT_EQ(after, (std::array<int, 4>{50, 80, 89, 119}));
  EXPECT_EQ(r.frames.at("moved").at(110, 100), kWhite);
}

TEST(RuntimeTest, EveryHandlerForAKeyRunsAndTheProgramsEscapeHandlerRunsBesideQuit) {
  Program p;
  p.files["keys.c"] = aux_program(
      "static float r = 0, g = 0;\n"
      "void CALLBACK a1(void) { r = 1; }\nvoid CALLBACK a2(void) { g = 1; }\n"
      "void CALLBACK bye(void) { printf(\"bye\\n\"); }\n",
      "glClearColor(r, g, 0, 1); glClear(GL_COLOR_BUFFER_BIT); glFlush();",
      "auxKeyFunc(AUX_a, a1); auxKeyFunc(AUX_a, a2); auxKeyFunc(AUX_ESCAPE, bye);");
  p.script = json::parse(R"({"steps": [{"key": "a"}, {"capture": "c"}, {"key": "ESCAPE"}]})");
  RunOut r = run(p);
  EXPECT_EQ(r.run["outcome"], "finished");
  EXPECT_EQ(r.run["exit_code"], 0);
  EXPECT_EQ(r.frames.at("c").at(5, 5), kYellow);
  EXPECT_EQ(r.run["stdout"], "bye\n");
}

TEST(RuntimeTest, EscapeBeforeTheScriptEndsIsAnEarlyExit) {
  Program p;
  p.files["esc.c"] = aux_program("", "glClear(GL_COLOR_BUFFER_BIT); glFlush();", "");
  p.script = json::parse(R"({"steps": [{"key": "ESCAPE"}, {"capture": "never"}]})");
  RunOut r = run(p);
  EXPECT_EQ(r.run["outcome"], "exited");
  EXPECT_EQ(r.run["exit_code"], 0);
  EXPECT_TRUE(r.run["captures"].empty());
}

TEST(RuntimeTest, DoubleBufferedWindowShowsTheLastSwappedBuffer) {
  Program p;
  p.files["dbl.c"] =
      aux_program("",
                  "glClearColor(1,0,0,1); glClear(GL_COLOR_BUFFER_BIT); auxSwapBuffers();"
                  " glClearColor(0,0,1,1); glClear(GL_COLOR_BUFFER_BIT);",
                  "", "AUX_DOUBLE | AUX_RGB");
  RunOut r = run(p);
  EXPECT_EQ(r.frames.at("initial").at(100, 100), kRed);
  EXPECT_EQ(r.run["window"]["display_mode"]["double"], true);
}

TEST(RuntimeTest, DoubleBufferedProgramThatNeverSwapsShowsAnEmptyWindow) {
  Program p;
  p.files["noswap.c"] =
      aux_program("", "glClearColor(1,0,0,1); glClear(GL_COLOR_BUFFER_BIT); glFlush();", "",
                  "AUX_DOUBLE | AUX_RGB");
  RunOut r = run(p);
  EXPECT_EQ(r.frames.at("initial").count(kBlack, 0), 200 * 200);
  EXPECT_EQ(r.run["frames_presented"], 0);
}

TEST(RuntimeTest, SingleBufferedWindowShowsWhatWasDrawnEvenWithoutFlush) {
  Program p;
  p.files["single.c"] = aux_program("", "glClearColor(0,1,0,1); glClear(GL_COLOR_BUFFER_BIT);", "");
  RunOut r = run(p);
  EXPECT_EQ(r.frames.at("initial").at(100, 100), kGreen);
}

TEST(RuntimeTest, MouseHandlerGetsWindowPixelsWithYDownAndItsButton) {
  Program p;
  p.files["mouse.c"] = aux_program(
      "static int ok = 0, wrong = 0;\n"
      "void CALLBACK down(AUX_EVENTREC* e) {\n"
      "  ok = e->event == AUX_MOUSEDOWN && e->data[AUX_MOUSEX] == 150 &&\n"
      "       e->data[AUX_MOUSEY] == 30 && e->data[AUX_MOUSESTATUS] == AUX_LEFTBUTTON; }\n"
      "void CALLBACK right(AUX_EVENTREC* e) { wrong = 1; }\n",
      "glClearColor(wrong, ok, 0, 1); glClear(GL_COLOR_BUFFER_BIT); glFlush();",
      "auxMouseFunc(AUX_LEFTBUTTON, AUX_MOUSEDOWN, down);"
      " auxMouseFunc(AUX_RIGHTBUTTON, AUX_MOUSEDOWN, right);");
  p.script = json::parse(R"({"steps": [{"mouse": "down", "button": "left", "x": 150, "y": 30},
      {"mouse": "up", "button": "left", "x": 150, "y": 30}, {"capture": "c"}]})");
  RunOut r = run(p);
  EXPECT_EQ(r.frames.at("c").at(0, 0), kGreen);
}

TEST(RuntimeTest, DragDeliversEveryIntermediateMoveToLocationHandlers) {
  Program p;
  p.files["drag.c"] = aux_program(
      "static int moves = 0, last_x = 0;\n"
      "void CALLBACK mv(AUX_EVENTREC* e) { moves++; last_x = e->data[AUX_MOUSEX]; }\n",
      "glClearColor(moves == 8 && last_x == 200, moves != 8, 0, 1);"
      " glClear(GL_COLOR_BUFFER_BIT); glFlush();",
      "auxMouseFunc(AUX_LEFTBUTTON, AUX_MOUSELOC, mv);");
  p.script = json::parse(
      R"({"steps": [{"drag": {"button": "left", "from": [10, 10], "to": [200, 10], "steps": 8}},
                    {"capture": "c"}]})");
  RunOut r = run(p);
  EXPECT_EQ(r.frames.at("c").at(0, 0), kRed);
}

TEST(RuntimeTest, ReshapeThenDisplayAtStartAndAfterAResize) {
  Program p;
  p.files["order.c"] = aux_program(
      "void CALLBACK rs(GLsizei w, GLsizei h) { printf(\"reshape %d %d\\n\", w, h);"
      " glViewport(0, 0, w, h); }\n",
      "printf(\"display\\n\"); glClear(GL_COLOR_BUFFER_BIT); glFlush();", "auxReshapeFunc(rs);");
  p.script = json::parse(R"({"steps": [{"resize": [300, 100]}, {"capture": "c"}]})");
  RunOut r = run(p);
  // auxReshapeFunc installs the function as the expose callback too, as the original did.
  EXPECT_EQ(r.run["stdout"],
            "reshape 200 200\nreshape 200 200\ndisplay\nreshape 300 100\nreshape 300 100\n"
            "display\n");
  EXPECT_EQ(r.frames.at("c").width, 300);
  EXPECT_EQ(r.frames.at("c").height, 100);
}

TEST(RuntimeTest, WithoutAReshapeTheDefaultIsPixelsFromTheLowerLeft) {
  Program p;
  p.files["pixels.c"] = aux_program(
      "", "glClear(GL_COLOR_BUFFER_BIT); glColor3f(0,0,1); glRectf(10, 10, 30, 30); glFlush();",
      "");
  RunOut r = run(p);
  EXPECT_EQ(r.frames.at("initial").bbox(kBlue), (std::array<int, 4>{10, 170, 29, 189}));
}

TEST(RuntimeTest, ScriptWindowSizeOverridesAuxInitPosition) {
  Program p;
  p.files["size.c"] = aux_program("", "glClear(GL_COLOR_BUFFER_BIT); glFlush();", "");
  p.script = json::parse(R"({"window": {"width": 64, "height": 48}, "steps": [{"capture": "c"}]})");
  RunOut r = run(p);
  EXPECT_EQ(r.frames.at("c").width, 64);
  EXPECT_EQ(r.frames.at("c").height, 48);
}

TEST(RuntimeTest, ModelviewRotationsAccumulateBetweenFrames) {
  Program p;
  p.files["spin.c"] =
      aux_program(with_reshape("void CALLBACK k(void) {}\n"),
                  "glClear(GL_COLOR_BUFFER_BIT); glRotatef(90, 0, 0, 1); glColor3f(1,0,0);"
                  " glRectf(40, -10, 80, 10); glFlush();",
                  "auxReshapeFunc(myReshape); auxKeyFunc(AUX_SPACE, k);");
  p.script = json::parse(R"({"steps": [{"capture": "quarter"}, {"key": "SPACE"},
                                      {"capture": "half"}]})");
  RunOut r = run(p);
  // After one display the bar points up (90 degrees), after two to the left (180).
  EXPECT_EQ(r.frames.at("quarter").at(100, 40), kRed);
  EXPECT_EQ(r.frames.at("half").at(40, 100), kRed);
  EXPECT_EQ(r.frames.at("half").at(100, 40), kBlack);
}

std::string depth_program(const char* mode) {
  return aux_program(
      with_reshape(""),
      "glEnable(GL_DEPTH_TEST); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);"
      " glColor3f(1,0,0); glBegin(GL_QUADS); glVertex3f(-50,-50,5); glVertex3f(50,-50,5);"
      " glVertex3f(50,50,5); glVertex3f(-50,50,5); glEnd();"
      " glColor3f(0,0,1); glBegin(GL_QUADS); glVertex3f(-50,-50,-5); glVertex3f(50,-50,-5);"
      " glVertex3f(50,50,-5); glVertex3f(-50,50,-5); glEnd(); glFlush();",
      "auxReshapeFunc(myReshape);", mode);
}

TEST(RuntimeTest, DepthTestingWorksOnlyWithADepthBufferRequested) {
  Program without, with;
  without.files["d.c"] = depth_program("AUX_SINGLE | AUX_RGB");
  with.files["d.c"] = depth_program("AUX_SINGLE | AUX_RGB | AUX_DEPTH");
  // With glOrtho, z = 5 is nearer the viewer than z = -5.
  EXPECT_EQ(run(without).frames.at("initial").at(100, 100), kBlue);
  RunOut r = run(with);
  EXPECT_EQ(r.frames.at("initial").at(100, 100), kRed);
  EXPECT_EQ(r.run["captures"][0]["state"]["depth"]["func"], "GL_LESS");
}

TEST(RuntimeTest, FramesCapturedBeforeACrashAreKept) {
  Program p;
  p.files["crash.c"] =
      aux_program("void CALLBACK boom(void) { printf(\"boom\\n\"); *(volatile int*)0 = 1; }\n",
                  "glClearColor(0,1,0,1); glClear(GL_COLOR_BUFFER_BIT); glFlush();",
                  "auxKeyFunc(AUX_c, boom);");
  p.script =
      json::parse(R"({"steps": [{"capture": "before"}, {"key": "c"}, {"capture": "after"}]})");
  RunOut r = run(p);
  EXPECT_EQ(r.run["outcome"], "crashed");
  EXPECT_EQ(r.run["signal"], "SIGSEGV");
  EXPECT_EQ(r.run["verdict"], "runtime_error");
  ASSERT_EQ(r.run["captures"].size(), 1u);
  EXPECT_EQ(r.frames.at("before").at(5, 5), kGreen);
  EXPECT_EQ(r.run["stdout"], "boom\n");  // printed output survives the crash
}

TEST(RuntimeTest, AnExitStatusOfTheProgramIsReported) {
  Program p;
  p.files["exit.c"] =
      aux_program("void CALLBACK q(void) { exit(3); }\n",
                  "glClear(GL_COLOR_BUFFER_BIT); glFlush();", "auxKeyFunc(AUX_q, q);");
  p.script = json::parse(R"({"steps": [{"key": "q"}, {"capture": "never"}]})");
  RunOut r = run(p);
  EXPECT_EQ(r.run["outcome"], "exited");
  EXPECT_EQ(r.run["exit_code"], 3);
  EXPECT_EQ(r.run["verdict"], "runtime_error");
}

TEST(RuntimeTest, WithoutAScriptThereIsOneCaptureNamedInitial) {
  Program p;
  p.files["one.c"] = aux_program("", "glClear(GL_COLOR_BUFFER_BIT); glFlush();", "");
  RunOut r = run(p);
  ASSERT_EQ(r.run["captures"].size(), 1u);
  EXPECT_EQ(r.run["captures"][0]["name"], "initial");
  EXPECT_EQ(r.run["outcome"], "finished");
}

TEST(RuntimeTest, MainLoopWithoutDisplayDrawsFromTheIdleFunction) {
  Program p;
  p.files["idle.c"] =
      "#include <GL/glaux.h>\n"
      "void CALLBACK idle(void) { glClearColor(0,1,0,1); glClear(GL_COLOR_BUFFER_BIT);"
      " glFlush(); }\n"
      "int main(void) { auxInitDisplayMode(AUX_SINGLE | AUX_RGB); auxInitPosition(0,0,50,50);"
      " auxInitWindow(\"idle\"); auxIdleFunc(idle); auxMainLoop(NULL); return 0; }\n";
  p.script =
      json::parse(R"({"steps": [{"capture": "before"}, {"idle": 1}, {"capture": "after"}]})");
  RunOut r = run(p);
  EXPECT_EQ(r.frames.at("before").at(5, 5), kBlack);
  EXPECT_EQ(r.frames.at("after").at(5, 5), kGreen);
}

TEST(RuntimeTest, IdleFuncZeroStopsTheIdleFunction) {
  Program p;
  p.files["stop.c"] = aux_program(
      "static int calls = 0;\n"
      "void CALLBACK idle(void) { if (++calls == 3) auxIdleFunc(0); }\n",
      "glClearColor(calls == 3, 0, 0, 1); glClear(GL_COLOR_BUFFER_BIT); glFlush();",
      "auxIdleFunc(idle);");
  // The resize makes the program redraw after the idle calls.
  p.script = json::parse(R"({"steps": [{"idle": 10}, {"resize": [200, 200]}, {"capture": "c"}]})");
  RunOut r = run(p);
  EXPECT_EQ(r.frames.at("c").at(5, 5), kRed);
}

TEST(RuntimeTest, TheSameProgramGivesByteIdenticalFramesEveryRun) {
  Program p;
  p.files["teapot.c"] = aux_program(
      with_reshape(""),
      "glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); glEnable(GL_LIGHTING);"
      " glEnable(GL_LIGHT0); glEnable(GL_DEPTH_TEST); glLoadIdentity(); glRotatef(30,1,1,0);"
      " auxSolidTeapot(50); glFlush();",
      "auxReshapeFunc(myReshape);", "AUX_SINGLE | AUX_RGB | AUX_DEPTH");
  RunOut a = run(p), b = run(p);
  ASSERT_EQ(a.run["captures"].size(), 1u);
  EXPECT_EQ(a.run["captures"][0]["sha256"], b.run["captures"][0]["sha256"]);
  EXPECT_GT(a.frames.at("initial").count(kBlack, 0), 1000);
  EXPECT_LT(a.frames.at("initial").count(kBlack, 0), 200 * 200 - 2000);  // the teapot is there
}

TEST(RuntimeTest, SandboxedRunRendersTheSameFramesAsAnUnsandboxedOne) {
  Program p;
  p.files["quad.c"] = aux_program(
      with_reshape(""),
      std::string("glClear(GL_COLOR_BUFFER_BIT); glColor3f(0,1,0);") + kSquare + " glFlush();",
      "auxReshapeFunc(myReshape);");
  RunOut plain = run(p);
  p.sandboxed = true;
  RunOut boxed = run(p);
  ASSERT_EQ(boxed.run["verdict"], "ok") << boxed.run.dump(1);
  EXPECT_EQ(boxed.run["run"]["isolation"], "bubblewrap+seccomp");
  EXPECT_EQ(plain.run["captures"][0]["sha256"], boxed.run["captures"][0]["sha256"]);
}

TEST(RuntimeTest, TraceCountsTheStudentsCallsAndPrimitiveModes) {
  Program p;
  p.files["trace.c"] =
      aux_program("",
                  "glClear(GL_COLOR_BUFFER_BIT); glBegin(GL_QUAD_STRIP); glVertex2f(0,0); glEnd();"
                  " auxWireSphere(10); glFlush();",
                  "");
  RunOut r = run(p);
  const json& calls = r.run["trace"]["calls"];
  EXPECT_EQ(calls["glBegin"], 1);  // the sphere's own GL calls are not the student's
  EXPECT_EQ(calls["auxWireSphere"], 1);
  EXPECT_FALSE(calls.contains("gluSphere"));
  EXPECT_EQ(r.run["trace"]["begin_modes"]["GL_QUAD_STRIP"], 1);
}

}  // namespace
}  // namespace glgrade::testing
