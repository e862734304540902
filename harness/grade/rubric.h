// A rubric: one assignment (one lab application) as data, parsed once from rubrics/<lab>/<app>.json
// into these structs and passed by const& to everything after. The format, with an annotated
// example, is docs/rubrics.md; every mistake in a file is reported with the file and the key
// path (`lab07/app3.json: criteria[2].capture: no scenario captures "rotated"`).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "harness/compare/settings.h"
#include "harness/grade/json_reader.h"
#include "harness/grade/text.h"
#include "script/script.h"

namespace glgrade::grade {

struct Scenario {
  std::string id;
  script::Script script;
  std::vector<std::string> captures;  // in the order the script takes them
};

// ---- trace: what the program called and the GL state it left ----------------------------------
struct Condition {
  enum class Kind {
    called,       // names: functions; count summed over the names, in [min, max]
    begin_mode,   // names: glBegin modes (GL_QUADS...), count summed, in [min, max]
    cleared,      // names: glClear bits (GL_DEPTH_BUFFER_BIT...), calls with all of them
    enabled,      // names: capabilities enabled at `at` (all of them)
    disabled,     // names: capabilities not enabled at `at`
    state,        // path into the state snapshot at `at` ("depth.func"), one of `values`
    window,       // key of run.json window.display_mode ("depth", "double"), one of `values`
    no_gl_error,  // the GL error flag at `at` is GL_NO_ERROR
    nodes,        // VRML: names: node types; count in the scene summed, in [min, max]
    face_set,     // VRML: some IndexedFaceSet has `faces` faces (of `face_sizes`, in any order,
                  // `outward_faces` / `inward_faces` of them turned that way)
    quadric,      // names: GLU quadric calls of the given shape (slices, radii), count in [min, max]
    any_of,
    all_of,
    none_of,
  };
  Kind kind = Kind::called;
  std::vector<std::string> names;
  int min = 1;
  std::optional<int> max;
  std::string path;                     // state / window
  std::vector<nlohmann::json> values;   // state / window: accepted values
  double tolerance = 0;                 // state: numbers (and arrays of numbers) within this
  std::vector<Condition> children;      // any_of / all_of / none_of
  std::optional<int> faces;             // face_set
  std::vector<int> face_sizes;          // face_set, sorted
  std::optional<int> outward_faces;     // face_set
  std::optional<int> inward_faces;      // face_set
  int min_slices = 0, max_slices = 1 << 30;  // quadric
  std::string radii;                    // quadric, gluCylinder: "", equal, one_zero, different
  std::string inner;                    // quadric, gluDisk/gluPartialDisk: "", zero, positive
  std::string at;                       // capture whose trace/state is read ("" = end of the run)
  std::string where;                    // key path in the rubric, for messages
};

struct TraceSpec {
  std::string at;  // default capture for the conditions ("" = end of the run)
  std::vector<Condition> require, forbid;
  bool partial = false;  // points in proportion to the conditions that hold
};

// ---- behaviour: relations between the submission's own captures -------------------------------
struct BehaviourSpec {
  enum class Kind {
    moved,       // the drawing's centre moved from a to b in `direction` by [min_px, max_px]
    still,       // the drawing's centre moved at most max_px from a to b
    differs,     // a and b differ in at least min_fraction of their drawn pixels (and min_px)
    same,        // a and b match (the image comparison with `settings`)
    colours,     // capture a shows [min, max] distinct hues (plus grey, if drawn) of min_px each
    covers,      // the drawing covers [min_fraction, max_fraction] of `region` of capture a
    aspect,      // the drawing's bounding box of capture a has width/height in [min, max]
    colour_at,   // the pixel at `point` of capture a is `rgb` within `tolerance`
    components,  // capture a shows [min, max] separate drawn parts of min_px each
    shaded,      // the drawing of capture a has at least min levels of brightness (lit, not flat)
    area_ratio,  // drawn area of b / drawn area of a in [min, max]
    fills,       // the drawing covers [min_fraction, max_fraction] of its own bounding box
  };
  Kind kind = Kind::moved;
  std::string a, b;  // captures (from, to)
  std::string direction = "any";  // moved: up, down, left, right, any
  double min_px = 1, max_px = 1e9, max_off_axis_px = -1;  // -1: max(4, half the move)
  double min_fraction = 0, max_fraction = 1;
  double min = 0, max = 1e9;
  std::array<double, 4> region{0, 0, 1, 1};  // fractions of the frame: x0, y0, x1, y1 (y down)
  std::array<double, 2> point{0.5, 0.5};     // fractions of the frame (y down)
  std::array<int, 3> rgb{0, 0, 0};
  int tolerance = 6;
  double min_saturation = 0.25;      // colours: below this a pixel is grey
  compare::Settings settings;        // same; and the background/foreground rules of all kinds
};

// ---- image: a capture against the reference's capture of the same scenario --------------------
struct CreditCurve {
  std::string metric;  // mismatch_ratio, aligned_mismatch_ratio, ssim, flip_mean, iou
  std::vector<std::pair<double, double>> points;  // (metric value, fraction of the points)
  double at(double value) const;                  // piecewise linear, flat beyond the ends
};

struct ImageSpec {
  std::string capture;
  compare::Settings settings;
  std::string mask_path;  // care mask, resolved against the rubric's folder ("" = none)
  std::optional<CreditCurve> partial;
};

struct RunsSpec {};

struct Criterion {
  std::string id;
  Text title;
  Text feedback;  // what to do when the criterion is lost (figures are added by the check)
  double points = 0;
  std::vector<std::string> pitfalls;  // the manual's remarks (pitfalls.h) to recall when lost
  std::variant<RunsSpec, ImageSpec, TraceSpec, BehaviourSpec> spec;
  std::string where;  // "criteria[2]"
  const char* kind() const;  // "runs", "image", "trace", "behaviour"
};

// A program written to test the rubric: a correct one must get full marks; a buggy one must lose
// exactly the criteria in `loses` (and keep the others).
struct Variant {
  std::vector<std::string> files;  // resolved paths
  std::vector<std::string> loses;  // empty: full marks expected
  std::string note;                // what it does differently
  std::string where;
};

struct Rubric {
  std::string id;         // "lab02/app1", "lab02/app3-pixels"
  std::string file;       // as named in messages ("lab02/app1.json")
  std::string path;       // the file on disk
  std::string dir;        // its folder: relative paths in the rubric resolve against it
  std::string version;    // sha256 of the rubric file and every file it names
  int lab = 0;
  Text title, statement;
  std::string kind = "glaux";  // glaux (C/C++ sources) or vrml (one .wrl scene)
  std::vector<std::string> expected_files;  // what the manual calls the files ("patrat.c")
  int max_files = 20;
  std::vector<std::string> assets;     // resolved paths: given to every run of the assignment
  std::vector<std::string> reference;  // resolved paths of the reference solution's files
  std::vector<Scenario> scenarios;
  std::vector<Criterion> criteria;
  double points = 0;
  std::string policy = "best";  // which submission counts: best or last
  std::vector<Variant> variants;

  // Scenario index of a capture name; -1 if none takes it.
  int scenario_of(const std::string& capture) const;
};

// Parses and validates one rubric file. `file_label` is how messages name it (relative to the
// rubrics folder). Throws RubricError.
Rubric load_rubric(const std::string& path, const std::string& file_label);

// Every rubric under `root` (rubrics/labNN/*.json, golden files excluded), sorted by id. Throws
// RubricError at the first bad one.
std::vector<Rubric> load_all(const std::string& root);

// The rubric of `id` under `root`; std::nullopt when there is no such assignment.
std::optional<Rubric> find_rubric(const std::string& root, const std::string& id);

// Where the course's rubrics are: $GLGRADE_RUBRICS, else the source tree's rubrics/.
std::string default_rubrics_dir();

}  // namespace glgrade::grade
