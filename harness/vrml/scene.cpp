#include "scene.h"

#include <GL/gl.h>
#include <Inventor/SbViewportRegion.h>
#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoPath.h>
#include <Inventor/VRMLnodes/SoVRMLBackground.h>
#include <Inventor/VRMLnodes/SoVRMLNavigationInfo.h>
#include <Inventor/VRMLnodes/SoVRMLViewpoint.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoGetMatrixAction.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/elements/SoGLCacheContextElement.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/errors/SoReadError.h>
#include <Inventor/fields/SoSFTime.h>
#include <Inventor/lists/SoPathList.h>
#include <Inventor/nodes/SoDirectionalLight.h>
#include <Inventor/nodes/SoGroup.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/sensors/SoSensorManager.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>

#include "summary.h"

namespace glgrade::vrml {
namespace {

using nlohmann::json;

std::vector<std::string> g_read_errors;  // since the last load()
std::vector<std::string> g_warnings;     // since the last take_warnings()
constexpr size_t kMaxMessages = 50;

// Coin's text with its tab and column padding folded: "Unknown field "diffuseColr" in
// "VRMLMaterial" Occurred at line 5 in cub.wrl".
std::string tidy(std::string s) {
  const std::string prefix = "Coin read error: ";
  if (s.compare(0, prefix.size(), prefix) == 0) s.erase(0, prefix.size());
  std::string out;
  bool space = false;
  for (char c : s) {
    if (c == '\n' || c == '\t' || c == ' ') {
      space = true;
    } else {
      if (space && !out.empty()) out += ' ';
      space = false;
      out += c;
    }
  }
  return out;
}

void on_read_error(const SoError* error, void*) {
  if (g_read_errors.size() < kMaxMessages)
    g_read_errors.push_back(tidy(error->getDebugString().getString()));
}

void on_debug_error(const SoError* error, void*) {
  std::string text = error->getDebugString().getString();
  // Coin asks GLX whether rendering is direct; with OSMesa there is no GLX context to ask, and
  // it goes on correctly ("Rendering is direct"). Not worth a log line per run.
  if (text.find("glxglue") != std::string::npos) return;
  if (g_warnings.size() < kMaxMessages) g_warnings.push_back(tidy(text));
}

int line_of(const std::string& message) {
  static const std::regex re("line (\\d+)");
  std::smatch m;
  if (std::regex_search(message, m, re)) return std::stoi(m[1].str());
  return 0;
}

json vec(const SbVec3f& v) {
  return json::array({v[0], v[1], v[2]});
}

}  // namespace

void Scene::init_coin() {
  SoDB::init();
  // realTime would otherwise follow the wall clock through a timer sensor.
  SoDB::enableRealTimeSensor(FALSE);
  static_cast<SoSFTime*>(SoDB::getGlobalField("realTime"))->setValue(SbTime(0.0));
  SoReadError::setHandlerCallback(on_read_error, nullptr);
  SoDebugError::setHandlerCallback(on_debug_error, nullptr);
}

Scene::~Scene() {
  delete action_;
  if (root_) root_->unref();
}

std::vector<std::string> Scene::take_warnings() {
  std::vector<std::string> out;
  out.swap(g_warnings);
  return out;
}

bool Scene::load(const std::string& path, LoadError* error) {
  g_read_errors.clear();
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    std::fclose(f);
  } else {
    error->message = "cannot open " + path;
    return false;
  }
  SoInput in;
  if (!in.openFile(path.c_str())) {
    error->message = g_read_errors.empty() ? "cannot open " + path : g_read_errors.front();
    return false;
  }
  if (in.isFileVRML2()) {
    version_ = "2.0";
  } else if (in.isFileVRML1()) {
    version_ = "1.0";
  } else {
    error->message =
        "line 1: not a VRML file: the first line must be \"#VRML V2.0 utf8\" (VRML97) or "
        "\"#VRML V1.0 ascii\"";
    error->line = 1;
    return false;
  }

