// The state snapshot reports what the student's GL calls left behind, by GL name.
#include <gtest/gtest.h>

#include <algorithm>

#include "osmesa_fixture.h"
#include "trace.h"

namespace glgrade::trace::testing {
namespace {

using nlohmann::json;
using StateSnapshot = OSMesaTest;

bool contains(const json& list, const char* name) {
  return std::find(list.begin(), list.end(), json(name)) != list.end();
}

TEST_F(StateSnapshot, DefaultsOfAFreshContext) {
  json s = state_snapshot();
  EXPECT_EQ(s["error"], "GL_NO_ERROR");
  EXPECT_EQ(s["depth"], (json{{"func", "GL_LESS"}, {"mask", true}}));
  EXPECT_EQ(s["cull_face_mode"], "GL_BACK");
  EXPECT_EQ(s["front_face"], "GL_CCW");
  EXPECT_EQ(s["polygon_mode"], (json{{"front", "GL_FILL"}, {"back", "GL_FILL"}}));
  EXPECT_EQ(s["shade_model"], "GL_SMOOTH");
  EXPECT_EQ(s["blend"], (json{{"src", "GL_ONE"}, {"dst", "GL_ZERO"}}));
  EXPECT_EQ(s["matrix_mode"], "GL_MODELVIEW");
  EXPECT_EQ(s["viewport"], (json{0, 0, kWidth, kHeight}));
  EXPECT_EQ(s["current_color"], (json{1, 1, 1, 1}));
  EXPECT_EQ(s["point_size"], 1.0);
  EXPECT_EQ(s["line_width"], 1.0);
  EXPECT_EQ(s["enabled"], json{"GL_DITHER"});
  EXPECT_EQ(s["lights"], json::object());
  EXPECT_EQ(s["clip_planes"], json::object());
  EXPECT_EQ(s["material"]["front"]["diffuse"], (json{0.8, 0.8, 0.8, 1}));
  EXPECT_EQ(s["color_material"],
            (json{{"face", "GL_FRONT_AND_BACK"}, {"mode", "GL_AMBIENT_AND_DIFFUSE"}}));
  EXPECT_EQ(s["light_model"]["two_side"], false);
  EXPECT_EQ(s["texture"]["env_mode"], "GL_MODULATE");
  EXPECT_EQ(s["texture"]["binding_2d"], 0);
  EXPECT_FALSE(s.contains("snapshot_query_error"));
}

TEST_F(StateSnapshot, DepthTestAndFuncAsSet) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_FALSE);
  json s = state_snapshot();
  EXPECT_TRUE(contains(s["enabled"], "GL_DEPTH_TEST"));
  EXPECT_EQ(s["depth"], (json{{"func", "GL_GREATER"}, {"mask", false}}));
}

TEST_F(StateSnapshot, DisabledCapabilityIsNotListed) {
  glEnable(GL_CULL_FACE);
  glDisable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glFrontFace(GL_CW);
  json s = state_snapshot();
  EXPECT_FALSE(contains(s["enabled"], "GL_CULL_FACE"));
  EXPECT_EQ(s["cull_face_mode"], "GL_FRONT");
  EXPECT_EQ(s["front_face"], "GL_CW");
}

TEST_F(StateSnapshot, OnlyEnabledLightsAreReported) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT1);
  const GLfloat pos[] = {1, 2, 3, 0};
  const GLfloat red[] = {1, 0, 0, 1};
  glLightfv(GL_LIGHT1, GL_POSITION, pos);  // identity modelview: eye == object coordinates
  glLightfv(GL_LIGHT1, GL_DIFFUSE, red);
  glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30.f);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.5f);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, red);  // configured but never enabled
  json s = state_snapshot();
  EXPECT_TRUE(contains(s["enabled"], "GL_LIGHTING"));
  EXPECT_TRUE(contains(s["enabled"], "GL_LIGHT1"));
  EXPECT_FALSE(contains(s["enabled"], "GL_LIGHT0"));
  ASSERT_EQ(s["lights"].size(), 1u);
  const json& l = s["lights"]["GL_LIGHT1"];
  EXPECT_EQ(l["position"], (json{1, 2, 3, 0}));
  EXPECT_EQ(l["diffuse"], (json{1, 0, 0, 1}));
  EXPECT_EQ(l["spot_cutoff"], 30.0);
  EXPECT_EQ(l["spot_direction"], (json{0, 0, -1}));
  EXPECT_EQ(l["attenuation"], (json{{"constant", 1.0}, {"linear", 0.5}, {"quadratic", 0.0}}));
}

