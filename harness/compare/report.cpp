#include "harness/compare/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glgrade::compare {
namespace {

using json = nlohmann::ordered_json;

std::string number(double v, int decimals, Language lang) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (lang == Language::kRomanian) {  // Romanian writes a decimal comma
    for (char& c : s) c = c == '.' ? ',' : c;
  }
  return s;
}

std::string shift_text(int dx, int dy, Language lang) {
  const bool en = lang == Language::kEnglish;
  std::string parts;
  auto add = [&](int n, const char* en_dir, const char* ro_dir) {
    if (n == 0) return;
    if (!parts.empty()) parts += en ? " and " : " și ";
    parts += en ? std::to_string(std::abs(n)) + " px " + en_dir
                : "cu " + std::to_string(std::abs(n)) + " px " + ro_dir;
  };
  add(dx, dx > 0 ? "right" : "left", dx > 0 ? "la dreapta" : "la stânga");
  add(dy, dy > 0 ? "down" : "up", dy > 0 ? "în jos" : "în sus");
  return (en ? "drawing shifted " : "desenul este deplasat ") + parts;
}

}  // namespace

std::string describe(const Finding& f, Language lang) {
  const bool en = lang == Language::kEnglish;
  const std::string px = std::to_string(f.pixels);
  switch (f.kind) {
    case FindingKind::kShifted:
      return shift_text(f.dx, f.dy, lang);
    case FindingKind::kMirrored:
      if (f.axis == 'h')
        return en ? "drawing mirrored left-right" : "desenul este oglindit stânga-dreapta";
      return en ? "drawing mirrored top-bottom" : "desenul este oglindit sus-jos";
    case FindingKind::kScaled:
      if (std::abs(f.scale_x - f.scale_y) < 0.03) {
        const std::string k = number((f.scale_x + f.scale_y) / 2, 2, lang);
        return en ? "drawing scaled by " + k + "x" : "desenul este scalat de " + k + " ori";
      }
      return en ? "drawing scaled " + number(f.scale_x, 2, lang) + "x horizontally and " +
                      number(f.scale_y, 2, lang) + "x vertically"
                : "desenul este scalat de " + number(f.scale_x, 2, lang) +
                      " ori pe orizontală și de " + number(f.scale_y, 2, lang) +
                      " ori pe verticală";
    case FindingKind::kMissingObject:
      return en ? "missing object: " + px + " reference pixels not drawn"
                : "obiect lipsă: " + px + " pixeli din referință nu sunt desenați";
    case FindingKind::kExtraObject:
      return en ? "extra object: " + px + " pixels drawn over the background"
                : "obiect în plus: " + px + " pixeli desenați peste fundal";
    case FindingKind::kWrongColour:
      return en ? "wrong colour: " + px + " pixels, mean CIEDE2000 difference " +
                      number(f.delta_e, 1, lang)
                : "culoare greșită: " + px + " pixeli, diferență medie CIEDE2000 " +
                      number(f.delta_e, 1, lang);
    case FindingKind::kShading:
      return en ? "colours or shading differ slightly: " + px + " pixels, mean CIEDE2000 " +
                      number(f.delta_e, 1, lang)
                : "culorile sau umbrirea diferă ușor: " + px + " pixeli, CIEDE2000 mediu " +
                      number(f.delta_e, 1, lang);
    case FindingKind::kDifferent:
      return en ? px + " pixels differ from the reference" : px + " pixeli diferă de referință";
  }
  return {};
}

std::string summary(const Result& r, Language lang) {
  const bool en = lang == Language::kEnglish;
  std::string s;
  switch (r.status) {
    case Status::kIdentical:
      s = en ? "identical to the reference" : "identic cu referința";
      break;
    case Status::kSizeMismatch: {
      auto size = [](cv::Size z) {
        return std::to_string(z.width) + "x" + std::to_string(z.height);
      };
      return en ? "image is " + size(r.sub_size) + " but the reference is " + size(r.ref_size)
                : "imaginea are " + size(r.sub_size) + " dar referința are " + size(r.ref_size);
    }
    case Status::kMatch:
      s = en ? "matches the reference" : "corespunde referinței";
      break;
    case Status::kMismatch: {
      // Say which gates failed: with a colour-blind threshold only the IoU gate can fail, and
      // "0.00% of pixels differ" alone would read as a match.
      auto failed = [&r](const char* gate) {
        return std::find(r.failed_gates.begin(), r.failed_gates.end(), gate) !=
               r.failed_gates.end();
      };
      std::vector<std::string> why;
      if (failed("mismatch_ratio") || r.failed_gates.empty())
        why.push_back(en ? number(100 * r.mismatch_ratio, 2, lang) + "% of pixels differ"
                         : number(100 * r.mismatch_ratio, 2, lang) + "% din pixeli diferă");
      if (failed("iou"))
        why.push_back(en ? "the drawn areas overlap only " + number(100 * r.iou, 1, lang) + "%"
                         : "zonele desenate se suprapun doar " + number(100 * r.iou, 1, lang) +
                               "%");
      if (failed("ssim"))
        why.push_back(en ? "structural similarity (SSIM) only " + number(r.ssim, 3, lang)
                         : "similaritatea structurală (SSIM) doar " + number(r.ssim, 3, lang));
      if (failed("flip_mean"))
        why.push_back(en ? "visible difference (FLIP) " + number(r.flip_mean, 3, lang)
                         : "diferența vizibilă (FLIP) " + number(r.flip_mean, 3, lang));
      std::string joined;
      for (const std::string& w : why) joined += (joined.empty() ? "" : "; ") + w;
      s = (en ? "does not match the reference (" : "nu corespunde referinței (") + joined + ")";
      break;
    }
  }
  for (const Finding& f : r.findings) s += "; " + describe(f, lang);
  return s;
}

