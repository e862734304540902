#include "harness/compare/settings.h"

#include <nlohmann/json.hpp>

namespace glgrade::compare {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& key, const std::string& why) {
  throw SettingsError("settings: key '" + key + "': " + why);
}

int get_int(const json& v, const std::string& key, int lo, int hi) {
  if (!v.is_number_integer() && !v.is_number_unsigned()) fail(key, "expected an integer");
  const auto n = v.get<long long>();
  if (n < lo || n > hi) {
    fail(key, std::to_string(n) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
                  "]");
  }
  return static_cast<int>(n);
}

double get_number(const json& v, const std::string& key, double lo, double hi) {
  if (!v.is_number()) fail(key, "expected a number");
  const double d = v.get<double>();
  if (!(d >= lo && d <= hi)) {  // also rejects NaN
    fail(key, v.dump() + " is outside [" + json(lo).dump() + ", " + json(hi).dump() + "]");
  }
  return d;
}

std::optional<double> get_optional(const json& v, const std::string& key, double lo, double hi) {
  if (v.is_null()) return std::nullopt;
  return get_number(v, key, lo, hi);
}

Region get_region(const json& v, const std::string& key) {
  Region r;
  if (v.is_array() && v.size() == 4) {
    r = {get_int(v[0], key, -100000, 100000), get_int(v[1], key, -100000, 100000),
         get_int(v[2], key, 0, 100000), get_int(v[3], key, 0, 100000)};
  } else if (v.is_object()) {
    for (const auto& [k, val] : v.items()) {
      if (k != "x" && k != "y" && k != "w" && k != "h") fail(key, "unknown field '" + k + "'");
    }
    for (const char* f : {"x", "y", "w", "h"}) {
      if (!v.contains(f)) fail(key, std::string("missing field '") + f + "'");
    }
    r = {get_int(v["x"], key, -100000, 100000), get_int(v["y"], key, -100000, 100000),
         get_int(v["w"], key, 0, 100000), get_int(v["h"], key, 0, 100000)};
  } else {
    fail(key, "expected [x, y, w, h] or {\"x\", \"y\", \"w\", \"h\"}");
  }
  return r;
}

}  // namespace

void from_json(const json& j, Settings& s) {
  if (!j.is_object()) throw SettingsError("settings: expected a JSON object");
  s = Settings{};
  for (const auto& [key, v] : j.items()) {
    if (key == "threshold") {
      if (v.is_array()) {
        if (v.size() != 4 && v.size() != 3) fail(key, "expected 3 or 4 channel values");
        for (size_t c = 0; c < v.size(); ++c) s.threshold[c] = get_int(v[c], key, 0, 255);
      } else {
        s.threshold.fill(get_int(v, key, 0, 255));
      }
    } else if (key == "search_radius") {
      s.search_radius = get_int(v, key, 0, 16);
    } else if (key == "compare_alpha") {
      if (!v.is_boolean()) fail(key, "expected true or false");
      s.compare_alpha = v.get<bool>();
    } else if (key == "max_mismatch_ratio") {
      s.max_mismatch_ratio = get_number(v, key, 0.0, 1.0);
    } else if (key == "min_ssim") {
      s.min_ssim = get_optional(v, key, -1.0, 1.0);
    } else if (key == "max_flip_mean") {
      s.max_flip_mean = get_optional(v, key, 0.0, 1.0);
    } else if (key == "min_iou") {
      s.min_iou = get_optional(v, key, 0.0, 1.0);
    } else if (key == "ppd") {
      s.ppd = get_number(v, key, 1.0, 1000.0);
    } else if (key == "background") {
      if (v.is_string() && v.get<std::string>() == "auto") {
        s.background.reset();
      } else if (v.is_array() && v.size() == 3) {
        s.background = std::array<int, 3>{get_int(v[0], key, 0, 255), get_int(v[1], key, 0, 255),
                                          get_int(v[2], key, 0, 255)};
      } else {
        fail(key, "expected \"auto\" or [r, g, b] in 0..255");
      }
    } else if (key == "foreground_threshold") {
      s.foreground_threshold = get_int(v, key, 0, 254);
    } else if (key == "max_offset") {
      s.max_offset = get_int(v, key, 0, 256);
    } else if (key == "offset_tolerance") {
      s.offset_tolerance = get_int(v, key, 0, 256);
    } else if (key == "wrong_colour_delta_e") {
      s.wrong_colour_delta_e = get_number(v, key, 0.0, 200.0);
    } else if (key == "finding_min_pixels") {
      s.finding_min_pixels = get_int(v, key, 1, 1 << 30);
    } else if (key == "ignore") {
      if (!v.is_array()) fail(key, "expected a list of regions");
      for (const auto& r : v) s.ignore.push_back(get_region(r, key));
    } else if (key == "mask") {
      if (!v.is_string()) fail(key, "expected a file path");
      s.mask = v.get<std::string>();
    } else if (key == "evidence") {
      if (!v.is_boolean()) fail(key, "expected true or false");
      s.evidence = v.get<bool>();
    } else {
      throw SettingsError("settings: unknown key '" + key + "'");
    }
  }
  if (s.offset_tolerance > s.max_offset) {
    fail("offset_tolerance", "must not exceed max_offset (" + std::to_string(s.max_offset) + ")");
  }
}

Settings parse_settings(const std::string& json_text) {
  json j;
  try {
    j = json::parse(json_text);
  } catch (const json::parse_error& e) {
    throw SettingsError(std::string("settings: not valid JSON: ") + e.what());
  }
  Settings s;
  from_json(j, s);
  return s;
}

json to_json(const Settings& s) {
  json j;
  j["threshold"] = s.threshold;
  j["search_radius"] = s.search_radius;
  j["compare_alpha"] = s.compare_alpha;
  j["max_mismatch_ratio"] = s.max_mismatch_ratio;
  j["min_ssim"] = s.min_ssim ? json(*s.min_ssim) : json(nullptr);
  j["max_flip_mean"] = s.max_flip_mean ? json(*s.max_flip_mean) : json(nullptr);
  j["min_iou"] = s.min_iou ? json(*s.min_iou) : json(nullptr);
  j["ppd"] = s.ppd;
  j["background"] = s.background ? json(*s.background) : json("auto");
  j["foreground_threshold"] = s.foreground_threshold;
  j["max_offset"] = s.max_offset;
  j["offset_tolerance"] = s.offset_tolerance;
  j["wrong_colour_delta_e"] = s.wrong_colour_delta_e;
  j["finding_min_pixels"] = s.finding_min_pixels;
  j["ignore"] = json::array();
  for (const auto& r : s.ignore) j["ignore"].push_back({r.x, r.y, r.w, r.h});
  j["mask"] = s.mask;
  j["evidence"] = s.evidence;
  return j;
}

}  // namespace glgrade::compare
