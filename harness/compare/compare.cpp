#include "harness/compare/compare.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "harness/compare/colour.h"
#include "harness/compare/deviation.h"
#include "harness/compare/evidence.h"
#include "harness/compare/flip.h"
#include "harness/compare/image.h"
#include "harness/compare/ssim.h"

namespace glgrade::compare {

const char* to_string(Status s) {
  switch (s) {
    case Status::kIdentical:
      return "identical";
    case Status::kSizeMismatch:
      return "size_mismatch";
    case Status::kMatch:
      return "match";
    case Status::kMismatch:
      return "mismatch";
  }
  return "?";
}

const char* to_string(FindingKind k) {
  switch (k) {
    case FindingKind::kShifted:
      return "shifted";
    case FindingKind::kMirrored:
      return "mirrored";
    case FindingKind::kScaled:
      return "scaled";
    case FindingKind::kMissingObject:
      return "missing_object";
    case FindingKind::kExtraObject:
      return "extra_object";
    case FindingKind::kWrongColour:
      return "wrong_colour";
    case FindingKind::kShading:
      return "shading";
    case FindingKind::kDifferent:
      return "different";
  }
  return "?";
}

namespace {

// Heuristics of the findings; see docs/compare.md ("How findings are chosen").
constexpr double kShapeIouGood = 0.9;  // bbox-normalised overlap that counts as "same shape"
constexpr double kMirrorGain = 0.1;    // mirrored overlap must beat the direct one by this
constexpr double kScaleDeviation = 0.05;
constexpr double kClassShare = 0.2;  // share of mismatched pixels a finding must explain

inline uint64_t load64(const uint8_t* p) {
  uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

// True when the 8 RGBA pixels at a and b agree in R, G and B.
inline bool same_rgb8(const uint8_t* a, const uint8_t* b) {
  uint64_t diff = 0;
  for (int i = 0; i < 32; i += 8) diff |= load64(a + i) ^ load64(b + i);
  return (diff & 0x00FFFFFF00FFFFFFull) == 0;
}

// Care mask: 255 = compared. Empty when nothing is ignored.
cv::Mat build_care(const cv::Size size, const Settings& s, const cv::Mat& mask) {
  if (s.ignore.empty() && mask.empty()) return {};
  cv::Mat care(size, CV_8U, cv::Scalar(255));
  if (!mask.empty()) {
    if (mask.size() != size) {
      throw SettingsError("settings: key 'mask': mask is " + std::to_string(mask.cols) + "x" +
                          std::to_string(mask.rows) + " but the reference is " +
                          std::to_string(size.width) + "x" + std::to_string(size.height));
    }
    const cv::Mat m = to_rgba8(mask);
    for (int y = 0; y < size.height; ++y) {
      const uint8_t* p = m.ptr<uint8_t>(y);
      uint8_t* c = care.ptr<uint8_t>(y);
      for (int x = 0; x < size.width; ++x, p += 4) {
        if ((p[0] | p[1] | p[2]) == 0 || p[3] == 0) c[x] = 0;
      }
    }
  }
  const cv::Rect all(0, 0, size.width, size.height);
  for (const Region& r : s.ignore) {
    const cv::Rect box = cv::Rect(r.x, r.y, r.w, r.h) & all;
    if (box.area() > 0) care(box).setTo(0);
  }
  return care;
}

// Everything measured on one aligned pair of frames.
struct Pair {
  DeviationResult dev;
  cv::Mat fg_ref, fg_sub;
  int64_t missing = 0, extra = 0, colour = 0;
  double iou = 1;
};

Pair measure_pair(const cv::Mat& ref, const cv::Mat& sub, const cv::Mat& care, const Settings& s,
                  const std::array<int, 3>& bg, const cv::Mat* fg_ref) {
  Pair p;
  p.dev = deviation_compare(ref, sub, s.threshold, s.search_radius, s.compare_alpha, care);
  p.fg_ref = fg_ref ? *fg_ref : foreground_mask(ref, bg, s.foreground_threshold, care);
  p.fg_sub = foreground_mask(sub, bg, s.foreground_threshold, care);
  p.iou = iou(p.fg_ref, p.fg_sub);
  if (p.dev.errors > 0) {
    for (int y = 0; y < ref.rows; ++y) {
      const uint8_t *e = p.dev.error.ptr<uint8_t>(y), *a = p.fg_ref.ptr<uint8_t>(y),
                    *b = p.fg_sub.ptr<uint8_t>(y);
      for (int x = 0; x < ref.cols; ++x) {
        if ((x & 7) == 0 && x + 8 <= ref.cols && load64(e + x) == 0) {  // most pixels pass
          x += 7;
          continue;
        }
        if (!e[x]) continue;
        if (a[x] && !b[x])
          ++p.missing;
        else if (!a[x] && b[x])
          ++p.extra;
        else
          ++p.colour;
      }
    }
  }
  return p;
}

void measure_colour(const cv::Mat& ref, const cv::Mat& sub, const Pair& p, Result& r) {
  double sum = 0, mismatch_sum = 0, peak = 0;
  int64_t n = 0, mismatch_n = 0;
  // Lit and Gouraud-shaded labs repeat a few hundred colour pairs many times over; CIEDE2000
  // costs ~100 ns, so a small direct-mapped cache of pair -> difference pays for itself.
  constexpr int kCacheBits = 12;
  std::vector<uint64_t> cache_key(1 << kCacheBits, ~uint64_t{0});
  std::vector<double> cache_value(1 << kCacheBits);
  for (int y = 0; y < ref.rows; ++y) {
    const uint8_t *a = ref.ptr<uint8_t>(y), *b = sub.ptr<uint8_t>(y);
    const uint8_t *fa = p.fg_ref.ptr<uint8_t>(y), *fb = p.fg_sub.ptr<uint8_t>(y),
                  *e = p.dev.error.ptr<uint8_t>(y);
    for (int x = 0; x < ref.cols; ++x, a += 4, b += 4) {
      // Eight pixels at a time where none is common foreground, or all have equal colours.
      if ((x & 7) == 0 && x + 8 <= ref.cols) {
        const uint64_t both = load64(fa + x) & load64(fb + x);
        if (both == 0 || same_rgb8(a, b)) {
          for (int i = 0; i < 8; ++i) n += (fa[x + i] && fb[x + i]);
          x += 7;
          a += 28;
          b += 28;
          continue;
        }
      }
      if (!fa[x] || !fb[x]) continue;
      ++n;
      const uint32_t ka = a[0] | a[1] << 8 | a[2] << 16, kb = b[0] | b[1] << 8 | b[2] << 16;
      if (ka == kb) continue;
      const uint64_t key = uint64_t(ka) << 24 | kb;
      const size_t slot = (key * 0x9E3779B97F4A7C15ull) >> (64 - kCacheBits);
      if (cache_key[slot] != key) {
        cache_key[slot] = key;
        cache_value[slot] =
            ciede2000(srgb8_to_lab(a[0], a[1], a[2]), srgb8_to_lab(b[0], b[1], b[2]));
      }
      const double d = cache_value[slot];
      sum += d;
      peak = std::max(peak, d);
      if (e[x]) {
        mismatch_sum += d;
        ++mismatch_n;
      }
    }
  }
  r.common_foreground = n;
  r.delta_e_mean = n ? sum / n : 0;
  r.delta_e_max = peak;
  r.delta_e_mismatch_mean = mismatch_n ? mismatch_sum / mismatch_n : 0;
}

void add_findings(const Pair& p, const Settings& s, Result& r) {
  if (r.offset[0] != 0 || r.offset[1] != 0) {
    Finding f{FindingKind::kShifted};
    f.dx = r.offset[0];
    f.dy = r.offset[1];
    f.pixels = r.aligned_mismatch_pixels;
    r.findings.push_back(f);
  }
  if (r.status != Status::kMismatch) return;
  const double left = double(p.dev.errors);
  if (left <= s.max_mismatch_ratio * double(r.compared_pixels) && !r.findings.empty()) return;
  const ShapeAnalysis& sh = r.shape;
  bool shape_explained = false;
  if (p.iou < kShapeIouGood) {
    for (auto [axis, value] : {std::pair{'h', sh.iou_mirror_h}, std::pair{'v', sh.iou_mirror_v}}) {
      if (value >= kShapeIouGood && value >= sh.iou_normalized + kMirrorGain) {
        Finding f{FindingKind::kMirrored};
        f.axis = axis;
        f.pixels = p.dev.errors;
        r.findings.push_back(f);
        shape_explained = true;
        break;
      }
    }
    const bool resized =
        std::abs(sh.scale_x - 1) > kScaleDeviation || std::abs(sh.scale_y - 1) > kScaleDeviation;
    if (!shape_explained && resized && sh.iou_normalized >= kShapeIouGood) {
      Finding f{FindingKind::kScaled};
      f.scale_x = sh.scale_x;
      f.scale_y = sh.scale_y;
      f.pixels = p.dev.errors;
      r.findings.push_back(f);
      shape_explained = true;
    }
  }
  auto significant = [&](int64_t n) {
    return n >= s.finding_min_pixels && double(n) >= kClassShare * left;
  };
  if (!shape_explained) {
    if (significant(p.missing)) r.findings.push_back({FindingKind::kMissingObject, p.missing});
    if (significant(p.extra)) r.findings.push_back({FindingKind::kExtraObject, p.extra});
  }
  if (significant(p.colour)) {
    Finding f{r.delta_e_mismatch_mean >= s.wrong_colour_delta_e ? FindingKind::kWrongColour
                                                                : FindingKind::kShading};
    f.pixels = p.colour;
    f.delta_e = r.delta_e_mismatch_mean;
    r.findings.push_back(f);
  }
  const bool only_shift = r.findings.size() == 1 && r.findings[0].kind == FindingKind::kShifted;
  // A mismatch on another gate (IoU, SSIM, FLIP) with no pixel over the threshold is told by
  // the summary; "0 pixels differ" would only contradict it.
  if (p.dev.errors > 0 &&
      (r.findings.empty() || (only_shift && left > s.max_mismatch_ratio * r.compared_pixels))) {
    r.findings.push_back({FindingKind::kDifferent, p.dev.errors});
  }
}

}  // namespace

Comparison compare_images(const cv::Mat& ref_in, const cv::Mat& sub_in, const Settings& s,
                          const cv::Mat& care_in, const EvidenceKinds& kinds) {
  Comparison out;
  Result& r = out.result;
  const cv::Mat ref = ref_in.type() == CV_8UC4 ? ref_in : to_rgba8(ref_in);
  const cv::Mat sub0 = sub_in.type() == CV_8UC4 ? sub_in : to_rgba8(sub_in);
  r.ref_size = ref.size();
  r.sub_size = sub0.size();
  if (ref.size() != sub0.size()) {
    r.status = Status::kSizeMismatch;
    r.ssim = 0;
    r.iou = r.aligned_iou = 0;
    if (s.evidence) out.evidence.side_by_side = render_side_by_side(ref, sub0, {});
    return out;
  }
  if (ref.empty()) return out;  // two empty frames: nothing differs

  const cv::Mat care = build_care(ref.size(), s, care_in);
  cv::Mat sub = sub0;
  if (!care.empty()) {  // ignored pixels take the reference's value, so no metric sees them
    sub = sub0.clone();
    ref.copyTo(sub, care == 0);
  }
  r.compared_pixels = care.empty() ? int64_t(ref.total()) : cv::countNonZero(care);
  r.background = s.background ? *s.background : detect_background(ref);

  Pair raw = measure_pair(ref, sub, care, s, r.background, nullptr);
  const Offset off = estimate_offset(raw.fg_ref, raw.fg_sub, s.max_offset);
  r.offset = {off.dx, off.dy};
  cv::Mat aligned_sub;
  Pair aligned;
  const bool shifted = off.dx != 0 || off.dy != 0;
  if (shifted) {
    const auto& bg = r.background;
    aligned_sub = unshift(sub, off.dx, off.dy, cv::Scalar(bg[0], bg[1], bg[2], 255));
    if (!care.empty()) ref.copyTo(aligned_sub, care == 0);
    aligned = measure_pair(ref, aligned_sub, care, s, r.background, &raw.fg_ref);
  }
  r.offset_forgiven =
      shifted && std::abs(off.dx) <= s.offset_tolerance && std::abs(off.dy) <= s.offset_tolerance;
  // The primary pair is what the figures, gates and evidence describe.
  const Pair& primary = r.offset_forgiven ? aligned : raw;
  const cv::Mat& psub = r.offset_forgiven ? aligned_sub : sub;
  const Pair& best = shifted ? aligned : raw;  // findings look past a detected shift

  r.changed_pixels = primary.dev.changed_count;
  r.mismatch_pixels = primary.dev.errors;
  r.mismatch_ratio = r.compared_pixels ? double(r.mismatch_pixels) / r.compared_pixels : 0;
  r.aligned_mismatch_pixels = best.dev.errors;
  r.aligned_mismatch_ratio =
      r.compared_pixels ? double(r.aligned_mismatch_pixels) / r.compared_pixels : 0;
  r.missing_pixels = primary.missing;
  r.extra_pixels = primary.extra;
  r.colour_pixels = primary.colour;
  r.foreground_ref = cv::countNonZero(primary.fg_ref);
  r.foreground_sub = cv::countNonZero(raw.fg_sub);
  r.iou = primary.iou;
  r.aligned_iou = best.iou;

  const SsimResult ss = ssim_rgb(ref, psub, primary.dev.changed);
  r.ssim = ss.mean;
  r.ssim_channels = ss.channel;
  // Identical: nothing differs (unchanged pixels, no shift forgiven), whatever the gates say.
  const bool identical = primary.dev.changed_count == 0 && !r.offset_forgiven;
  const bool render = s.evidence && (kinds.of_identical || !identical);
  FlipResult fl = flip_ldr(ref, psub, s.ppd, primary.dev.changed, render && kinds.heatmap);
  r.flip_mean = fl.mean;
  r.flip_q1 = fl.weighted_q1;
  r.flip_median = fl.weighted_median;
  r.flip_q3 = fl.weighted_q3;
  r.flip_max = fl.max;
  measure_colour(ref, shifted ? aligned_sub : sub, best, r);
  r.shape = analyse_shape(raw.fg_ref, raw.fg_sub);

  if (r.mismatch_ratio > s.max_mismatch_ratio) r.failed_gates.push_back("mismatch_ratio");
  if (s.min_ssim && r.ssim < *s.min_ssim) r.failed_gates.push_back("ssim");
  if (s.max_flip_mean && r.flip_mean > *s.max_flip_mean) r.failed_gates.push_back("flip_mean");
  if (s.min_iou && r.iou < *s.min_iou) r.failed_gates.push_back("iou");
  if (identical) {
    r.status = Status::kIdentical;
  } else {
    r.status = r.failed_gates.empty() ? Status::kMatch : Status::kMismatch;
  }
  add_findings(best, s, r);

  if (s.evidence) {
    Evidence& e = out.evidence;
    e.error_mask = primary.dev.error;
    if (render) {
      e.diff = render_diff(ref, primary.dev.error, primary.fg_ref, primary.fg_sub);
      if (kinds.heatmap) e.flip_heatmap = render_heatmap(fl.map);
      e.side_by_side = render_side_by_side(ref, sub0, e.diff);
    }
  }
  return out;
}

}  // namespace glgrade::compare
