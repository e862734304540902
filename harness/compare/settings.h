// Comparison settings: data from the rubric, parsed once, passed by const&. docs/compare.md
// lists every key with unit, default and typical range.
#pragma once

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace glgrade::compare {

struct SettingsError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct Region {  // pixels, origin top-left, x to the right, y down
  int x = 0, y = 0, w = 0, h = 0;
};

struct Settings {
  // Per-channel tolerance (R,G,B,A) in 8-bit levels for two pixels to count as "close".
  std::array<int, 4> threshold{12, 12, 12, 12};
  // A pixel passes if a close pixel exists within +-search_radius px in the other image.
  int search_radius = 1;
  bool compare_alpha = false;
  // Status gates. Optional gates are only checked when present.
  double max_mismatch_ratio = 0.001;
  std::optional<double> min_ssim;
  std::optional<double> max_flip_mean;
  std::optional<double> min_iou;
  // FLIP observer: pixels per degree of visual angle.
  double ppd = 67.0;
  // Background colour (RGB); nullopt = most frequent colour on the reference's border.
  std::optional<std::array<int, 3>> background;
  // A pixel is foreground when some channel differs from the background by more than this.
  int foreground_threshold = 24;
  // Largest whole-drawing shift searched for, px, per axis.
  int max_offset = 32;
  // A whole-drawing shift up to this many px (per axis) is forgiven: gates use aligned figures.
  int offset_tolerance = 0;
  // Mean CIEDE2000 over colour-mismatched pixels above which a finding says "wrong colour".
  double wrong_colour_delta_e = 5.0;
  // Smallest pixel count for a finding (missing/extra/colour) to be reported.
  int finding_min_pixels = 25;
  std::vector<Region> ignore;
  // Optional care-mask image path (zero = ignored); resolved and loaded by the caller.
  std::string mask;
  // Whether compare() renders evidence images (diff, FLIP heatmap, side-by-side).
  bool evidence = true;
};

// Strict parse: unknown keys and out-of-range values throw SettingsError naming the key.
void from_json(const nlohmann::json& j, Settings& s);
Settings parse_settings(const std::string& json_text);
nlohmann::json to_json(const Settings& s);

}  // namespace glgrade::compare
