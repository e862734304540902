// Runs every program of reference_labs/ (the lab programs and the Red Book aux examples) through
// `glgrade run` under its event script and checks what the grader would rely on: the run ends
// the way the script says, every capture arrives, no frame is blank, every frame is the one that
// was last checked by eye (tests/labs/frames.json), and for a handful of programs a pixel of
// known colour is where the program puts it.
//
// frames.json holds, per capture, the sha256 of its pixels and an 8x8 grid of mean colours. With
// the Mesa build it was made with (its "mesa", Debian's libosmesa6 version: this machine and CI)
// the digest must match exactly, and the grid says where a frame that fails differs; with
// another Mesa, whose rounding may differ, the grid alone is compared within a tolerance (it
// misses changes as small as a moon moving in lab 6's planet, so the digest is the check here).
//
// After a change that is meant to alter frames, look at the new captures, then regenerate:
// GLGRADE_BLESS_FRAMES=DIR ctest -R ReferenceLabs writes one DIR/NAME.json per program, and
// tests/labs/bless_frames.py DIR merges them into tests/labs/frames.json.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "contact_sheet.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kLabs = REFERENCE_LABS_DIR;

struct Program {
  std::string rel;  // e.g. "lab02/patrat.c"
  fs::path source, script;
  std::vector<fs::path> data;  // the .bmp files of the program's folder
};

void PrintTo(const Program& p, std::ostream* os) {
  *os << p.rel;
}

std::vector<Program> discover() {
  std::vector<Program> out;
  if (!fs::is_directory(kLabs)) return out;
  for (const auto& dir : fs::directory_iterator(kLabs)) {
    if (!dir.is_directory()) continue;
    std::vector<fs::path> bmps;
    for (const auto& f : fs::directory_iterator(dir.path()))
      if (f.path().extension() == ".bmp") bmps.push_back(f.path());
    std::sort(bmps.begin(), bmps.end());
    for (const auto& f : fs::directory_iterator(dir.path())) {
      const auto ext = f.path().extension();
      if (ext != ".c" && ext != ".cpp" && ext != ".wrl") continue;
      Program p;
      p.source = f.path();
      p.script = fs::path(f.path()).replace_extension(".script.json");
      p.rel = fs::relative(f.path(), kLabs).generic_string();
      if (ext != ".wrl") p.data = bmps;
      out.push_back(p);
    }
  }
  std::sort(out.begin(), out.end(),
            [](const Program& a, const Program& b) { return a.rel < b.rel; });
  return out;
}

Program program(const std::string& rel) {
  for (auto& p : discover())
    if (p.rel == rel) return p;
  ADD_FAILURE() << "no such program in reference_labs: " << rel;
  return {};
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nullptr;
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return nullptr;
  }
}