TEST_F(StateSnapshot, TranslationIsInMatrixElements12To14) {
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(1.5f, -2.f, 3.f);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1, 1, -1, 1, 1, 3);
  json s = state_snapshot();
  const json& mv = s["matrices"]["modelview"];
  ASSERT_EQ(mv.size(), 16u);
  EXPECT_EQ(mv[12], 1.5);
  EXPECT_EQ(mv[13], -2.0);
  EXPECT_EQ(mv[14], 3.0);
  EXPECT_EQ(mv[0], 1.0);
  EXPECT_EQ(mv[3], 0.0);  // column-major: a row-major dump would put the 1.5 here
  EXPECT_EQ(s["matrices"]["projection"][14], -2.0);  // -(far+near)/(far-near)
  EXPECT_EQ(s["matrix_mode"], "GL_PROJECTION");
  EXPECT_EQ(s["matrices"]["texture"][0], 1.0);
}

TEST_F(StateSnapshot, EnabledClipPlaneEquationOnly) {
  const GLdouble eq[] = {0, 1, 0, -0.5};
  glClipPlane(GL_CLIP_PLANE2, eq);
  glEnable(GL_CLIP_PLANE2);
  glClipPlane(GL_CLIP_PLANE0, eq);  // set but disabled
  json s = state_snapshot();
  EXPECT_EQ(s["clip_planes"], (json{{"GL_CLIP_PLANE2", {0, 1, 0, -0.5}}}));
  EXPECT_TRUE(contains(s["enabled"], "GL_CLIP_PLANE2"));
}

TEST_F(StateSnapshot, MaterialColorMaterialBlendAndPolygonMode) {
  const GLfloat spec[] = {0.25f, 0.5f, 0.75f, 1};
  glMaterialfv(GL_BACK, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT, GL_SHININESS, 64.f);
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glPolygonMode(GL_BACK, GL_LINE);
  glShadeModel(GL_FLAT);
  glColor3f(0.1f, 0.2f, 0.3f);
  json s = state_snapshot();
  EXPECT_EQ(s["material"]["back"]["specular"], (json{0.25, 0.5, 0.75, 1}));
  EXPECT_EQ(s["material"]["front"]["specular"], (json{0, 0, 0, 1}));
  EXPECT_EQ(s["material"]["front"]["shininess"], 64.0);
  EXPECT_EQ(s["color_material"], (json{{"face", "GL_FRONT"}, {"mode", "GL_DIFFUSE"}}));
  EXPECT_EQ(s["blend"], (json{{"src", "GL_SRC_ALPHA"}, {"dst", "GL_ONE_MINUS_SRC_ALPHA"}}));
  EXPECT_EQ(s["polygon_mode"], (json{{"front", "GL_FILL"}, {"back", "GL_LINE"}}));
  EXPECT_EQ(s["shade_model"], "GL_FLAT");
  EXPECT_EQ(s["current_color"], (json{0.1, 0.2, 0.3, 1}));
}

TEST_F(StateSnapshot, BoundTextureParametersAndSize) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  std::vector<unsigned char> texels(8 * 4 * 3, 200);
  glTexImage2D(GL_TEXTURE_2D, 0, 3, 8, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, texels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  glEnable(GL_TEXTURE_2D);
  json s = state_snapshot();
  const json& t = s["texture"];
  EXPECT_EQ(t["binding_2d"], tex);
  EXPECT_EQ(t["width"], 8);
  EXPECT_EQ(t["height"], 4);
  EXPECT_EQ(t["border"], 0);
  EXPECT_EQ(t["min_filter"], "GL_LINEAR");
  EXPECT_EQ(t["mag_filter"], "GL_LINEAR");
  EXPECT_EQ(t["wrap_s"], "GL_CLAMP");
  EXPECT_EQ(t["wrap_t"], "GL_REPEAT");
  EXPECT_EQ(t["env_mode"], "GL_DECAL");
  // GL keeps the legacy component count as given; a named format would be reported by name.
  EXPECT_EQ(t["internal_format"], "3");
  EXPECT_TRUE(contains(s["enabled"], "GL_TEXTURE_2D"));
  glDeleteTextures(1, &tex);
}

