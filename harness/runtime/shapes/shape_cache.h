// The aux shapes' display-list cache: the original compiles each shape into a list the first
// time it is drawn with given parameters and replays that list afterwards.
#pragma once

#include <GL/gl.h>
#include <GL/glu.h>

#include <array>
#include <functional>

namespace glgrade::shapes {

// One entry per original model id. Solid cylinder and cone have none of their own: the
// original looks them up under the wire ids, and programs depend on what that draws.
enum class Model {
  kSphereWire,
  kSphereSolid,
  kCubeWire,
  kCubeSolid,
  kBoxWire,
  kBoxSolid,
  kTorusWire,
  kTorusSolid,
  kCylinderWire,
  kIcosahedronWire,
  kIcosahedronSolid,
  kOctahedronWire,
  kOctahedronSolid,
  kTetrahedronWire,
  kTetrahedronSolid,
  kDodecahedronWire,
  kDodecahedronSolid,
  kConeWire,
};

using Params = std::array<double, 3>;

// Replays the list cached for (model, params), or compiles `draw` into a new list (a name from
// glGenLists, so it never collides with the program's own lists) with GL_COMPILE_AND_EXECUTE.
void DrawCached(Model model, const Params& params, const std::function<void()>& draw);

// True while the program is compiling its own display list: a nested glNewList would be an
// error, so shapes then emit their geometry straight into the program's list.
bool CompilingProgramList();

// The GLU quadric all quadric shapes share, created on first use.
GLUquadric* SharedQuadric();

void ResetCache();

}  // namespace glgrade::shapes
