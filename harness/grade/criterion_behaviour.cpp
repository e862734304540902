// Behaviour criteria: relations between the submission's own captures, for tasks with many right
// answers (another step size, another colour): the drawing moved up, two frames differ, the
// drawing is back where it was, the scene shows N distinct colours...
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "harness/compare/compare.h"
#include "harness/compare/report.h"
#include "harness/compare/shape.h"
#include "harness/grade/criteria.h"

namespace glgrade::grade {
using nlohmann::json;
using K = BehaviourSpec::Kind;

namespace {

struct Drawn {
  cv::Mat mask;  // CV_8U 255 = drawn
  int64_t pixels = 0;
  cv::Point2d centre;
  cv::Rect box;
};

std::array<int, 3> background_of(const BehaviourSpec& s, const cv::Mat& rgba) {
  return s.settings.background ? *s.settings.background : compare::detect_background(rgba);
}

Drawn drawn(const BehaviourSpec& s, const cv::Mat& rgba, const std::array<int, 3>& bg) {
  Drawn d;
  d.mask = compare::foreground_mask(rgba, bg, s.settings.foreground_threshold, cv::Mat());
  const cv::Moments m = cv::moments(d.mask, true);
  d.pixels = static_cast<int64_t>(m.m00);
  if (m.m00 > 0) d.centre = {m.m10 / m.m00, m.m01 / m.m00};
  d.box = cv::boundingRect(d.mask);
  return d;
}

// "moved 19 px down and 2 px right" / "s-a deplasat cu 19 px în jos și 2 px la dreapta".
Text movement(double dx, double dy) {
  const long rx = std::lround(dx), ry = std::lround(dy);
  if (rx == 0 && ry == 0) return {"nu s-a deplasat", "did not move"};
  std::string ro, en;
  auto add = [&](long n, const char* to_en, const char* to_ro) {
    if (n == 0) return;
    const std::string px = std::to_string(std::labs(n)) + " px ";
    ro += (ro.empty() ? "" : " și ") + px + to_ro;
    en += (en.empty() ? "" : " and ") + px + to_en;
  };
  add(ry, ry < 0 ? "up" : "down", ry < 0 ? "în sus" : "în jos");
  add(rx, rx < 0 ? "left" : "right", rx < 0 ? "la stânga" : "la dreapta");
  return {"s-a deplasat cu " + ro, "moved " + en};
}

Text direction_word(const std::string& d) {
  if (d == "up") return {"în sus", "up"};
  if (d == "down") return {"în jos", "down"};
  if (d == "left") return {"la stânga", "left"};
  if (d == "right") return {"la dreapta", "right"};
  return {"în orice direcție", "in any direction"};
}

void verdict(CriterionResult& out, bool ok) {
  out.points = ok ? out.max_points : 0;
  out.status = ok ? Status::passed : Status::failed;
}

void moved(const BehaviourSpec& s, const Drawn& a, const Drawn& b, const Text& context,
           CriterionResult& out) {
  const double dx = b.centre.x - a.centre.x, dy = b.centre.y - a.centre.y;
  double along = std::hypot(dx, dy), off = 0;
  if (s.direction == "up") along = -dy, off = std::abs(dx);
  if (s.direction == "down") along = dy, off = std::abs(dx);
  if (s.direction == "left") along = -dx, off = std::abs(dy);
  if (s.direction == "right") along = dx, off = std::abs(dy);
  const double off_limit =
      s.max_off_axis_px >= 0 ? s.max_off_axis_px : std::max(4.0, std::abs(along) / 2);
  const bool still = s.kind == K::still;
  const double dist = std::hypot(dx, dy);
  const bool ok = still ? dist <= s.max_px
                        : along >= s.min_px && along <= s.max_px &&
                              (s.direction == "any" || off <= off_limit);
  verdict(out, ok);
  out.figures = {{"dx", dx}, {"dy", dy}, {"distance", dist}, {"along", along}, {"off_axis", off}};
  const Text between =
      context.empty()
          ? Text{"Între capturile `" + s.a + "` și `" + s.b + "` desenul ",
                 "Between captures `" + s.a + "` and `" + s.b + "` the drawing "}
          : Text{"După " + context.ro + " (capturile `" + s.a + "` → `" + s.b + "`) desenul ",
                 "After " + context.en + " (captures `" + s.a + "` → `" + s.b + "`) the drawing "};
  const Text mv = movement(dx, dy);
  Text expected;
  const Lang ro = Lang::ro, en = Lang::en;
  if (still) {
    expected = {"(trebuie să rămână pe loc, cel mult " + num(s.max_px, ro) + " px)",
                "(it must stay in place, at most " + num(s.max_px, en) + " px)"};
  } else {
    const Text dir = direction_word(s.direction);
    expected = {"(se așteaptă " + dir.ro + ", cel puțin " + num(s.min_px, ro) + " px" +
                    (s.max_px < 1e8 ? ", cel mult " + num(s.max_px, ro) + " px" : "") + ")",
                "(expected " + dir.en + ", at least " + num(s.min_px, en) + " px" +
                    (s.max_px < 1e8 ? ", at most " + num(s.max_px, en) + " px" : "") + ")"};
  }
  out.feedback = {between.ro + mv.ro + " " + expected.ro + ".",
                  between.en + mv.en + " " + expected.en + "."};
}

void differs(const BehaviourSpec& s, const cv::Mat& ia, const cv::Mat& ib, const Drawn& a,
             const Drawn& b, CriterionResult& out) {
  cv::Mat diff;
  cv::absdiff(ia, ib, diff);
  std::vector<cv::Mat> ch;
  cv::split(diff, ch);
  cv::Mat changed = (ch[0] > s.settings.threshold[0]) | (ch[1] > s.settings.threshold[1]) |
                    (ch[2] > s.settings.threshold[2]);
  const int64_t n = cv::countNonZero(changed);
  const int64_t drawn_px = cv::countNonZero(a.mask | b.mask);
  const double fraction = drawn_px > 0 ? double(n) / drawn_px : (n > 0 ? 1.0 : 0.0);
  const bool ok = n >= s.min_px && fraction >= s.min_fraction;
  verdict(out, ok);
  out.figures = {{"changed_pixels", n}, {"drawn_pixels", drawn_px}, {"fraction", fraction}};
  const Lang ro = Lang::ro, en = Lang::en;
  out.feedback = {
      "Captura `" + s.b + "` diferă de `" + s.a + "` în " + std::to_string(n) + " pixeli (" +
          num(100 * fraction, ro, 1) + "% din desen; se așteaptă cel puțin " +
          num(s.min_px, ro) + " pixeli și " + num(100 * s.min_fraction, ro, 1) + "%).",
      "Capture `" + s.b + "` differs from `" + s.a + "` in " + std::to_string(n) + " pixels (" +
          num(100 * fraction, en, 1) + "% of the drawing; at least " + num(s.min_px, en) +
          " pixels and " + num(100 * s.min_fraction, en, 1) + "% expected)."};
  if (n == 0)
    out.feedback = {"Capturile `" + s.a + "` și `" + s.b + "` sunt identice: nu s-a schimbat nimic.",
                    "Captures `" + s.a + "` and `" + s.b + "` are identical: nothing changed."};
}

void same(const BehaviourSpec& s, const cv::Mat& ia, const cv::Mat& ib, CriterionResult& out) {
  const compare::Comparison c = compare::compare_images(ia, ib, s.settings);
  const bool ok = c.result.status == compare::Status::kIdentical ||
                  c.result.status == compare::Status::kMatch;
  verdict(out, ok);
  out.figures = {{"status", compare::to_string(c.result.status)},
                 {"mismatch_ratio", c.result.mismatch_ratio},
                 {"offset", c.result.offset}};
  out.feedback = {"Captura `" + s.b + "` față de `" + s.a + "`: " +
                      compare::summary(c.result, compare::Language::kRomanian) +
                      (ok ? "." : " (trebuie să revină la fel)."),
                  "Capture `" + s.b + "` against `" + s.a + "`: " +
                      compare::summary(c.result, compare::Language::kEnglish) +
                      (ok ? "." : " (it must come back the same).")};
}

void colours(const BehaviourSpec& s, const cv::Mat& img, const Drawn& d, CriterionResult& out) {
  constexpr int kBins = 36;
  std::array<int64_t, kBins> hue{};
  int64_t grey = 0;
  for (int y = 0; y < img.rows; ++y) {
    const cv::Vec4b* p = img.ptr<cv::Vec4b>(y);
    const uchar* m = d.mask.ptr<uchar>(y);
    for (int x = 0; x < img.cols; ++x) {
      if (!m[x]) continue;
      const int r = p[x][0], g = p[x][1], b = p[x][2];
      const int mx = std::max({r, g, b}), mn = std::min({r, g, b});
      if (mx < 32) continue;  // too dark to have a colour
      if (mx - mn < s.min_saturation * mx) {
        ++grey;
        continue;
      }
      double h;
      const double c = mx - mn;
      if (mx == r)
        h = std::fmod((g - b) / c + 6.0, 6.0);
      else if (mx == g)
        h = (b - r) / c + 2.0;
      else
        h = (r - g) / c + 4.0;
      ++hue[std::min(kBins - 1, static_cast<int>(h * 60.0 / (360.0 / kBins)))];
    }
  }
  // Neighbouring bins that are both drawn belong to one colour (shading moves hue a little).
  const auto min_px = static_cast<int64_t>(s.min_px);
  int start = 0;
  while (start < kBins && hue[start] > 0) ++start;  // begin at an empty bin (circular)
  int count = 0;
  json clusters = json::array();
  if (start == kBins) {
    count = 1;
  } else {
    int64_t run = 0;
    for (int i = 1; i <= kBins; ++i) {
      const int b = (start + i) % kBins;
      if (hue[b] > 0) {
        run += hue[b];
      } else if (run > 0) {
        if (run >= min_px) {
          ++count;
          clusters.push_back(run);
        }
        run = 0;
      }
    }
  }
  if (grey >= min_px) ++count;
  const bool ok = count >= s.min && count <= s.max;
  verdict(out, ok);
  out.figures = {{"colours", count}, {"hue_clusters", clusters}, {"grey_pixels", grey}};
  const Lang ro = Lang::ro, en = Lang::en;
  const std::string range_en =
      s.min == s.max ? "exactly " + num(s.min, en)
      : s.max < 1e8  ? "between " + num(s.min, en) + " and " + num(s.max, en)
                     : "at least " + num(s.min, en);
  const std::string range_ro =
      s.min == s.max ? "exact " + num(s.min, ro)
      : s.max < 1e8  ? "între " + num(s.min, ro) + " și " + num(s.max, ro)
                     : "cel puțin " + num(s.min, ro);
  const std::string n = std::to_string(count);
  out.feedback = {"Captura `" + s.a + "` arată " +
                      (count == 1 ? "o singură culoare" : n + " culori distincte") +
                      " (se așteaptă " + range_ro + ").",
                  "Capture `" + s.a + "` shows " + n +
                      (count == 1 ? " colour" : " distinct colours") + " (expected " + range_en +
                      ")."};
}

cv::Rect region_px(const std::array<double, 4>& r, cv::Size size) {
  const int x0 = std::lround(r[0] * size.width), y0 = std::lround(r[1] * size.height);
  const int x1 = std::lround(r[2] * size.width), y1 = std::lround(r[3] * size.height);
  return cv::Rect(x0, y0, std::max(1, x1 - x0), std::max(1, y1 - y0)) &
         cv::Rect(0, 0, size.width, size.height);
}

void covers(const BehaviourSpec& s, const Drawn& d, CriterionResult& out) {
  const cv::Rect r = region_px(s.region, d.mask.size());
  const double f = r.area() > 0 ? double(cv::countNonZero(d.mask(r))) / r.area() : 0.0;
  const bool ok = f >= s.min_fraction && f <= s.max_fraction;
  verdict(out, ok);
  out.figures = {{"fraction", f}, {"region_px", {r.x, r.y, r.width, r.height}}};
  const Lang ro = Lang::ro, en = Lang::en;
  out.feedback = {"Desenul din captura `" + s.a + "` acoperă " + num(100 * f, ro, 1) +
                      "% din zona verificată (se așteaptă între " + num(100 * s.min_fraction, ro, 1) +
                      "% și " + num(100 * s.max_fraction, ro, 1) + "%).",
                  "The drawing in capture `" + s.a + "` covers " + num(100 * f, en, 1) +
                      "% of the region checked (expected " + num(100 * s.min_fraction, en, 1) +
                      "% to " + num(100 * s.max_fraction, en, 1) + "%)."};
}

void aspect(const BehaviourSpec& s, const Drawn& d, CriterionResult& out) {
  const double a = d.box.height > 0 ? double(d.box.width) / d.box.height : 0.0;
  const bool ok = d.pixels > 0 && a >= s.min && a <= s.max;
  verdict(out, ok);
  out.figures = {{"aspect", a}, {"box", {d.box.x, d.box.y, d.box.width, d.box.height}}};
  const Lang ro = Lang::ro, en = Lang::en;
  out.feedback = {"În captura `" + s.a + "` desenul are " + std::to_string(d.box.width) + "×" +
                      std::to_string(d.box.height) + " px, raportul lățime/înălțime " +
                      num(a, ro) + " (se așteaptă între " + num(s.min, ro) + " și " +
                      num(s.max, ro) + ").",
                  "In capture `" + s.a + "` the drawing is " + std::to_string(d.box.width) + "×" +
                      std::to_string(d.box.height) + " px, width/height " + num(a, en) +
                      " (expected " + num(s.min, en) + " to " + num(s.max, en) + ")."};
}

void colour_at(const BehaviourSpec& s, const cv::Mat& img, CriterionResult& out) {
  const int x = std::clamp<int>(std::lround(s.point[0] * (img.cols - 1)), 0, img.cols - 1);
  const int y = std::clamp<int>(std::lround(s.point[1] * (img.rows - 1)), 0, img.rows - 1);
  const cv::Vec4b p = img.at<cv::Vec4b>(y, x);
  int worst = 0;
  for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(p[i] - s.rgb[i]));
  const bool ok = worst <= s.tolerance;
  verdict(out, ok);
  out.figures = {{"pixel", {x, y}}, {"rgb", {p[0], p[1], p[2]}}, {"expected", s.rgb},
                 {"max_channel_difference", worst}};
  auto rgb = [](int r, int g, int b) {
    return "(" + std::to_string(r) + ", " + std::to_string(g) + ", " + std::to_string(b) + ")";
  };
  const std::string got = rgb(p[0], p[1], p[2]), want = rgb(s.rgb[0], s.rgb[1], s.rgb[2]);
  out.feedback = {"În captura `" + s.a + "` pixelul (" + std::to_string(x) + ", " +
                      std::to_string(y) + ") are culoarea " + got + ", se așteaptă " + want +
                      " ± " + std::to_string(s.tolerance) + ".",
                  "In capture `" + s.a + "` pixel (" + std::to_string(x) + ", " +
                      std::to_string(y) + ") is " + got + ", expected " + want + " ± " +
                      std::to_string(s.tolerance) + "."};
}

void components(const BehaviourSpec& s, const Drawn& d, CriterionResult& out) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(d.mask, labels, stats, centroids, 8, CV_32S);
  int count = 0;
  for (int i = 1; i < n; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) >= s.min_px) ++count;
  const bool ok = count >= s.min && count <= s.max;
  verdict(out, ok);
  out.figures = {{"components", count}};
  const Lang ro = Lang::ro, en = Lang::en;
  const std::string max_ro = s.max < 1e8 ? " și cel mult " + num(s.max, ro) : "";
  const std::string max_en = s.max < 1e8 ? " and at most " + num(s.max, en) : "";
  const std::string k = std::to_string(count);
  out.feedback = {"Captura `" + s.a + "` arată " +
                      (count == 1 ? "un singur obiect" : k + " obiecte separate") +
                      " (se așteaptă cel puțin " + num(s.min, ro) + max_ro + ").",
                  "Capture `" + s.a + "` shows " + k +
                      (count == 1 ? " separate object" : " separate objects") +
                      " (expected at least " + num(s.min, en) + max_en + ")."};
}