struct RunResult {
  int exit_status = -1;
  fs::path out;
  json report;  // run.json, null if absent or unreadable
  std::string log() const {
    std::ifstream in(out / "glgrade.log");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
};

std::string safe_name(const std::string& rel) {
  std::string s = rel;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

// compiler: "" for glgrade's own choice (tcc for C), or a --compiler value; `tag` keeps the
// output folder apart from another test's run of the same program.
RunResult run_glgrade(const Program& p, const std::string& compiler = "",
                      const std::string& tag = "") {
  RunResult r;
  r.out = fs::path(testing::TempDir()) / "glgrade_labs" /
          (safe_name(p.rel) + (compiler.empty() ? "" : "_" + compiler) + tag);
  fs::remove_all(r.out);
  fs::create_directories(r.out);
  std::vector<std::string> args = {GLGRADE_BIN, "run", p.source.string()};
  for (const auto& d : p.data) args.push_back(d.string());
  // --no-pool: each run in-process, no daemon left behind (pool_daemon_test.cpp covers it).
  args.insert(args.end(), {"--script", p.script.string(), "--out", r.out.string(), "--no-sandbox",
                           "--no-pool"});
  if (!compiler.empty()) args.insert(args.end(), {"--compiler", compiler});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log = (r.out / "glgrade.log").string();
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid;
  int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return r;
  int status = 0;
  if (waitpid(pid, &status, 0) == pid && WIFEXITED(status)) r.exit_status = WEXITSTATUS(status);
  r.report = read_json(r.out / "run.json");
  return r;
}

std::vector<std::string> script_captures(const json& script) {
  std::vector<std::string> names;
  for (const auto& s : script["steps"])
    if (s.contains("capture")) names.push_back(s["capture"].get<std::string>());
  return names;
}

fs::path capture_file(const RunResult& r, const std::string& name) {
  if (!r.report.is_object() || !r.report.contains("captures")) return {};
  for (const auto& c : r.report["captures"]) {
    if (c.value("name", "") != name) continue;
    fs::path f = c.value("file", "");
    return f.is_absolute() ? f : r.out / f;
  }
  return {};
}

std::string capture_sha(const RunResult& r, const std::string& name) {
  for (const auto& c : r.report["captures"])
    if (c.value("name", "") == name) return c.value("sha256", "");
  return {};
}

bool uniform(const cv::Mat& img) {
  std::vector<cv::Mat> ch;
  cv::split(img, ch);
  for (const auto& c : ch) {
    double lo, hi;
    cv::minMaxLoc(c, &lo, &hi);
    if (lo != hi) return false;
  }
  return true;
}

// Captures that may be one colour by design; lab 11's blend pairs: (GL_DST_COLOR, GL_ZERO) over
// black is black; pairs 7 and 8 depend on destination alpha and have their own probe below.
const std::map<std::string, std::set<std::string>> kUniformByDesign = {
    {"lab11/app1_amestec.c", {"pair_4", "pair_7", "pair_8"}},
};

std::string describe(const RunResult& r) {
  std::string s = "exit status " + std::to_string(r.exit_status) + "\n";
  if (r.report.is_object()) {
    for (const char* k : {"verdict", "verdict_detail", "outcome", "error", "fault", "compile"})
      if (r.report.contains(k)) s += std::string(k) + ": " + r.report[k].dump() + "\n";
  } else {
    s += "no readable run.json\n";
  }
  return s + "glgrade log:\n" + r.log();
}

// --- frame fingerprints ---------------------------------------------------------------------

constexpr int kGrid = 8;
constexpr int kGridTolerance = 16;  // per cell and channel, of 255

// Mean R, G, B of each cell of a kGrid x kGrid grid over the frame, row by row from the top, as
// hex: 3 bytes per cell.
std::string fingerprint(const cv::Mat& bgr) {
  std::string hex;
  static const char* digits = "0123456789abcdef";
  for (int gy = 0; gy < kGrid; ++gy)
    for (int gx = 0; gx < kGrid; ++gx) {
      const cv::Rect cell(gx * bgr.cols / kGrid, gy * bgr.rows / kGrid,
                          (gx + 1) * bgr.cols / kGrid - gx * bgr.cols / kGrid,
                          (gy + 1) * bgr.rows / kGrid - gy * bgr.rows / kGrid);
      const cv::Scalar m = cv::mean(bgr(cell));
      for (int c : {2, 1, 0}) {
        const int v = static_cast<int>(std::lround(m[c]));
        hex += digits[v >> 4];
        hex += digits[v & 15];
      }
    }
  return hex;
}

// "" when the two grids agree within the tolerance, else where and how they differ.
std::string grid_difference(const std::string& want, const std::string& got) {
  if (want.size() != got.size()) return "the grids differ in size";
  std::string out;
  int worst = 0, cells = 0;
  for (size_t i = 0; i + 1 < want.size(); i += 2) {
    const int d = std::abs(std::stoi(want.substr(i, 2), nullptr, 16) -
                           std::stoi(got.substr(i, 2), nullptr, 16));
    if (d <= kGridTolerance) continue;
    const size_t cell = i / 6;
    if (cells++ < 4)
      out += " cell (" + std::to_string(cell % kGrid) + ", " + std::to_string(cell / kGrid) + ") " +
             "RGB"[(i / 2) % 3] + " " + want.substr(i, 2) + " -> " + got.substr(i, 2) + ";";
    worst = std::max(worst, d);
  }
  if (!cells) return "";
  return std::to_string(cells) + " channel(s) of cells beyond " + std::to_string(kGridTolerance) +
         " (worst " + std::to_string(worst) + "):" + out;
}

const json& known_frames() {
  static const json frames = read_json(fs::path(TESTS_LABS_DIR) / "frames.json");
  return frames;
}

// Debian's version of the OSMesa library the runtime renders with, or "".
std::string mesa_version() {
  static const std::string v = [] {
    std::string out;
    if (FILE* p = ::popen("dpkg-query -W -f='${Version}' libosmesa6 2>/dev/null", "r")) {
      char buf[128];
      while (size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
      ::pclose(p);
    }
    return out;
  }();
  return v;
}

// The check above must fail when a frame goes wrong, and only then: both sides, on a 300x200
// frame like lab 2's with an 80x80 red square.
TEST(FrameFingerprint, MovedOrRecolouredSquareDiffersAndSmallNoiseDoesNot) {
  auto frame = [](int x, cv::Scalar colour) {
    cv::Mat m(200, 300, CV_8UC3, cv::Scalar(255, 255, 255));
    m(cv::Rect(x, 60, 80, 80)).setTo(colour);
    return m;
  };
  const cv::Scalar red(0, 0, 255);
  const std::string at = fingerprint(frame(150, red));
  EXPECT_EQ(grid_difference(at, fingerprint(frame(150, red))), "");
  EXPECT_NE(grid_difference(at, fingerprint(frame(120, red))), "") << "moved 30 px left";
  EXPECT_NE(grid_difference(at, fingerprint(frame(150, cv::Scalar(0, 200, 0)))), "") << "green";
  EXPECT_NE(grid_difference(at, fingerprint(cv::Mat(200, 300, CV_8UC3, cv::Scalar(0, 0, 0)))), "");
  cv::Mat noisy = frame(150, red);  // anti-aliasing or rounding: a few pixels off by a little
  cv::Mat noise(noisy.size(), CV_8UC3);
  cv::randu(noise, 0, 12);
  cv::subtract(noisy, noise, noisy);
  noisy(cv::Rect(149, 60, 1, 80)).setTo(cv::Scalar(128, 128, 255));
  EXPECT_EQ(grid_difference(at, fingerprint(noisy)), "");
}

class ReferenceLabs : public testing::TestWithParam<Program> {};

TEST_P(ReferenceLabs, RunsItsScriptToTheEndWithEveryCaptureNonBlank) {
  const Program& p = GetParam();
  const json script = read_json(p.script);
  ASSERT_TRUE(script.is_object()) << "missing or invalid " << p.script;
  const RunResult r = run_glgrade(p);
  ASSERT_TRUE(r.report.is_object()) << describe(r);

  // "finished": every step ran, including a closing ESCAPE; "exited" would mean the program
  // quit before its script was done.
  EXPECT_EQ(r.report.value("outcome", ""), "finished") << describe(r);
  EXPECT_EQ(r.report.value("verdict", ""), "ok") << describe(r);

  std::vector<std::string> got;
  for (const auto& c : r.report.value("captures", json::array()))
    got.push_back(c.value("name", ""));
  ASSERT_EQ(got, script_captures(script)) << describe(r);

  const auto exempt =
      kUniformByDesign.count(p.rel) ? kUniformByDesign.at(p.rel) : std::set<std::string>{};
  const char* bless = std::getenv("GLGRADE_BLESS_FRAMES");
  json frames = json::object();
  const json& all = known_frames();
  const json& known = all.is_object() && all.contains("programs") && all["programs"].contains(p.rel)
                          ? all["programs"][p.rel]
                          : json();
  if (!bless) ASSERT_TRUE(known.is_object()) << p.rel << " has no frames in tests/labs/frames.json";
  const bool same_mesa = all.is_object() && all.value("mesa", "") == mesa_version();
  for (const auto& c : r.report["captures"]) {
    const std::string name = c.value("name", "");
    const fs::path f = capture_file(r, name);
    const cv::Mat img = cv::imread(f.string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty()) << name << ": cannot read " << f;
    EXPECT_EQ(img.cols, c.value("width", -1)) << name;
    EXPECT_EQ(img.rows, c.value("height", -1)) << name;
    EXPECT_EQ(c.value("sha256", "").size(), 64u) << name;
    if (!exempt.count(name)) EXPECT_FALSE(uniform(img)) << name << " is a single colour: " << f;
    const std::string grid = fingerprint(img), sha = c.value("sha256", "");
    frames[name] = {{"sha256", sha}, {"grid", grid}};
    if (bless) continue;
    ASSERT_TRUE(known.contains(name)) << p.rel << ": capture " << name << " is not in frames.json";
    const std::string where = grid_difference(known[name].value("grid", ""), grid);
    if (same_mesa)
      EXPECT_EQ(sha, known[name].value("sha256", ""))
          << p.rel << ", capture " << name << " is not the frame checked in: " << f << "\n"
          << (where.empty() ? "no grid cell differs beyond the tolerance: a small change" : where);
    else
      EXPECT_EQ(where, "") << p.rel << ", capture " << name << " does not look as it did (Mesa "
                           << mesa_version() << ", frames.json from " << all.value("mesa", "?")
                           << ": compared by grid only): " << f;
  }
  if (bless) {
    fs::create_directories(bless);
    std::ofstream(fs::path(bless) / (safe_name(p.rel) + ".json"))
        << json{{"mesa", mesa_version()}, {"programs", {{p.rel, frames}}}}.dump();
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, ReferenceLabs, testing::ValuesIn(discover()),
                         [](const testing::TestParamInfo<Program>& i) {
                           return safe_name(i.param.rel);
                         });

// C programs are built in memory by tcc unless tcc refuses them; gcc builds the rest. Whichever
// builds a program, it must show the same pixels: tcc is only worth its speed if a student's
// grade cannot depend on it.
class TccAgainstGcc : public testing::TestWithParam<Program> {};

TEST_P(TccAgainstGcc, BothBuildsDrawByteIdenticalFrames) {
  const Program& p = GetParam();
  const RunResult tcc = run_glgrade(p, "tcc");
  const RunResult gcc = run_glgrade(p, "gcc");
  ASSERT_TRUE(tcc.report.is_object()) << describe(tcc);
  ASSERT_TRUE(gcc.report.is_object()) << describe(gcc);
  EXPECT_EQ(tcc.report["compile"].value("compiler", ""), "tcc") << describe(tcc);
  EXPECT_EQ(gcc.report["compile"].value("compiler", ""), "gcc") << describe(gcc);
  ASSERT_EQ(tcc.report.value("verdict", ""), "ok") << describe(tcc);
  ASSERT_EQ(gcc.report.value("verdict", ""), "ok") << describe(gcc);
  ASSERT_EQ(tcc.report["captures"].size(), gcc.report["captures"].size());
  for (const auto& c : gcc.report["captures"]) {
    const std::string name = c.value("name", "");
    EXPECT_EQ(capture_sha(tcc, name), c.value("sha256", ""))
        << p.rel << ", capture " << name << ": tcc " << capture_file(tcc, name) << " vs gcc "
        << capture_file(gcc, name);
  }
  EXPECT_EQ(tcc.report["trace"], gcc.report["trace"]) << p.rel << ": the calls differ";
}

std::vector<Program> c_programs() {
  std::vector<Program> out;
  for (const auto& p : discover())
    if (p.source.extension() == ".c") out.push_back(p);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Corpus, TccAgainstGcc, testing::ValuesIn(c_programs()),
                         [](const testing::TestParamInfo<Program>& i) {
                           return safe_name(i.param.rel);
                         });

TEST(ReferenceLabsCorpus, HasEveryLabAndTheTextbookExamples) {
  std::set<std::string> dirs;
  for (const auto& p : discover()) {
    dirs.insert(p.rel.substr(0, p.rel.find('/')));
    EXPECT_TRUE(fs::exists(p.script)) << p.rel << " has no event script";
  }
  for (const char* d : {"lab01", "lab02", "lab03", "lab04", "lab05", "lab06", "lab07", "lab08",
                        "lab09", "lab10", "lab11", "lab12", "redbook"})
    EXPECT_TRUE(dirs.count(d)) << d;
}

// --- pixel probes --------------------------------------------------------------------------

struct Rgb {
  int r, g, b;
};

std::ostream& operator<<(std::ostream& os, const Rgb& c) {
  return os << "(" << c.r << ", " << c.g << ", " << c.b << ")";
}

Rgb pixel(const RunResult& r, const std::string& capture, int x, int y) {
  const fs::path f = capture_file(r, capture);
  const cv::Mat img = cv::imread(f.string(), cv::IMREAD_COLOR);
  if (img.empty() || x >= img.cols || y >= img.rows) {
    ADD_FAILURE() << "capture " << capture << " missing or too small: " << f << "\n" << describe(r);
    return {-1, -1, -1};
  }
  const auto v = img.at<cv::Vec3b>(y, x);  // OpenCV stores BGR
  return {v[2], v[1], v[0]};
}

bool near(const Rgb& c, int r, int g, int b, int tol = 6) {
  return std::abs(c.r - r) <= tol && std::abs(c.g - g) <= tol && std::abs(c.b - b) <= tol;
}

TEST(ReferenceLabsProbe, PatratRedSquareFollowsTheArrowKeys) {
  const RunResult r = run_glgrade(program("lab02/patrat.c"));
  ASSERT_TRUE(r.report.is_object()) << describe(r);
  // 300x200, isotropic: x in [-240, 240], y in [-160, 160]. Pixel (150, 62) is logical (0, 60):
  // left of the square at x in [20, 100]; inside it after three LEFT presses (x in [-10, 70]).
  EXPECT_TRUE(near(pixel(r, "initial", 150, 62), 255, 255, 255)) << pixel(r, "initial", 150, 62);
  EXPECT_TRUE(near(pixel(r, "initial", 190, 62), 255, 0, 0)) << pixel(r, "initial", 190, 62);
  EXPECT_TRUE(near(pixel(r, "moved_left", 150, 62), 255, 0, 0)) << pixel(r, "moved_left", 150, 62);
  // Six RIGHT presses later the square spans [50, 130]: pixel 150 is white again, 200 red.
  EXPECT_TRUE(near(pixel(r, "moved_right", 150, 62), 255, 255, 255));
  EXPECT_TRUE(near(pixel(r, "moved_right", 200, 62), 255, 0, 0));
}

TEST(ReferenceLabsProbe, OriginMovedToLowerLeftStaysThereAfterResize) {
  const RunResult r = run_glgrade(program("lab02/app4_patrat.c"));
  ASSERT_TRUE(r.report.is_object()) << describe(r);
  // Logical (10, 10) is near the lower-left corner in both sizes; the centre is background.
  EXPECT_TRUE(near(pixel(r, "initial", 6, 193), 255, 0, 0)) << pixel(r, "initial", 6, 193);
  EXPECT_TRUE(near(pixel(r, "wide", 8, 242), 255, 0, 0)) << pixel(r, "wide", 8, 242);
  EXPECT_TRUE(near(pixel(r, "initial", 290, 10), 255, 255, 255)) << pixel(r, "initial", 290, 10);
}

TEST(ReferenceLabsProbe, DepthTestDecidesWhichTriangleIsInFront) {
  const RunResult r = run_glgrade(program("lab07/app1_test_adancime.c"));
  ASSERT_TRUE(r.report.is_object()) << describe(r);
  // Logical (-60, 0) -> pixel (94, 150): red is nearer there; (60, 0) -> (206, 150): green is.
  // Without the depth test the triangle drawn last wins at both points.
  EXPECT_TRUE(near(pixel(r, "no_depth_red_first", 94, 150), 0, 255, 0));
  EXPECT_TRUE(near(pixel(r, "no_depth_red_first", 206, 150), 0, 255, 0));
  EXPECT_TRUE(near(pixel(r, "no_depth_green_first", 94, 150), 255, 0, 0));
  EXPECT_TRUE(near(pixel(r, "no_depth_green_first", 206, 150), 255, 0, 0));
  for (const char* c : {"depth_green_first", "depth_red_first"}) {
    EXPECT_TRUE(near(pixel(r, c, 94, 150), 255, 0, 0)) << c << " " << pixel(r, c, 94, 150);
    EXPECT_TRUE(near(pixel(r, c, 206, 150), 0, 255, 0)) << c << " " << pixel(r, c, 206, 150);
  }
}

TEST(ReferenceLabsProbe, CullFaceRemovesTheFrontThenTheBackRectangle) {
  const RunResult r = run_glgrade(program("lab07/app2_fete_eliminate.c"));
  ASSERT_TRUE(r.report.is_object()) << describe(r);
  // 400x250: left (CCW, red) rectangle centre at pixel (138, 125), right (CW, blue) at (262, 125).
  EXPECT_TRUE(near(pixel(r, "no_culling", 138, 125), 255, 0, 0));
  EXPECT_TRUE(near(pixel(r, "no_culling", 262, 125), 0, 0, 255));
  EXPECT_TRUE(near(pixel(r, "cull_front", 138, 125), 0, 0, 0));
  EXPECT_TRUE(near(pixel(r, "cull_front", 262, 125), 0, 0, 255));
  EXPECT_TRUE(near(pixel(r, "cull_back", 138, 125), 255, 0, 0));
  EXPECT_TRUE(near(pixel(r, "cull_back", 262, 125), 0, 0, 0));
  EXPECT_TRUE(near(pixel(r, "both_visible_culling", 138, 125), 255, 0, 0));
  EXPECT_TRUE(near(pixel(r, "both_visible_culling", 262, 125), 0, 0, 255));
}

TEST(ReferenceLabsProbe, AmestecBlendsRedAndGreenDifferentlyInEachOrder) {
  const RunResult r = run_glgrade(program("lab11/amestec.c"));
  ASSERT_TRUE(r.report.is_object()) << describe(r);
  // alpha 0.75 over black: one colour alone is 0.75 (191); the second over the first keeps
  // 0.25 * 0.75 = 0.1875 (48) of the first.
  EXPECT_TRUE(near(pixel(r, "initial", 125, 375), 48, 191, 0)) << pixel(r, "initial", 125, 375);
  EXPECT_TRUE(near(pixel(r, "initial", 375, 125), 191, 48, 0)) << pixel(r, "initial", 375, 125);
  EXPECT_TRUE(near(pixel(r, "initial", 125, 125), 191, 0, 0)) << pixel(r, "initial", 125, 125);
  EXPECT_TRUE(near(pixel(r, "initial", 375, 375), 0, 191, 0)) << pixel(r, "initial", 375, 375);
}

TEST(ReferenceLabsProbe, WindowWithoutAuxAlphaBlendsAsIfDestinationAlphaWereOne) {
  const RunResult r = run_glgrade(program("lab11/app1_amestec.c"));
  ASSERT_TRUE(r.report.is_object()) << describe(r);
  // AUX_RGBA is 0: without AUX_ALPHA the window has no alpha bits, so GL_DST_ALPHA reads 1.
  // pair 7 (GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA) then writes the source colour unscaled;
  // pair 8 (GL_SRC_ALPHA_SATURATE, GL_ONE) has f = min(As, 1 - Ad) = 0 and leaves black.
  EXPECT_TRUE(near(pixel(r, "pair_7", 125, 125), 255, 0, 0)) << pixel(r, "pair_7", 125, 125);
  EXPECT_TRUE(near(pixel(r, "pair_7", 125, 375), 0, 255, 0)) << pixel(r, "pair_7", 125, 375);
  EXPECT_TRUE(near(pixel(r, "pair_8", 125, 125), 0, 0, 0)) << pixel(r, "pair_8", 125, 125);
  // Both sides: pair 1 (GL_ONE, GL_ZERO) draws the last colour unblended whatever the alpha bits.
  EXPECT_TRUE(near(pixel(r, "pair_1", 375, 125), 255, 0, 0)) << pixel(r, "pair_1", 375, 125);
}

TEST(ReferenceLabsProbe, BmpTextureIsLoadedUprightAndInRgbOrder) {
  const RunResult r = run_glgrade(program("lab10/incarcare_textura.c"));
  ASSERT_TRUE(r.report.is_object()) << describe(r);
  // 400x200, x in [-5, 5], y in [-2.5, 2.5]; covor.bmp on x in [-2.1, -0.1], y in [-1, 1]:
  // its red square is at the bottom-left, its green bar near the top.
  EXPECT_TRUE(near(pixel(r, "initial", 131, 125), 220, 30, 30, 12))
      << pixel(r, "initial", 131, 125);
  EXPECT_TRUE(near(pixel(r, "initial", 132, 75), 30, 200, 60, 12)) << pixel(r, "initial", 132, 75);
  // marmura.bmp on x in [0.1, 2.1]: magenta block at its top-right corner only.
  EXPECT_TRUE(near(pixel(r, "initial", 279, 65), 230, 0, 230, 12)) << pixel(r, "initial", 279, 65);
  EXPECT_FALSE(near(pixel(r, "initial", 279, 135), 230, 0, 230, 40))
      << pixel(r, "initial", 279, 135);
}

TEST(ReferenceLabsProbe, StencilKeepsTheBlueSphereInsideTheDiamond) {
  const RunResult r = run_glgrade(program("redbook/stencil.c"));
  ASSERT_TRUE(r.report.is_object()) << describe(r);
  const Rgb c = pixel(r, "initial", 200, 200);
  EXPECT_GT(c.b, c.r + 40) << c;
  EXPECT_GT(c.b, c.g + 40) << c;
  // Near the window corner, outside the diamond and outside the tori: background.
  EXPECT_TRUE(near(pixel(r, "initial", 5, 5), 0, 0, 0)) << pixel(r, "initial", 5, 5);
}

TEST(ReferenceLabsProbe, IdleAnimationStopsWhenTheIdleFunctionIsCleared) {
  const RunResult r = run_glgrade(program("redbook/double.c"));
  ASSERT_TRUE(r.report.is_object()) << describe(r);
  EXPECT_NE(capture_sha(r, "initial"), capture_sha(r, "spin_20"));
  EXPECT_EQ(capture_sha(r, "spin_20"), capture_sha(r, "stopped"));
  EXPECT_NE(capture_sha(r, "stopped"), capture_sha(r, "spin_30"));
}

TEST(ReferenceLabsProbe, SleepLoopInDisplayAnimatesInVirtualTime) {
  const RunResult r = run_glgrade(program("lab07/app3_cub_sleep.c"));
  ASSERT_TRUE(r.report.is_object()) << describe(r);
  const std::string a = capture_sha(r, "t700"), b = capture_sha(r, "t1400"),
                    c = capture_sha(r, "t3500");
  EXPECT_NE(a, b);
  EXPECT_NE(b, c);
  EXPECT_NE(a, c);
  // `settle` waits for the loop's end whatever its length: 501 frames of Sleep(70).
  EXPECT_NE(capture_sha(r, "last"), c);
  for (const auto& cap : r.report["captures"])
    if (cap.value("name", "") == "last") EXPECT_EQ(cap.value("virtual_ms", 0.0), 501 * 70.0);
}

TEST(ReferenceLabsProbe, ColourKeysMakeTheConeRedAndWrapTheSpheresBlue) {
  const RunResult r = run_glgrade(program("lab09/app4_cone_colormat.c"));
  ASSERT_TRUE(r.report.is_object()) << describe(r);
  // 500x500, x and y in [-2.5, 2.5]: the cone's axis at x = -0.75 (pixel 175), the sphere's
  // centre at (0.75, 0) (pixel (325, 250)); probes on the lit sides, off the highlights.
  const Rgb grey = pixel(r, "initial", 175, 250), red = pixel(r, "cone_red", 175, 250);
  EXPECT_LT(std::abs(grey.r - grey.g), 10) << grey;
  EXPECT_GT(red.r, red.g + 40) << "0.5 + 5 x 0.1 is red at full, not wrapped to 0: " << red;
  EXPECT_GT(red.r, red.b + 40) << red;
  const Rgb blue = pixel(r, "cone_red", 310, 230);
  const Rgb wrapped = pixel(r, "sphere_blue_wrapped", 310, 230);
  EXPECT_GT(blue.b, blue.r + 60) << blue;
  EXPECT_LT(wrapped.b, wrapped.r + 10) << "three presses past 0.8 wrap blue to 0: " << wrapped;
}

TEST(ReferenceLabsProbe, ColormatRedKeyAddsRedToTheGreySphere) {
  const RunResult r = run_glgrade(program("lab09/colormat.c"));
  ASSERT_TRUE(r.report.is_object()) << describe(r);
  // 500x500, [-1.5, 1.5]: world (0.06, 0.12) is on the sphere's lit side, off the highlight.
  const Rgb grey = pixel(r, "initial", 260, 230), red = pixel(r, "more_red", 260, 230);
  EXPECT_LT(std::abs(grey.r - grey.b), 10) << grey;
  EXPECT_GT(red.r, red.g + 40) << red;
  EXPECT_GT(red.r, red.b + 40) << red;
}

TEST(ReferenceLabsProbe, ClickSwapsTheTransparentCubeAndTheSphereAndBack) {
  const RunResult r = run_glgrade(program("lab11/app2_transparenta.c"));
  ASSERT_TRUE(r.report.is_object()) << describe(r);
  EXPECT_NE(capture_sha(r, "front"), capture_sha(r, "from_behind"));
  EXPECT_EQ(capture_sha(r, "front"), capture_sha(r, "front_again"));
}

}  // namespace

namespace {

TEST(ReferenceLabsTrace, CircleRecordsEachPrimitiveModeAfterItsKeyPress) {
  const RunResult r = run_glgrade(program("lab03/app1_cerc.c"));
  ASSERT_TRUE(r.report.is_object()) << describe(r);
  // Per-capture traces are cumulative: POINTS first, LINE_LOOP after one SPACE, POLYGON after two.
  std::map<std::string, json> modes;
  for (const auto& c : r.report["captures"]) modes[c.value("name", "")] = c["trace"]["begin_modes"];
  EXPECT_FALSE(modes["points"].contains("GL_LINE_LOOP")) << modes["points"];
  EXPECT_TRUE(modes["line_loop"].contains("GL_LINE_LOOP")) << modes["line_loop"];
  EXPECT_FALSE(modes["line_loop"].contains("GL_POLYGON")) << modes["line_loop"];
  EXPECT_TRUE(modes["polygon"].contains("GL_POLYGON")) << modes["polygon"];
}

TEST(ReferenceLabsTrace, QuadricsProgramCallsEachGluShapeItDraws) {
  const RunResult r = run_glgrade(program("lab04/app2_cvadrice.c"));
  ASSERT_TRUE(r.report.is_object()) << describe(r);
  // Each display draws 7 cylinders (2 plain, 5 as prisms and pyramids), 5 discs, 2 partial
  // discs and 1 sphere; traces are cumulative, so a capture after frame N has N times that.
  ASSERT_EQ(r.report["captures"].size(), 2u) << describe(r);
  for (const auto& c : r.report["captures"]) {
    const int frames = c.value("frame", 0);
    const json& calls = c["trace"]["calls"];
    EXPECT_EQ(calls.value("gluCylinder", 0), 7 * frames) << c["name"] << calls;
    EXPECT_EQ(calls.value("gluDisk", 0), 5 * frames) << c["name"] << calls;
    EXPECT_EQ(calls.value("gluPartialDisk", 0), 2 * frames) << c["name"] << calls;
    EXPECT_EQ(calls.value("gluSphere", 0), 1 * frames) << c["name"] << calls;
  }
  EXPECT_EQ(r.report["captures"][1].value("frame", 0), 2) << "the resize redrew once";
  const json& calls = r.report["trace"]["calls"];
  EXPECT_EQ(calls.value("gluNewQuadric", 0), 1) << calls;
  EXPECT_EQ(calls.value("glBegin", 0), 0) << "the quadrics program has no glBegin of its own";
}

}  // namespace

namespace {

// Every capture of every reference program on one labelled sheet, kept in the build folder as
// tests/labs/reference_captures.png: looking at it is how a capture that does not show what its
// name says gets noticed (lab09/app4_cone_colormat.c's "cone_red" was a cyan cone). Missing
// captures are crossed out on the sheet and fail here.
TEST(ReferenceLabsContactSheet, ShowsEveryCaptureOfEveryProgramLabelled) {
  const std::vector<Program> programs = discover();
  ASSERT_FALSE(programs.empty());
  std::vector<std::vector<glgrade::testing::Tile>> per_program(programs.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i; (i = next++) < programs.size();) {
      const RunResult r = run_glgrade(programs[i], "", "_sheet");
      for (const std::string& name : script_captures(read_json(programs[i].script)))
        per_program[i].push_back(
            {programs[i].rel, name, cv::imread(capture_file(r, name).string(), cv::IMREAD_COLOR)});
    }
  };
  std::thread helper(work);
  work();
  helper.join();
  std::vector<glgrade::testing::Tile> tiles;
  for (auto& t : per_program) tiles.insert(tiles.end(), t.begin(), t.end());
  for (const auto& t : tiles) EXPECT_FALSE(t.image.empty()) << t.title << ": " << t.caption;
  const cv::Mat sheet = glgrade::testing::contact_sheet(tiles);
  ASSERT_TRUE(cv::imwrite(CONTACT_SHEET_PNG, sheet)) << CONTACT_SHEET_PNG;
  EXPECT_EQ(cv::imread(CONTACT_SHEET_PNG).size(), sheet.size());
  std::cout << "contact sheet: " << CONTACT_SHEET_PNG << " (" << tiles.size() << " captures of "
            << programs.size() << " programs)\n";
}

TEST(ContactSheet, EachLabStartsARowAndEveryTileIsInItsCellWithItsLabel) {
  auto solid = [](int r, int g, int b) { return cv::Mat(40, 80, CV_8UC3, cv::Scalar(b, g, r)); };
  const std::vector<glgrade::testing::Tile> tiles = {{"lab02/a.c", "one", solid(255, 0, 0)},
                                                     {"lab02/a.c", "two", solid(0, 255, 0)},
                                                     {"lab03/b.c", "three", solid(0, 0, 255)},
                                                     {"lab03/b.c", "gone", cv::Mat()}};
  glgrade::testing::SheetLayout l;
  l.cell = 100;
  l.columns = 3;
  const cv::Mat s = glgrade::testing::contact_sheet(tiles, l);
  ASSERT_EQ(s.cols, 300);
  ASSERT_EQ(s.rows, 2 * (100 + l.label_px));  // lab03 starts the second row
  auto at = [&](int x, int y) {
    const auto v = s.at<cv::Vec3b>(y, x);
    return Rgb{v[2], v[1], v[0]};
  };
  EXPECT_TRUE(near(at(50, 50), 255, 0, 0, 0)) << at(50, 50);  // scaled, centred
  EXPECT_TRUE(near(at(150, 50), 0, 255, 0, 0)) << at(150, 50);
  EXPECT_TRUE(near(at(50, 130 + 50), 0, 0, 255, 0)) << at(50, 130 + 50);
  EXPECT_TRUE(near(at(250, 50), 96, 96, 96, 0)) << "the third cell of lab02's row is empty";
  EXPECT_TRUE(near(at(150, 180), 255, 0, 0, 40)) << "the missing capture is crossed out in red";
  int label = 0;  // white text under the first cell
  for (int y = 100; y < 130; ++y)
    for (int x = 0; x < 100; ++x) label += at(x, y).r > 200 && at(x, y).g > 200;
  EXPECT_GT(label, 20);
}

}  // namespace