  // Read node by node rather than with SoDB::readAll, which returns a lone top-level
  // Separator in place of its wrapper and so hides what the file's top level was.
  file_ = new SoSeparator;
  file_->ref();
  std::vector<SoNode*> top;
  for (;;) {
    SoBase* base = nullptr;
    if (!SoDB::read(&in, base)) {
      std::string all;
      for (const std::string& e : g_read_errors) all += (all.empty() ? "" : "\n") + e;
      error->message = all.empty() ? "cannot read " + path : all;
      error->line = line_of(error->message);
      file_->unref();
      file_ = nullptr;
      return false;
    }
    if (!base) break;  // end of file
    if (base->isOfType(SoNode::getClassTypeId())) {
      file_->addChild(static_cast<SoNode*>(base));
      top.push_back(static_cast<SoNode*>(base));
    }
  }
  for (const std::string& e : g_read_errors)
    if (g_warnings.size() < kMaxMessages) g_warnings.push_back(e);
  summary_ = summarize(top);

  root_ = new SoSeparator;
  root_->ref();
  camera_ = new SoPerspectiveCamera;
  headlight_ = new SoDirectionalLight;
  root_->addChild(camera_);
  root_->addChild(headlight_);
  find_bindables();
  root_->addChild(file_);
  file_->unref();  // root_ holds it now
  headlight_->on = headlight_on_;

  action_ = new SoGLRenderAction(SbViewportRegion(1, 1));
  action_->setCacheContext(SoGLCacheContextElement::getUniqueCacheContext());
  action_->setTransparencyType(SoGLRenderAction::SORTED_OBJECT_BLEND);
  return true;
}

// VRML binds the first Viewpoint, NavigationInfo and Background in the file.
void Scene::find_bindables() {
  SoSearchAction search;
  search.setInterest(SoSearchAction::FIRST);
  search.setSearchingAll(TRUE);

  search.setType(SoVRMLViewpoint::getClassTypeId());
  search.apply(file_);
  if (SoPath* path = search.getPath()) {
    path->ref();
    auto* vp = static_cast<SoVRMLViewpoint*>(path->getTail());
    // The Viewpoint sits in its parents' coordinate system.
    SoGetMatrixAction matrix(SbViewportRegion(1, 1));
    matrix.apply(path);
    SbVec3f translation, scale;
    SbRotation rotation, scale_orientation;
    matrix.getMatrix().getTransform(translation, rotation, scale, scale_orientation);
    matrix.getMatrix().multVecMatrix(vp->position.getValue(), viewpoint_position_);
    viewpoint_orientation_ = vp->orientation.getValue() * rotation;
    viewpoint_fov_ = vp->fieldOfView.getValue();
    viewpoint_description_ = vp->description.getValue().getString();
    has_viewpoint_ = true;
    path->unref();
  }
  search.reset();

  search.setType(SoVRMLNavigationInfo::getClassTypeId());
  search.apply(file_);
  if (SoPath* path = search.getPath()) {
    auto* nav = static_cast<SoVRMLNavigationInfo*>(path->getTail());
    headlight_on_ = nav->headlight.getValue();
    if (nav->avatarSize.getNum() > 0 && nav->avatarSize[0] > 0)
      near_limit_ = nav->avatarSize[0] / 2;
    visibility_limit_ = std::max(0.0f, nav->visibilityLimit.getValue());
  }
  search.reset();

  // Coin draws a Background behind everything wherever it sits (through the depth buffer
  // state), but it draws every one, so the last would win; a browser shows only the first.
  search.setType(SoVRMLBackground::getClassTypeId());
  search.setInterest(SoSearchAction::ALL);
  search.apply(file_);
  const SoPathList& found = search.getPaths();
  if (found.getLength() > 0) background_ = static_cast<SoVRMLBackground*>(found[0]->getTail());
  std::vector<std::pair<SoGroup*, SoNode*>> unbound;
  for (int i = 1; i < found.getLength(); ++i) {
    SoNode* parent = found[i]->getNodeFromTail(1);
    if (found[i]->getTail() != background_ && parent->isOfType(SoGroup::getClassTypeId()))
      unbound.emplace_back(static_cast<SoGroup*>(parent), found[i]->getTail());
  }
  for (auto& [parent, bg] : unbound) parent->removeChild(bg);
}

