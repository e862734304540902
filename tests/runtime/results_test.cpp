// The host reads the results channel without trusting it.
#include "run/results.h"

#include <gtest/gtest.h>

#include "protocol/channel.h"
#include "run/report.h"

namespace glgrade::run {
namespace {

using nlohmann::json;

std::string message(const json& h, const std::string& payload = "") {
  json hh = h;
  if (!payload.empty()) hh["payload_bytes"] = payload.size();
  std::string s = hh.dump();
  uint32_t n = static_cast<uint32_t>(s.size());
  std::string out = {static_cast<char>(n), static_cast<char>(n >> 8), static_cast<char>(n >> 16),
                     static_cast<char>(n >> 24)};
  return out + s + payload;
}

std::string frame(const char* name, int w, int h) {
  return message({{"type", "frame"}, {"name", name}, {"width", w}, {"height", h}},
                 std::string(static_cast<size_t>(w) * h * 4, '\x7f'));
}

TEST(ResultsTest, FramesAndMessagesAreRead) {
  Results r = parse_results(message({{"type", "window"}, {"title", "t"}}) + frame("a", 2, 3) +
                            message({{"type", "log"}, {"message", "m"}}) +
                            message({{"type", "script_done"}}));
  EXPECT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.frames.size(), 1u);
  EXPECT_EQ(r.frames[0].rgba.size(), 24u);
  EXPECT_EQ(r.logs, std::vector<std::string>{"m"});
  EXPECT_TRUE(r.script_done.has_value());
}

TEST(ResultsTest, CompileStatusCountsOnlyAsTheFirstMessage) {
  // The runner reports its tcc compile before any of the student's code runs; a "compiled" the
  // program writes later cannot turn a failed compile into a run.
  Results first = parse_results(message({{"type", "compile_failed"}, {"diagnostics", "d"}}) +
                                message({{"type", "compiled"}}));
  ASSERT_TRUE(first.compile.has_value());
  EXPECT_EQ(first.compile->value("type", ""), "compile_failed");
  Results later = parse_results(message({{"type", "window"}}) + message({{"type", "compiled"}}));
  EXPECT_FALSE(later.compile.has_value());
  EXPECT_TRUE(later.error.empty()) << later.error;
}

TEST(ResultsTest, ATruncatedStreamKeepsTheFramesBeforeIt) {
  std::string s = frame("a", 2, 2) + frame("b", 2, 2);
  Results r = parse_results(s.substr(0, s.size() - 5));
  EXPECT_EQ(r.frames.size(), 1u);
  EXPECT_NE(r.error.find("truncated"), std::string::npos);
}

TEST(ResultsTest, AFrameWhosePayloadDisagreesWithItsSizeIsRefused) {
  Results r = parse_results(message({{"type", "frame"}, {"name", "x"}, {"width", 2}, {"height", 2}},
                                    std::string(15, 'x')));
  EXPECT_TRUE(r.frames.empty());
  EXPECT_NE(r.error.find("bad size"), std::string::npos);
}

TEST(ResultsTest, OversizedDimensionsAndHeadersAreRefused) {
  EXPECT_NE(parse_results(frame("big", 4097, 1)).error, "");
  EXPECT_TRUE(parse_results(frame("edge", 4096, 1)).error.empty());
  std::string huge = "\xff\xff\xff\x7f";
  EXPECT_NE(parse_results(huge).error.find("too long"), std::string::npos);
}

TEST(ResultsTest, FieldsOfTheWrongTypeEndTheParseWithoutThrowing) {
  Results r =
      parse_results(frame("ok", 1, 1) + message({{"type", "frame"}, {"name", 5}, {"width", "w"}}));
  EXPECT_EQ(r.frames.size(), 1u);
  EXPECT_NE(r.error, "");
  EXPECT_NE(parse_results(message({{"type", "nonsense"}})).error.find("unknown"),
            std::string::npos);
}

// What the host fails to do is never the program's fault, and never "ok": a capture listed
// with its digest but no file would be graded as if it were there.
TEST(ReportTest, ACaptureTheHostCannotWriteIsAnInternalError) {
  const Results res = parse_results(frame("initial", 2, 2) + message({{"type", "script_done"}}));
  ASSERT_EQ(res.frames.size(), 1u);
  sandbox::Result r;  // the sandbox's account: the program finished cleanly
  r.verdict = sandbox::Verdict::ok;
  r.exit_code = 0;
  json j;
  report_run(j, r, res, testing::TempDir() + "/no such folder/out");
  EXPECT_EQ(j["verdict"], "internal_error") << j.dump();
  EXPECT_NE(j["verdict_detail"].get<std::string>().find("initial.png"), std::string::npos)
      << j["verdict_detail"];
  EXPECT_EQ(j["outcome"], "finished");
}

TEST(ReportTest, ACaptureWrittenIsOk) {
  const Results res = parse_results(frame("initial", 2, 2) + message({{"type", "script_done"}}));
  sandbox::Result r;
  r.verdict = sandbox::Verdict::ok;
  r.exit_code = 0;
  json j;
  report_run(j, r, res, testing::TempDir());
  EXPECT_EQ(j["verdict"], "ok") << j.dump();
  EXPECT_FALSE(j.contains("host_errors"));
}

}  // namespace
}  // namespace glgrade::run
