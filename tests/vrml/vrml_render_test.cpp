// What glgrade-vrml draws: the camera a browser would use, the colours the file asks for.
#include <gtest/gtest.h>

#include "vrml_child.h"

namespace vrmltest {
namespace {

const char* kRedBox = R"(#VRML V2.0 utf8
Shape {
  appearance Appearance { material Material { diffuseColor 1 0 0 } }
  geometry Box { size 2 2 2 }
}
)";

bool reddish(std::array<int, 4> p) {
  return p[0] > 150 && p[1] < 40 && p[2] < 40;
}
bool greenish(std::array<int, 4> p) {
  return p[1] > 150 && p[0] < 40 && p[2] < 40;
}
bool black(std::array<int, 4> p) {
  return p[0] == 0 && p[1] == 0 && p[2] == 0;
}

// Counts the pixels of a colour class in the columns [x0, x1).
template <typename Pred>
int count_in_columns(const Message& f, int x0, int x1, Pred pred) {
  int n = 0, h = f.header.at("height");
  for (int y = 0; y < h; y += 2)
    for (int x = x0; x < x1; x += 2) n += pred(pixel(f, x, y));
  return n;
}

const Message& only_frame(const Result& r) {
  auto frames = r.of_type("frame");
  EXPECT_EQ(frames.size(), 1u);
  if (frames.empty()) throw std::runtime_error("no frame");
  return *frames[0];
}

TEST(VrmlRender, RedBoxWithoutViewpointIsFramedAtTheCentreOnBlack) {
  Submission s;
  s.write("box.wrl", kRedBox);
  Result r = run_vrml(s.dir(), "box.wrl");
  ASSERT_EQ(r.exit_code, 0);
  const Message& f = only_frame(r);
  EXPECT_EQ(f.header["name"], "initial");
  ASSERT_EQ(f.header["width"], 400);
  ASSERT_EQ(f.header["height"], 400);
  ASSERT_EQ(f.payload.size(), 400u * 400 * 4);
  EXPECT_TRUE(reddish(pixel(f, 200, 200)));
  for (auto [x, y] : {std::pair{0, 0}, {399, 0}, {0, 399}, {399, 399}})
    EXPECT_TRUE(black(pixel(f, x, y))) << x << "," << y;
  EXPECT_EQ(pixel(f, 200, 200)[3], 255);
  EXPECT_EQ(f.header["state"]["camera"]["source"], "view_all");
}

const char* kSphereAndBoxOnTheZAxis = R"(
Transform { translation 0 0 -2 children [
  Shape { appearance Appearance { material Material { diffuseColor 0 1 0 } } geometry Sphere { } } ] }
Transform { translation 0 0 2 children [
  Shape { appearance Appearance { material Material { diffuseColor 1 0 0 } } geometry Box { } } ] }
)";

// Seen from +x looking down -x, world -z is to the viewer's right and +z to the left. The
// default camera (from +z) would put both objects on one vertical line instead.
void expect_seen_from_plus_x(const std::string& viewpoint) {
  Submission s;
  s.write("vp.wrl", "#VRML V2.0 utf8\n" + viewpoint + kSphereAndBoxOnTheZAxis);
  Result r = run_vrml(s.dir(), "vp.wrl");
  ASSERT_EQ(r.exit_code, 0);
  const Message& f = only_frame(r);
  EXPECT_GT(count_in_columns(f, 200, 400, greenish), 500);
  EXPECT_EQ(count_in_columns(f, 0, 200, greenish), 0);
  EXPECT_GT(count_in_columns(f, 0, 200, reddish), 500);
  EXPECT_EQ(count_in_columns(f, 200, 400, reddish), 0);
  EXPECT_EQ(f.header["state"]["camera"]["source"], "Viewpoint");
  auto pos = f.header["state"]["camera"]["position"];
  EXPECT_NEAR(pos[0].get<double>(), 10.0, 1e-3);
  EXPECT_NEAR(pos[2].get<double>(), 0.0, 1e-3);
}