void Scene::place_camera(int width, int height) {
  if (has_viewpoint_) {
    camera_->position = viewpoint_position_;
    camera_->orientation = viewpoint_orientation_;
    // VRML's fieldOfView spans the smaller window side; Coin's ADJUST_CAMERA mapping applies
    // heightAngle to the smaller side too.
    camera_->heightAngle = viewpoint_fov_;
  } else {
    // No Viewpoint: look down -z as VRML's default viewpoint does, from wherever frames it all.
    SbViewportRegion region(width, height);
    SoGetBoundingBoxAction bbox(region);
    bbox.apply(file_);
    if (bbox.getBoundingBox().isEmpty()) {
      camera_->position = SbVec3f(0, 0, 10);
    } else {
      camera_->viewAll(file_, region);
    }
  }
  SbVec3f dir;
  camera_->orientation.getValue().multVec(SbVec3f(0, 0, -1), dir);
  headlight_->direction = dir;  // a headlight shines where the camera looks
  camera_placed_ = true;
}

// Near and far planes that hold the whole scene as it is now (interpolators move things).
void Scene::fit_clipping_planes() {
  SoGetBoundingBoxAction bbox(SbViewportRegion(1, 1));
  bbox.apply(file_);
  float near_d = near_limit_, far_d = 100;
  const SbBox3f& box = bbox.getBoundingBox();
  if (!box.isEmpty()) {
    SbVec3f dir;
    camera_->orientation.getValue().multVec(SbVec3f(0, 0, -1), dir);
    const SbVec3f eye = camera_->position.getValue();
    SbVec3f lo = box.getMin(), hi = box.getMax();
    float nearest = 1e30f, farthest = -1e30f;
    for (int i = 0; i < 8; ++i) {
      SbVec3f corner((i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]);
      float d = (corner - eye).dot(dir);
      nearest = std::min(nearest, d);
      farthest = std::max(farthest, d);
    }
    far_d = std::max(farthest * 1.01f, near_limit_ * 2);
    // The avatar's near plane, unless everything is far enough for a better depth resolution.
    near_d = std::max(near_limit_, std::min(nearest * 0.99f, far_d / 1000));
  }
  if (visibility_limit_ > 0) far_d = std::min(far_d, visibility_limit_);
  if (far_d <= near_d) far_d = near_d * 2;
  camera_->nearDistance = near_d;
  camera_->farDistance = far_d;
}

void Scene::set_time_ms(double virtual_ms) {
  static_cast<SoSFTime*>(SoDB::getGlobalField("realTime"))->setValue(SbTime(virtual_ms / 1000));
  // Routes are field connections; sensors hanging off them run from the delay queue.
  SoDB::getSensorManager()->processDelayQueue(FALSE);
}

void Scene::render(int width, int height) {
  if (!camera_placed_) place_camera(width, height);
  fit_clipping_planes();
  glViewport(0, 0, width, height);
  glClearColor(0, 0, 0, 1);  // VRML's default background is black
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // Coin assumes GL's depth test is on (its depth-buffer element starts "enabled" and only
  // writes changes); GL starts with it off, and then later shapes paint over nearer ones.
  glEnable(GL_DEPTH_TEST);
  action_->setViewportRegion(SbViewportRegion(width, height));
  action_->apply(root_);
}

json Scene::state() const {
  json camera = {
      {"source", has_viewpoint_ ? "Viewpoint" : "view_all"},
      {"position", vec(camera_->position.getValue())},
      {"field_of_view", camera_->heightAngle.getValue()},
  };
  SbVec3f axis;
  float angle;
  camera_->orientation.getValue().getValue(axis, angle);
  camera["orientation"] = {axis[0], axis[1], axis[2], angle};
  if (has_viewpoint_) camera["description"] = viewpoint_description_;
  json bg = nullptr;
  if (background_) {
    json sky = json::array();
    for (int i = 0; i < background_->skyColor.getNum(); ++i) {
      const SbColor& c = background_->skyColor[i];
      sky.push_back({c[0], c[1], c[2]});
    }
    bg = {{"sky_color", sky}};
  }
  return {{"vrml_version", version_},
          {"camera", camera},
          {"headlight", headlight_on_},
          {"background", bg}};
}

}  // namespace glgrade::vrml