void shaded(const BehaviourSpec& s, const cv::Mat& img, const Drawn& d, CriterionResult& out) {
  std::array<int, 256> levels{};
  for (int y = 0; y < img.rows; ++y) {
    const cv::Vec4b* p = img.ptr<cv::Vec4b>(y);
    const uchar* m = d.mask.ptr<uchar>(y);
    for (int x = 0; x < img.cols; ++x)
      if (m[x]) ++levels[(299 * p[x][0] + 587 * p[x][1] + 114 * p[x][2]) / 1000];
  }
  const int n = static_cast<int>(std::count_if(levels.begin(), levels.end(), [](int c) { return c >= 2; }));
  const bool ok = n >= s.min;
  verdict(out, ok);
  out.figures = {{"brightness_levels", n}};
  const Lang ro = Lang::ro, en = Lang::en;
  out.feedback = {"Desenul din captura `" + s.a + "` are " + std::to_string(n) +
                      " niveluri de luminozitate (se așteaptă cel puțin " + num(s.min, ro) +
                      ": un obiect iluminat are nuanțe, nu o culoare plată).",
                  "The drawing in capture `" + s.a + "` has " + std::to_string(n) +
                      " brightness levels (at least " + num(s.min, en) +
                      " expected: a lit object is shaded, not flat)."};
}

