#include "harness/compare/cli.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "common/read_file.h"
#include "harness/compare/compare.h"
#include "harness/compare/evidence_io.h"
#include "harness/compare/image_io.h"
#include "harness/compare/report.h"

namespace glgrade::compare {
namespace {

// Settings are a few hundred bytes; the cap only keeps a wrong path from being read whole.
constexpr size_t kMaxSettingsBytes = 1 << 20;

}  // namespace

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  // The same parser as every other glgrade command (cli/commands.h).
  CLI::App app{"Compares a submitted frame with the reference and prints the result as JSON.",
               "glgrade compare"};
  std::vector<std::string> positional;
  std::string settings_path, out_dir;
  app.add_option("REF.png SUB.png", positional, "the reference frame, then the submitted one")
      ->expected(2)
      ->required();
  app.add_option("--settings", settings_path,
                 "comparison settings (docs/compare.md); a relative \"mask\" path is taken "
                 "relative to the settings file");
  app.add_option("--out", out_dir,
                 "write evidence images (diff, FLIP heatmap, side-by-side) to this folder");
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 pops from the back
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    return app.exit(e, out, err) == 0 ? 0 : 2;
  }
  try {
    Settings settings;
    cv::Mat care;
    if (!settings_path.empty()) {
      settings = parse_settings(read_file(settings_path, kMaxSettingsBytes));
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
  } catch (const FileError& e) {
    err << "glgrade compare: cannot read the settings: " << e.what() << "\n";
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