json to_json(const Result& r, const std::map<std::string, std::string>& evidence) {
  json j;
  j["status"] = to_string(r.status);
  j["reference_size"] = {r.ref_size.width, r.ref_size.height};
  j["submitted_size"] = {r.sub_size.width, r.sub_size.height};
  const bool sized = r.status != Status::kSizeMismatch;
  auto figure = [&](double v) { return sized && std::isfinite(v) ? json(v) : json(nullptr); };
  j["offset"] = sized ? json(r.offset) : json(nullptr);
  j["offset_forgiven"] = r.offset_forgiven;
  j["compared_pixels"] = r.compared_pixels;
  j["changed_pixels"] = r.changed_pixels;
  j["mismatch_pixels"] = r.mismatch_pixels;
  j["mismatch_ratio"] = figure(r.mismatch_ratio);
  j["missing_pixels"] = r.missing_pixels;
  j["extra_pixels"] = r.extra_pixels;
  j["colour_pixels"] = r.colour_pixels;
  j["aligned_mismatch_pixels"] = r.aligned_mismatch_pixels;
  j["aligned_mismatch_ratio"] = figure(r.aligned_mismatch_ratio);
  j["ssim"] = figure(r.ssim);
  j["ssim_channels"] = sized ? json(r.ssim_channels) : json(nullptr);
  j["flip_mean"] = figure(r.flip_mean);
  j["flip"] = {{"mean", figure(r.flip_mean)},
               {"weighted_q1", figure(r.flip_q1)},
               {"weighted_median", figure(r.flip_median)},
               {"weighted_q3", figure(r.flip_q3)},
               {"max", figure(r.flip_max)}};
  j["iou"] = figure(r.iou);
  j["aligned_iou"] = figure(r.aligned_iou);
  j["background"] = r.background;
  j["foreground_pixels"] = {{"reference", r.foreground_ref}, {"submitted", r.foreground_sub}};
  j["delta_e"] = {{"mean", figure(r.delta_e_mean)},
                  {"max", figure(r.delta_e_max)},
                  {"mismatch_mean", figure(r.delta_e_mismatch_mean)},
                  {"pixels", r.common_foreground}};
  auto rect = [](const cv::Rect& b) { return json{b.x, b.y, b.width, b.height}; };
  j["shape"] = {
      {"bbox_reference", rect(r.shape.bbox_ref)},    {"bbox_submitted", rect(r.shape.bbox_sub)},
      {"scale", {r.shape.scale_x, r.shape.scale_y}}, {"iou_normalized", r.shape.iou_normalized},
      {"iou_mirror_h", r.shape.iou_mirror_h},        {"iou_mirror_v", r.shape.iou_mirror_v}};
  j["failed_gates"] = r.failed_gates;
  j["findings"] = json::array();
  for (const Finding& f : r.findings) {
    json jf{{"kind", to_string(f.kind)}, {"pixels", f.pixels}};
    if (f.kind == FindingKind::kShifted) jf["offset"] = {f.dx, f.dy};
    if (f.kind == FindingKind::kMirrored) jf["axis"] = f.axis == 'h' ? "horizontal" : "vertical";
    if (f.kind == FindingKind::kScaled) jf["scale"] = {f.scale_x, f.scale_y};
    if (f.kind == FindingKind::kWrongColour || f.kind == FindingKind::kShading) {
      jf["delta_e"] = f.delta_e;
    }
    jf["en"] = describe(f, Language::kEnglish);
    jf["ro"] = describe(f, Language::kRomanian);
    j["findings"].push_back(jf);
  }
  j["summary"] = {{"en", summary(r, Language::kEnglish)}, {"ro", summary(r, Language::kRomanian)}};
  if (!evidence.empty()) j["evidence"] = evidence;
  return j;
}

}  // namespace glgrade::compare