void area_ratio(const BehaviourSpec& s, const Drawn& a, const Drawn& b, CriterionResult& out) {
  const double r = a.pixels > 0 ? double(b.pixels) / a.pixels : 0.0;
  const bool ok = r >= s.min && r <= s.max;
  verdict(out, ok);
  out.figures = {{"ratio", r}, {"pixels_from", a.pixels}, {"pixels_to", b.pixels}};
  const Lang ro = Lang::ro, en = Lang::en;
  // Without a "max" the range is open: "at least 5", not "between 5 and 1000000000".
  const bool open = s.max >= 1e8;
  const std::string want_ro = open ? "cel puțin " + num(s.min, ro)
                                   : "între " + num(s.min, ro) + " și " + num(s.max, ro);
  const std::string want_en =
      open ? "at least " + num(s.min, en) : num(s.min, en) + " to " + num(s.max, en);
  out.feedback = {"Aria desenului din `" + s.b + "` este de " + num(r, ro) + " ori cea din `" +
                      s.a + "` (se așteaptă " + want_ro + ").",
                  "The drawing in `" + s.b + "` covers " + num(r, en) + " times the area of `" +
                      s.a + "` (expected " + want_en + ")."};
}

// A solid cut by the view volume's near and far planes keeps its outline but loses its middle:
// the share of its own bounding box it covers drops (lab 3's cylinder, lab 4's sphere).
void fills(const BehaviourSpec& s, const Drawn& d, CriterionResult& out) {
  const double area = static_cast<double>(d.box.area());
  const double f = area > 0 ? d.pixels / area : 0.0;
  const bool ok = d.pixels > 0 && f >= s.min_fraction && f <= s.max_fraction;
  verdict(out, ok);
  out.figures = {{"fraction", f}, {"box", {d.box.x, d.box.y, d.box.width, d.box.height}}};
  const Lang ro = Lang::ro, en = Lang::en;
  out.feedback = {"În captura `" + s.a + "` desenul acoperă " + num(100 * f, ro, 1) +
                      "% din dreptunghiul care îl încadrează (" + std::to_string(d.box.width) +
                      "×" + std::to_string(d.box.height) + " px; se așteaptă între " +
                      num(100 * s.min_fraction, ro, 1) + "% și " +
                      num(100 * s.max_fraction, ro, 1) + "%).",
                  "In capture `" + s.a + "` the drawing covers " + num(100 * f, en, 1) +
                      "% of the box around it (" + std::to_string(d.box.width) + "×" +
                      std::to_string(d.box.height) + " px; expected " +
                      num(100 * s.min_fraction, en, 1) + "% to " +
                      num(100 * s.max_fraction, en, 1) + "%)."};
}

}  // namespace