TEST(VrmlRender, FileViewpointFromPlusXShowsMinusZOnTheRight) {
  expect_seen_from_plus_x(
      "Viewpoint { position 10 0 0 orientation 0 1 0 1.5708 description \"side\" }\n");
}

TEST(VrmlRender, ViewpointUnderARotatedTransformTurnsWithIt) {
  // The default Viewpoint (at +z, looking -z) carried round a quarter turn about y.
  expect_seen_from_plus_x(
      "Transform { rotation 0 1 0 1.5708 children [ Viewpoint { position 0 0 10 } ] }\n");
}

TEST(VrmlRender, ViewpointInsideATransformIsPlacedByIt) {
  // The Viewpoint is at the origin of a Transform moved to z = 10: it must look at the box
  // from there (box in view) rather than from the world origin (inside the box: all culled).
  Submission s;
  s.write("nested.wrl", std::string(R"(#VRML V2.0 utf8
Transform { translation 0 0 10 children [ Viewpoint { position 0 0 0 } ] }
)") + (kRedBox + 16));
  Result r = run_vrml(s.dir(), "nested.wrl");
  ASSERT_EQ(r.exit_code, 0);
  const Message& f = only_frame(r);
  EXPECT_TRUE(reddish(pixel(f, 200, 200)));
  EXPECT_TRUE(black(pixel(f, 5, 5)));
  auto pos = f.header["state"]["camera"]["position"];
  EXPECT_NEAR(pos[2].get<double>(), 10.0, 1e-4);
}

TEST(VrmlRender, FieldOfViewSpansTheSmallerWindowSide) {
  // VRML97: fieldOfView is the angle across the smaller side. A 2-unit box whose front is 9
  // units away spans 200 * (1/9) / tan(0.3927) = 53.7 px of a 200 px side, tall or wide; an
  // angle taken across the height alone would make it 107 px wide in the tall window.
  Submission s;
  s.write("fov.wrl", R"(#VRML V2.0 utf8
Viewpoint { position 0 0 10 fieldOfView 0.785398 }
Shape { appearance Appearance { material Material { emissiveColor 1 0 0 } } geometry Box { } }
)");
  s.write("s.json", R"({"window": {"width": 200, "height": 400}, "steps": [
    {"capture": "tall"}, {"resize": [400, 200]}, {"capture": "wide"}]})");
  Result r = run_vrml(s.dir(), "fov.wrl", "s.json");
  ASSERT_EQ(r.exit_code, 0);
  for (const Message* f : r.of_type("frame")) {
    int w = f->header["width"], h = f->header["height"];
    int across = 0, down = 0;
    for (int x = 0; x < w; ++x) across += pixel(*f, x, h / 2)[0] > 128;
    for (int y = 0; y < h; ++y) down += pixel(*f, w / 2, y)[0] > 128;
    EXPECT_NEAR(across, 54, 3) << f->header["name"];
    EXPECT_NEAR(down, 54, 3) << f->header["name"];
  }
}

TEST(VrmlRender, BackgroundSkyColourIsBehindTheSceneEvenWhenWrittenLast) {
  Submission s;
  s.write("bg.wrl", std::string(kRedBox) + "Background { skyColor [ 0 0 1 ] }\n");
  Result r = run_vrml(s.dir(), "bg.wrl");
  ASSERT_EQ(r.exit_code, 0);
  const Message& f = only_frame(r);
  for (auto [x, y] : {std::pair{0, 0}, {399, 0}, {0, 399}, {399, 399}}) {
    auto p = pixel(f, x, y);
    EXPECT_EQ(p[0], 0);
    EXPECT_EQ(p[1], 0);
    EXPECT_EQ(p[2], 255);
  }
  EXPECT_TRUE(reddish(pixel(f, 200, 200)));
}

