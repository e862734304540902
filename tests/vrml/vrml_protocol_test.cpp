// The results protocol as the host reads it: message order, sizes, faults, determinism.
#include <gtest/gtest.h>

#include "vrml_child.h"

namespace vrmltest {
namespace {

const char* kBox = R"(#VRML V2.0 utf8
Shape { appearance Appearance { material Material { diffuseColor 1 0 0 } } geometry Box { } }
)";

std::vector<std::string> types(const Result& r) {
  std::vector<std::string> out;
  for (const Message& m : r.messages)
    if (m.type() != "log") out.push_back(m.type());
  return out;
}

TEST(VrmlProtocol, DefaultRunSendsWindowOneFrameScriptDoneEnd) {
  Submission s;
  s.write("cub.wrl", kBox);
  Result r = run_vrml(s.dir(), "cub.wrl");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(r.stream_ok);
  EXPECT_EQ(types(r), (std::vector<std::string>{"window", "frame", "script_done", "end"}));
  const Message* w = r.first("window");
  ASSERT_TRUE(w);
  EXPECT_EQ(w->header["title"], "cub.wrl");
  EXPECT_EQ(w->header["width"], 400);
  EXPECT_EQ(w->header["height"], 400);
  EXPECT_EQ(w->header["display_mode"]["double"], false);
  EXPECT_EQ(w->header["display_mode"]["depth"], true);
  const Message* f = r.first("frame");
  EXPECT_EQ(f->header["frame"], 1);
  EXPECT_EQ(f->header["virtual_ms"], 0.0);
  EXPECT_EQ(f->header["payload_bytes"], 400 * 400 * 4);
  EXPECT_EQ(r.first("end")->header["frames_presented"], 1);
}

TEST(VrmlProtocol, SameFileGivesByteIdenticalFrames) {
  Submission s;
  s.write("cub.wrl", std::string(kBox) +
                         "Transform { translation 2 1 0 rotation 1 1 0 0.7 children [ Shape "
                         "{ geometry Sphere { } } ] }\n");
  Result a = run_vrml(s.dir(), "cub.wrl");
  Result b = run_vrml(s.dir(), "cub.wrl");
  ASSERT_TRUE(a.first("frame") && b.first("frame"));
  EXPECT_EQ(a.first("frame")->payload, b.first("frame")->payload);
  EXPECT_EQ(a.first("frame")->header, b.first("frame")->header);
}

TEST(VrmlProtocol, ResizeStepChangesTheSizeOfLaterCaptures) {
  Submission s;
  s.write("cub.wrl", kBox);
  s.write("s.json", R"({"window": {"width": 200, "height": 150}, "steps": [
    {"capture": "small"}, {"resize": [300, 100]}, {"capture": "wide"}]})");
  Result r = run_vrml(s.dir(), "cub.wrl", "s.json");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.first("window")->header["width"], 200);
  auto frames = r.of_type("frame");
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0]->header["width"], 200);
  EXPECT_EQ(frames[0]->header["height"], 150);
  EXPECT_EQ(frames[0]->payload.size(), 200u * 150 * 4);
  EXPECT_EQ(frames[1]->header["name"], "wide");
  EXPECT_EQ(frames[1]->header["width"], 300);
  EXPECT_EQ(frames[1]->header["height"], 100);
  EXPECT_EQ(frames[1]->payload.size(), 300u * 100 * 4);
  EXPECT_EQ(frames[1]->header["frame"], 2);
  // The box stays centred in the new window, and the wide window's sides are background.
  EXPECT_GT(pixel(*frames[1], 150, 50)[0], 150);
  EXPECT_EQ(pixel(*frames[1], 2, 50)[0], 0);
}

