// A VRML scene as a browser would show it: the file's own first Viewpoint (or a camera that
// frames everything), a headlight unless NavigationInfo turns it off, the first Background
// behind everything, all drawn by Coin3D into the current GL context on a virtual clock.
#pragma once

#include <Inventor/SbRotation.h>
#include <Inventor/SbVec3f.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

class SoGLRenderAction;
class SoNode;
class SoSeparator;
class SoPerspectiveCamera;
class SoDirectionalLight;
class SoVRMLBackground;

namespace glgrade::vrml {

// Why a file cannot be shown: the student's fault. `line` is 0 when Coin named none.
struct LoadError {
  std::string message;
  int line = 0;
};

class Scene {
 public:
  // Once per process, before any Scene: starts Coin with its real-time clock off (realTime
  // then only moves with set_time_ms) and routes Coin's messages to warnings().
  static void init_coin();

  Scene() = default;
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
  ~Scene();

  // Reads a VRML97 or VRML 1.0 file. Returns false and fills *error if Coin cannot read it or
  // it lacks the "#VRML V2.0 utf8" / "#VRML V1.0 ascii" first line a browser insists on.
  bool load(const std::string& path, LoadError* error);

  // VRML time in seconds is virtual_ms / 1000: TimeSensors and the interpolators they drive
  // see the script's clock, never the machine's.
  void set_time_ms(double virtual_ms);

  // Draws into the current GL context, whose framebuffer is width x height.
  void render(int width, int height);

  // The trace a grader reads: node counts, DEF/USE, IndexedFaceSet shapes (summary.h).
  const nlohmann::json& summary() const { return summary_; }
  // What the browser did with the file: VRML version, the camera used, headlight, background.
  nlohmann::json state() const;

  // Coin's remarks (non-fatal read errors, warnings) since the last call.
  static std::vector<std::string> take_warnings();

 private:
  void find_bindables();
  void place_camera(int width, int height);
  void fit_clipping_planes();

  SoSeparator* root_ = nullptr;  // camera, headlight, file
  SoSeparator* file_ = nullptr;  // the file's top-level nodes
  SoPerspectiveCamera* camera_ = nullptr;
  SoDirectionalLight* headlight_ = nullptr;
  SoVRMLBackground* background_ = nullptr;  // the bound one: first in the file
  bool has_viewpoint_ = false;              // the file has a Viewpoint: it is bound
  SbVec3f viewpoint_position_;              // in world coordinates
  SbRotation viewpoint_orientation_;
  float viewpoint_fov_ = 0.785398f;
  SoGLRenderAction* action_ = nullptr;
  bool camera_placed_ = false;
  bool headlight_on_ = true;
  float near_limit_ = 0.125f;   // NavigationInfo avatarSize[0] / 2, as browsers clip
  float visibility_limit_ = 0;  // NavigationInfo visibilityLimit; 0 = none
  std::string version_;
  std::string viewpoint_description_;
  nlohmann::json summary_;
};

}  // namespace glgrade::vrml