TEST(VrmlRender, OnlyTheFirstBackgroundIsShownAsABrowserBindsIt) {
  Submission s;
  s.write("two.wrl", R"(#VRML V2.0 utf8
Background { skyColor [ 0 0 1 ] }
Group { children [ Background { skyColor [ 0 1 0 ] } Shape { geometry Box { } } ] }
Background { skyColor [ 1 1 0 ] }
)");
  Result r = run_vrml(s.dir(), "two.wrl");
  ASSERT_EQ(r.exit_code, 0);
  const Message& f = only_frame(r);
  auto p = pixel(f, 0, 0);
  EXPECT_EQ(p[0], 0);
  EXPECT_EQ(p[1], 0);
  EXPECT_EQ(p[2], 255);
  EXPECT_EQ(f.header["trace"]["nodes"]["Background"], 3);  // the trace still shows the file
}

TEST(VrmlRender, NearerShapeHidesAFartherOneWhicheverIsWrittenFirst) {
  // A small green box in front of a big red one; written near-first, so without a depth test
  // the far box would paint over it.
  Submission s;
  s.write("depth.wrl", R"(#VRML V2.0 utf8
Viewpoint { position 0 0 10 }
Transform { translation 0 0 2 children [ Shape {
  appearance Appearance { material Material { diffuseColor 0 1 0 } } geometry Box { } } ] }
Transform { translation 0 0 -2 children [ Shape {
  appearance Appearance { material Material { diffuseColor 1 0 0 } } geometry Box { size 6 6 1 } } ] }
)");
  Result r = run_vrml(s.dir(), "depth.wrl");
  ASSERT_EQ(r.exit_code, 0);
  const Message& f = only_frame(r);
  EXPECT_TRUE(greenish(pixel(f, 200, 200)));
  EXPECT_TRUE(reddish(pixel(f, 200, 100)));
}

TEST(VrmlRender, HeadlightLightsTheSceneUnlessNavigationInfoTurnsItOff) {
  Submission s;
  s.write("on.wrl", kRedBox);
  s.write("off.wrl", std::string(kRedBox) + "NavigationInfo { headlight FALSE }\n");
  Result on = run_vrml(s.dir(), "on.wrl");
  Result off = run_vrml(s.dir(), "off.wrl");
  ASSERT_EQ(on.exit_code, 0);
  ASSERT_EQ(off.exit_code, 0);
  EXPECT_GT(pixel(only_frame(on), 200, 200)[0], 150);
  EXPECT_LT(pixel(only_frame(off), 200, 200)[0], 80);
  EXPECT_EQ(only_frame(off).header["state"]["headlight"], false);
}

// Lab 1, application 1: reversing the vertex order of one cube face makes it a back face, which
// a browser culls (solid TRUE), so the cube shows a hole where that face was.
TEST(VrmlRender, ReversedCubeFaceFacingTheViewerDisappears) {
  auto cube = [](const char* front) {
    return std::string(R"(#VRML V2.0 utf8
Shape { geometry IndexedFaceSet {
  coord Coordinate { point [ -1 1 1, 1 1 1, 1 1 -1, -1 1 -1, -1 -1 1, 1 -1 1, 1 -1 -1, -1 -1 -1 ] }
  coordIndex [ 0, 1, 2, 3, -1
    7, 6, 5, 4, -1, )") +
           front + R"(, -1, 1, 5, 6, 2, -1, 2, 6, 7, 3, -1, 3, 7, 4, 0 ]
} }
)";
  };
  Submission s;
  s.write("good.wrl", cube("0, 4, 5, 1"));
  s.write("reversed.wrl", cube("1, 5, 4, 0"));
  Result good = run_vrml(s.dir(), "good.wrl");
  Result reversed = run_vrml(s.dir(), "reversed.wrl");
  ASSERT_EQ(good.exit_code, 0);
  ASSERT_EQ(reversed.exit_code, 0);
  EXPECT_GT(pixel(only_frame(good), 200, 200)[0], 100);  // default Material: lit grey-white
  EXPECT_TRUE(black(pixel(only_frame(reversed), 200, 200)));
}