TEST(VrmlProtocol, KeysAndMouseAreAcceptedWithOneLogAndChangeNothing) {
  Submission s;
  s.write("cub.wrl", kBox);
  s.write("s.json", R"({"steps": [{"capture": "a"}, {"key": "LEFT", "repeat": 3},
    {"mouse": "down", "x": 10, "y": 10}, {"drag": {"from": [0, 0], "to": [50, 50]}},
    {"idle": 5}, {"capture": "b"}]})");
  Result r = run_vrml(s.dir(), "cub.wrl", "s.json");
  ASSERT_EQ(r.exit_code, 0);
  auto frames = r.of_type("frame");
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0]->payload, frames[1]->payload);
  EXPECT_EQ(frames[1]->header["virtual_ms"], 50.0);  // 5 idle calls of the default 10 ms tick
  EXPECT_EQ(r.of_type("log").size(), 1u);
  EXPECT_EQ(r.first("script_done")->header["virtual_ms"], 50.0);
}

TEST(VrmlProtocol, MalformedFileIsTheProgramsFaultWithItsLine) {
  Submission s;
  s.write("bad.wrl", R"(#VRML V2.0 utf8
Shape { geometry Box { } }
Shape {
  geometry Sphere { radius 1 }
  appearance Appearance { material Material { diffuseColr 1 0 0 } }
}
)");
  Result r = run_vrml(s.dir(), "bad.wrl");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(types(r), std::vector<std::string>{"fault"});
  const Message* f = r.first("fault");
  ASSERT_TRUE(f);
  EXPECT_EQ(f->header["who"], "program");
  EXPECT_EQ(f->header["line"], 5);
  std::string msg = f->header["message"];
  EXPECT_NE(msg.find("diffuseColr"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 5"), std::string::npos) << msg;
}

TEST(VrmlProtocol, UnclosedBraceIsReportedAtTheEndOfTheFile) {
  Submission s;
  s.write("open.wrl", "#VRML V2.0 utf8\nShape {\n  geometry Box { }\n");
  Result r = run_vrml(s.dir(), "open.wrl");
  EXPECT_EQ(r.exit_code, 1);
  ASSERT_TRUE(r.first("fault"));
  EXPECT_EQ(r.first("fault")->header["line"], 4);
}

TEST(VrmlProtocol, FileWithoutVrmlHeaderIsRejectedAsABrowserWould) {
  Submission s;
  s.write("nohdr.wrl", "Shape { geometry Box { } }\n");
  s.write("inventor.wrl", "#Inventor V2.1 ascii\nSeparator { Cube { } }\n");
  for (const char* name : {"nohdr.wrl", "inventor.wrl"}) {
    Result r = run_vrml(s.dir(), name);
    EXPECT_EQ(r.exit_code, 1) << name;
    ASSERT_TRUE(r.first("fault")) << name;
    EXPECT_EQ(r.first("fault")->header["who"], "program");
    EXPECT_EQ(r.first("fault")->header["line"], 1);
    EXPECT_EQ(r.first("window"), nullptr);
  }
}

TEST(VrmlProtocol, MissingSceneFileIsAFaultNotACrash) {
  Submission s;
  Result r = run_vrml(s.dir(), "absent.wrl");
  EXPECT_EQ(r.exit_code, 1);
  ASSERT_TRUE(r.first("fault"));
  EXPECT_NE(r.first("fault")->header["message"].get<std::string>().find("absent.wrl"),
            std::string::npos);
}

TEST(VrmlProtocol, BadScriptIsTheGradersFault) {
  Submission s;
  s.write("cub.wrl", kBox);
  s.write("s.json", R"({"steps": [{"capture": "a"}, {"frobnicate": 1}]})");
  Result r = run_vrml(s.dir(), "cub.wrl", "s.json");
  EXPECT_EQ(r.exit_code, 2);
  ASSERT_TRUE(r.first("fault"));
  EXPECT_EQ(r.first("fault")->header["who"], "grader");
  EXPECT_NE(r.first("fault")->header["message"].get<std::string>().find("step 2"),
            std::string::npos);
  EXPECT_EQ(r.first("frame"), nullptr);
}

}  // namespace
}  // namespace vrmltest
