#include "harness/compare/cli.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "harness/compare/compare.h"
#include "harness/compare/evidence_io.h"
#include "harness/compare/image_io.h"
#include "harness/compare/report.h"

namespace glgrade::compare {
namespace {

constexpr const char* kUsage =
    "usage: glgrade compare REF.png SUB.png [--settings S.json] [--out DIR]\n"
    "  Compares a submitted frame with the reference and prints the result as JSON.\n"
    "  --settings S.json  comparison settings (see docs/compare.md); a relative \"mask\"\n"
    "                     path is taken relative to the settings file\n"
    "  --out DIR          write evidence images (diff, FLIP heatmap, side-by-side) to DIR\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("cannot read settings file '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    std::vector<std::string> positional;
    std::string settings_path, out_dir;
    for (size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto value = [&](const std::string& flag) -> std::string {
        if (a.size() > flag.size() && a.compare(0, flag.size() + 1, flag + "=") == 0) {
          return a.substr(flag.size() + 1);
        }
        if (i + 1 >= args.size()) throw UsageError("option " + flag + " needs a value");
        return args[++i];
      };
      if (a == "-h" || a == "--help") {
        out << kUsage;
        return 0;
      } else if (a == "--settings" || a.rfind("--settings=", 0) == 0) {
        settings_path = value("--settings");
      } else if (a == "--out" || a.rfind("--out=", 0) == 0) {
        out_dir = value("--out");
      } else if (a.size() > 1 && a[0] == '-') {
        throw UsageError("unknown option '" + a + "'");
      } else {
        positional.push_back(a);
      }
    }
    if (positional.size() != 2) throw UsageError("expected REF.png and SUB.png");

    Settings settings;
    cv::Mat care;
    if (!settings_path.empty()) {
      settings = parse_settings(read_file(settings_path));
      if (!settings.mask.empty()) {
        std::filesystem::path mask = settings.mask;
        if (mask.is_relative()) mask = std::filesystem::path(settings_path).parent_path() / mask;
        care = load_rgba8(mask.string());
      }
    }
    settings.evidence = !out_dir.empty();
    const cv::Mat ref = load_rgba8(positional[0]);
    const cv::Mat sub = load_rgba8(positional[1]);
    const Comparison c = compare_images(ref, sub, settings, care);
    std::map<std::string, std::string> paths;
    if (!out_dir.empty()) paths = write_evidence(out_dir, c.evidence);
    out << to_json(c.result, paths).dump(2) << "\n";
    return 0;
  } catch (const UsageError& e) {
    err << "glgrade compare: " << e.what() << "\n" << kUsage;
  } catch (const SettingsError& e) {
    err << "glgrade compare: " << e.what() << "\n";
  } catch (const ImageError& e) {
    err << "glgrade compare: " << e.what() << "\n";
  } catch (const std::exception& e) {
    err << "glgrade compare: error: " << e.what() << "\n";
  }
  return 2;
}

int cli_main(int argc, char** argv) {
  std::vector<std::string> args(argv + std::min(argc, 1), argv + argc);
  return run_cli(args, std::cout, std::cerr);
}

}  // namespace glgrade::compare