TEST_F(StateSnapshot, NamedInternalFormat) {
  std::vector<unsigned char> texels(2 * 2 * 4, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  EXPECT_EQ(state_snapshot()["texture"]["internal_format"], "GL_RGBA8");
}

TEST_F(StateSnapshot, ReportsAndClearsTheStudentsError) {
  glEnable(0x7FFF);  // GL_INVALID_ENUM
  json s = state_snapshot();
  EXPECT_EQ(s["error"], "GL_INVALID_ENUM");
  EXPECT_FALSE(s.contains("snapshot_query_error"));
  EXPECT_EQ(state_snapshot()["error"], "GL_NO_ERROR");
}

TEST_F(StateSnapshot, InsideBeginEndSaysSoInsteadOfReportingDefaults) {
  glBegin(GL_POINTS);
  json s = state_snapshot();
  glEnd();
  EXPECT_EQ(s, (json{{"inside_begin_end", true}}));
  EXPECT_EQ(state_snapshot()["enabled"], json{"GL_DITHER"});
}

TEST_F(StateSnapshot, PointSizeLineWidthClearColorViewport) {
  glPointSize(4.f);
  glLineWidth(2.5f);
  glClearColor(0.f, 0.5f, 1.f, 0.25f);
  glViewport(2, 3, 20, 10);
  json s = state_snapshot();
  EXPECT_EQ(s["point_size"], 4.0);
  EXPECT_EQ(s["line_width"], 2.5);
  EXPECT_EQ(s["clear_color"], (json{0, 0.5, 1, 0.25}));
  EXPECT_EQ(s["viewport"], (json{2, 3, 20, 10}));
}

TEST_F(StateSnapshot, HasExactlyTheDocumentedSections) {
  std::vector<std::string> keys;
  json s = state_snapshot();
  for (const auto& [key, value] : s.items()) keys.push_back(key);
  EXPECT_EQ(keys,
            (std::vector<std::string>{
                "blend",         "clear_color", "clip_planes",  "color_material", "cull_face_mode",
                "current_color", "depth",       "enabled",      "error",          "front_face",
                "light_model",   "lights",      "line_width",   "material",       "matrices",
                "matrix_mode",   "point_size",  "polygon_mode", "shade_model",    "texture",
                "viewport"}));
}

// Equal state must give byte-equal run.json: object keys are sorted by nlohmann::json itself,
// but the lists are the snapshot's own, and must not follow the order of the program's calls.
TEST_F(StateSnapshot, EnabledListIsInAFixedOrderWhateverTheCallOrder) {
  const GLdouble eq[] = {0, 1, 0, 0};
  glClipPlane(GL_CLIP_PLANE1, eq);
  for (GLenum cap :
       {GL_LIGHTING, GL_LIGHT2, GL_DEPTH_TEST, GL_CLIP_PLANE1, GL_CULL_FACE, GL_LIGHT0, GL_BLEND})
    glEnable(cap);
  const json forward = state_snapshot();
  for (GLenum cap :
       {GL_LIGHTING, GL_LIGHT2, GL_DEPTH_TEST, GL_CLIP_PLANE1, GL_CULL_FACE, GL_LIGHT0, GL_BLEND})
    glDisable(cap);
  for (GLenum cap :
       {GL_BLEND, GL_LIGHT0, GL_CULL_FACE, GL_CLIP_PLANE1, GL_DEPTH_TEST, GL_LIGHT2, GL_LIGHTING})
    glEnable(cap);
  const json backward = state_snapshot();
  ASSERT_EQ(forward["enabled"].size(), 8u) << forward["enabled"];  // and GL_DITHER
  EXPECT_EQ(backward["enabled"], forward["enabled"]);
  EXPECT_EQ(backward.dump(), forward.dump());
}

TEST(StateSnapshotWithoutContext, SaysSoInsteadOfQuerying) {
  EXPECT_EQ(state_snapshot(), (json{{"no_context", true}}));
}

}  // namespace
}  // namespace glgrade::trace::testing