TEST(VrmlRender, PyramidFacesTakeTheirPerFaceColour) {
  // Square pyramid, apex up; the face towards +z (the default camera) is red.
  Submission s;
  s.write("pyr.wrl", R"(#VRML V2.0 utf8
Viewpoint { position 0 0.3 6 }
Shape { geometry IndexedFaceSet {
  coord Coordinate { point [ -1 -1 1, 1 -1 1, 1 -1 -1, -1 -1 -1, 0 1 0 ] }
  coordIndex [ 0 1 4 -1  1 2 4 -1  2 3 4 -1  3 0 4 -1  0 3 2 1 -1 ]
  color Color { color [ 1 0 0, 0 1 0, 0 0 1, 1 1 0, 1 0 1 ] }
  colorPerVertex FALSE
} }
)");
  Result r = run_vrml(s.dir(), "pyr.wrl");
  ASSERT_EQ(r.exit_code, 0);
  auto p = pixel(only_frame(r), 200, 220);
  EXPECT_GT(p[0], 100);
  EXPECT_LT(p[1], 30);
  EXPECT_LT(p[2], 30);
}

TEST(VrmlRender, Vrml1FilesAreRenderedToo) {
  Submission s;
  s.write("old.wrl", "#VRML V1.0 ascii\nSeparator { Material { diffuseColor 1 0 0 } Cube { } }\n");
  Result r = run_vrml(s.dir(), "old.wrl");
  ASSERT_EQ(r.exit_code, 0);
  const Message& f = only_frame(r);
  EXPECT_TRUE(reddish(pixel(f, 200, 200)));
  EXPECT_EQ(f.header["state"]["vrml_version"], "1.0");
}

TEST(VrmlRender, TimeSensorFollowsTheVirtualClock) {
  // The box slides from x = -2 to x = 2 over 2 s; captured at 0, 1 s and 2 s (virtual).
  Submission s;
  s.write("anim.wrl", R"(#VRML V2.0 utf8
Viewpoint { position 0 0 12 }
DEF T Transform { children [ Shape {
  appearance Appearance { material Material { diffuseColor 1 0 0 } } geometry Box { size 1 1 1 } } ] }
DEF TS TimeSensor { cycleInterval 4 loop TRUE }
DEF PI PositionInterpolator { key [ 0 0.5 1 ] keyValue [ -2 0 0, 2 0 0, -2 0 0 ] }
ROUTE TS.fraction_changed TO PI.set_fraction
ROUTE PI.value_changed TO T.set_translation
)");
  s.write("s.json", R"({"steps": [{"capture": "t0"}, {"wait_ms": 1000}, {"capture": "t1"},
                                   {"capture": "t2", "at_ms": 2000}]})");
  Result r = run_vrml(s.dir(), "anim.wrl", "s.json");
  ASSERT_EQ(r.exit_code, 0);
  auto frames = r.of_type("frame");
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[1]->header["virtual_ms"], 1000.0);
  EXPECT_EQ(frames[2]->header["virtual_ms"], 2000.0);
  // x = -2 at 0 s, 0 at 1 s, +2 at 2 s: left of centre, centre, right of centre.
  EXPECT_GT(count_in_columns(*frames[0], 0, 150, reddish), 100);
  EXPECT_EQ(count_in_columns(*frames[0], 250, 400, reddish), 0);
  EXPECT_TRUE(reddish(pixel(*frames[1], 200, 200)));
  EXPECT_EQ(count_in_columns(*frames[1], 0, 150, reddish), 0);
  EXPECT_GT(count_in_columns(*frames[2], 250, 400, reddish), 100);
  EXPECT_EQ(count_in_columns(*frames[2], 0, 150, reddish), 0);
}

}  // namespace
}  // namespace vrmltest