void grade_behaviour(const BehaviourSpec& s, const std::map<std::string, Frame>& frames,
                     const Text& context, CriterionResult& out) {
  const bool two = !s.b.empty();
  auto fa = frames.find(s.a);
  auto fb = two ? frames.find(s.b) : frames.end();
  if (fa == frames.end() || (two && fb == frames.end())) {
    const std::string missing = fa == frames.end() ? s.a : s.b;
    out.status = Status::failed;
    out.points = 0;
    out.feedback = {"Captura `" + missing + "` lipsește.", "Capture `" + missing + "` is missing."};
    return;
  }
  const cv::Mat& ia = fa->second.image;
  const std::array<int, 3> bg = background_of(s, ia);
  const Drawn a = drawn(s, ia, bg);
  out.evidence.push_back({two ? "from" : "frame", fa->second.file.empty() ? ia : cv::Mat(),
                          fa->second.file});
  if (two)
    out.evidence.push_back(
        {"to", fb->second.file.empty() ? fb->second.image : cv::Mat(), fb->second.file});
  if (two && ia.size() != fb->second.image.size() && s.kind != K::moved && s.kind != K::still &&
      s.kind != K::area_ratio) {
    out.status = Status::failed;
    out.feedback = {"Capturile `" + s.a + "` și `" + s.b + "` au dimensiuni diferite.",
                    "Captures `" + s.a + "` and `" + s.b + "` differ in size."};
    return;
  }
  const Drawn b = two ? drawn(s, fb->second.image, bg) : Drawn{};
  const bool needs_drawing =
      s.kind == K::moved || s.kind == K::still || s.kind == K::aspect || s.kind == K::fills;
  if (needs_drawing && (a.pixels == 0 || (two && b.pixels == 0))) {
    const std::string empty = a.pixels == 0 ? s.a : s.b;
    out.status = Status::failed;
    out.points = 0;
    out.feedback = {"Captura `" + empty + "` nu arată nimic în afară de fundal.",
                    "Capture `" + empty + "` shows nothing but the background."};
    return;
  }
  switch (s.kind) {
    case K::moved:
    case K::still: moved(s, a, b, context, out); break;
    case K::differs: differs(s, ia, fb->second.image, a, b, out); break;
    case K::same: same(s, ia, fb->second.image, out); break;
    case K::colours: colours(s, ia, a, out); break;
    case K::covers: covers(s, a, out); break;
    case K::aspect: aspect(s, a, out); break;
    case K::colour_at: colour_at(s, ia, out); break;
    case K::components: components(s, a, out); break;
    case K::shaded: shaded(s, ia, a, out); break;
    case K::area_ratio: area_ratio(s, a, b, out); break;
    case K::fills: fills(s, a, out); break;
  }
  out.figures["background"] = bg;
  if (two && s.kind != K::moved && s.kind != K::still && !context.empty())
    out.feedback = {out.feedback.ro + " Între cele două capturi: " + context.ro + ".",
                    out.feedback.en + " Between the two captures: " + context.en + "."};
}

}  // namespace glgrade::grade
