// What glgrade-vrml reports about the scene graph: the facts lab 1 grading checks.
#include <gtest/gtest.h>

#include "vrml_child.h"

namespace vrmltest {
namespace {

nlohmann::json trace_of(const std::string& wrl) {
  Submission s;
  s.write("scene.wrl", wrl);
  Result r = run_vrml(s.dir(), "scene.wrl");
  EXPECT_EQ(r.exit_code, 0);
  const Message* f = r.first("frame");
  if (!f) throw std::runtime_error("no frame");
  const Message* end = r.first("end");
  EXPECT_TRUE(end && end->header["trace"] == f->header["trace"]);
  return f->header["trace"];
}

TEST(VrmlTrace, SquarePyramidIsOneIndexedFaceSetWithFiveFaces) {
  auto t = trace_of(R"(#VRML V2.0 utf8
Shape { geometry IndexedFaceSet {
  coord Coordinate { point [ -1 -1 1, 1 -1 1, 1 -1 -1, -1 -1 -1, 0 1 0 ] }
  coordIndex [ 0 1 4 -1  1 2 4 -1  2 3 4 -1  3 0 4 -1  0 3 2 1 ]
} }
)");
  EXPECT_EQ(t["nodes"]["IndexedFaceSet"], 1);
  EXPECT_EQ(t["nodes"]["Shape"], 1);
  EXPECT_EQ(t["nodes"]["Coordinate"], 1);
  ASSERT_EQ(t["indexed_face_sets"].size(), 1u);
  auto ifs = t["indexed_face_sets"][0];
  EXPECT_EQ(ifs["faces"], 5);  // the last face has no closing -1
  EXPECT_EQ(ifs["face_sizes"], nlohmann::json({3, 3, 3, 3, 4}));
  EXPECT_EQ(ifs["vertices"], 5);
  EXPECT_EQ(ifs["points"], 5);
  EXPECT_EQ(ifs["solid"], true);
  EXPECT_EQ(ifs["ccw"], true);
  EXPECT_EQ(ifs["outward_faces"], 5);
  EXPECT_EQ(ifs["inward_faces"], 0);
}

// Lab 1, application 1: the order of a face's vertices decides which side is its front.
constexpr const char* kCubePoints =
    "coord Coordinate { point [ -1 1 1, 1 1 1, 1 1 -1, -1 1 -1, -1 -1 1, 1 -1 1, 1 -1 -1, "
    "-1 -1 -1 ] }\n";

nlohmann::json cube_face_set(const std::string& coord_index, const std::string& extra = "") {
  auto t = trace_of(std::string("#VRML V2.0 utf8\nShape { geometry IndexedFaceSet {\n") +
                    kCubePoints + "coordIndex [ " + coord_index + " ]\n" + extra + "} }\n");
  return t["indexed_face_sets"][0];
}

TEST(VrmlTrace, CubeOfTheManualHasEveryFaceOutward) {
  auto ifs = cube_face_set("0 1 2 3 -1 7 6 5 4 -1 0 4 5 1 -1 1 5 6 2 -1 2 6 7 3 -1 3 7 4 0");
  EXPECT_EQ(ifs["outward_faces"], 6);
  EXPECT_EQ(ifs["inward_faces"], 0);
}

TEST(VrmlTrace, OneFaceListedBackwardsTurnsInward) {
  auto ifs = cube_face_set("3 2 1 0 -1 7 6 5 4 -1 0 4 5 1 -1 1 5 6 2 -1 2 6 7 3 -1 3 7 4 0");
  EXPECT_EQ(ifs["outward_faces"], 5);
  EXPECT_EQ(ifs["inward_faces"], 1);
}

TEST(VrmlTrace, StartingAFaceAtAnotherVertexKeepsItsSide) {
  auto ifs = cube_face_set("1 2 3 0 -1 7 6 5 4 -1 0 4 5 1 -1 1 5 6 2 -1 2 6 7 3 -1 3 7 4 0");
  EXPECT_EQ(ifs["outward_faces"], 6);
  EXPECT_EQ(ifs["inward_faces"], 0);
}

TEST(VrmlTrace, CcwFalseTurnsEveryFace) {
  auto ifs = cube_face_set("0 1 2 3 -1 7 6 5 4 -1 0 4 5 1 -1 1 5 6 2 -1 2 6 7 3 -1 3 7 4 0",
                           "ccw FALSE\n");
  EXPECT_EQ(ifs["outward_faces"], 0);
  EXPECT_EQ(ifs["inward_faces"], 6);
}

TEST(VrmlTrace, TwistedFaceIsNeitherOutwardNorInward) {
  // 0 2 1 3 crosses itself: a bow tie with no area.
  auto ifs = cube_face_set("0 2 1 3 -1 7 6 5 4 -1 0 4 5 1 -1 1 5 6 2 -1 2 6 7 3 -1 3 7 4 0");
  EXPECT_EQ(ifs["faces"], 6);
  EXPECT_EQ(ifs["outward_faces"], 5);
  EXPECT_EQ(ifs["inward_faces"], 0);
}

TEST(VrmlTrace, FacesOfVrml1HaveNoOrientation) {
  auto t = trace_of(
      "#VRML V1.0 ascii\nSeparator { Coordinate3 { point [ 0 0 0, 1 0 0, 0 1 0 ] }\n"
      "IndexedFaceSet { coordIndex [ 0, 1, 2, -1 ] } }\n");
  auto ifs = t["indexed_face_sets"][0];
  EXPECT_EQ(ifs["faces"], 1);
  EXPECT_TRUE(ifs["outward_faces"].is_null());
  EXPECT_TRUE(ifs["inward_faces"].is_null());
}

TEST(VrmlTrace, TriangularPrismHasFiveFacesAndSixVertices) {
  auto t = trace_of(R"(#VRML V2.0 utf8
Shape { geometry DEF PRISM IndexedFaceSet {
  coord Coordinate { point [ -1 -1 1, 1 -1 1, 0 1 1, -1 -1 -1, 1 -1 -1, 0 1 -1, 5 5 5 ] }
  coordIndex [ 0 1 2 -1 5 4 3 -1 0 3 4 1 -1 1 4 5 2 -1 2 5 3 0 -1 ]
  solid FALSE
} }
)");
  auto ifs = t["indexed_face_sets"][0];
  EXPECT_EQ(ifs["faces"], 5);
  EXPECT_EQ(ifs["vertices"], 6);  // the unused seventh point is not a vertex of the prism
  EXPECT_EQ(ifs["points"], 7);
  EXPECT_EQ(ifs["def"], "PRISM");
  EXPECT_EQ(ifs["solid"], false);
}

TEST(VrmlTrace, DefUseTransformPairCountsEveryReference) {
  auto t = trace_of(R"(#VRML V2.0 utf8
DEF LEFT Transform { translation -1.5 0 0 children [
  DEF BOX Shape { appearance DEF RED Appearance { material Material { diffuseColor 1 0 0 } }
                  geometry Box { } } ] }
Transform { translation 1.5 0 0 children [ USE BOX ] }
Transform { translation 0 2 0 children [ Shape { appearance USE RED geometry Cone { } } ] }
)");
  EXPECT_EQ(t["nodes"]["Transform"], 3);
  EXPECT_EQ(t["nodes"]["Shape"], 3);
  EXPECT_EQ(t["nodes"]["Box"], 2);
  EXPECT_EQ(t["nodes"]["Cone"], 1);
  EXPECT_EQ(t["nodes"]["Appearance"], 3);
  EXPECT_EQ(t["nodes"]["Material"], 3);
  EXPECT_EQ(t["unique_nodes"]["Shape"], 2);
  EXPECT_EQ(t["unique_nodes"]["Box"], 1);
  EXPECT_EQ(t["unique_nodes"]["Material"], 1);
  EXPECT_EQ(t["defs"]["BOX"], nlohmann::json({{"type", "Shape"}, {"uses", 1}}));
  EXPECT_EQ(t["defs"]["RED"]["uses"], 1);
  EXPECT_EQ(t["defs"]["LEFT"]["uses"], 0);
  EXPECT_EQ(t["top_level"], nlohmann::json({"Transform", "Transform", "Transform"}));
}

TEST(VrmlTrace, CubeOfCylinderEdgesAndSphereCornersIsCounted) {
  // Lab 1, application 4, reduced to one edge and two corners.
  auto t = trace_of(R"(#VRML V2.0 utf8
Group { children [
  DirectionalLight { direction 0 -1 -1 }
  Background { skyColor 1 1 1 }
  Transform { rotation 0 0 1 1.5708 children [ Shape {
    appearance Appearance { material Material { diffuseColor 0 0 1 } }
    geometry Cylinder { radius 0.1 height 2 } } ] }
  Transform { translation -1 0 0 children [ DEF CORNER Shape {
    appearance Appearance { material Material { diffuseColor 1 0 0 } }
    geometry Sphere { radius 0.2 } } ] }
  Transform { translation 1 0 0 children [ USE CORNER ] }
] }
)");
  EXPECT_EQ(t["nodes"]["Group"], 1);
  EXPECT_EQ(t["nodes"]["Cylinder"], 1);
  EXPECT_EQ(t["nodes"]["Sphere"], 2);
  EXPECT_EQ(t["nodes"]["DirectionalLight"], 1);
  EXPECT_EQ(t["nodes"]["Background"], 1);
  EXPECT_EQ(t["nodes"]["Transform"], 3);
  EXPECT_EQ(t["top_level"], nlohmann::json({"Group"}));
  EXPECT_TRUE(t["indexed_face_sets"].empty());
}

TEST(VrmlTrace, LoneTopLevelSeparatorOfVrml1IsCountedAsTheFileWroteIt) {
  auto t = trace_of("#VRML V1.0 ascii\nSeparator { Cube { } }\n");
  EXPECT_EQ(t["nodes"]["Separator"], 1);
  EXPECT_EQ(t["nodes"]["Cube"], 1);
  EXPECT_EQ(t["top_level"], nlohmann::json({"Separator"}));
}

}  // namespace
}  // namespace vrmltest
