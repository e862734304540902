// Image criteria: the submission's capture against the reference's capture of the same scenario,
// through the frame comparison (harness/compare), with partial credit from the rubric's curve.
#include <algorithm>

#include "harness/compare/compare.h"
#include "harness/compare/report.h"
#include "harness/grade/criteria.h"

namespace glgrade::grade {

namespace {

double metric(const compare::Result& r, const std::string& name) {
  if (name == "mismatch_ratio") return r.mismatch_ratio;
  if (name == "aligned_mismatch_ratio") return r.aligned_mismatch_ratio;
  if (name == "ssim") return r.ssim;
  if (name == "flip_mean") return r.flip_mean;
  return r.iou;
}

// A frame that fails the comparison's gates never gets the whole criterion, whatever the curve
// says: full marks mean "matches the reference".
constexpr double kMaxPartial = 0.9;

}  // namespace

double points_for(double fraction, double max_points) {
  fraction = std::clamp(fraction, 0.0, 1.0);
  return std::round(fraction * max_points * 100.0) / 100.0;
}

void grade_image(const ImageSpec& spec, const Frame& reference, const Frame& submission,
                 const cv::Mat& mask, CriterionResult& out, bool all_evidence) {
  // The page shows no heatmap; a difference picture of nothing shows nothing either.
  const compare::Comparison c = compare::compare_images(
      reference.image, submission.image, spec.settings, mask,
      {.heatmap = false, .of_identical = all_evidence});
  const compare::Result& r = c.result;
  out.figures = compare::to_json(r);
  out.figures.erase("summary");  // said in the feedback
  const bool match = r.status == compare::Status::kIdentical || r.status == compare::Status::kMatch;
  double fraction = match ? 1.0 : 0.0;
  if (!match && r.status != compare::Status::kSizeMismatch && spec.partial) {
    fraction = std::min(kMaxPartial, spec.partial->at(metric(r, spec.partial->metric)));
    out.figures["partial"] = {{"metric", spec.partial->metric},
                              {"value", metric(r, spec.partial->metric)},
                              {"fraction", fraction}};
  }
  out.points = points_for(fraction, out.max_points);
  out.status = match ? Status::passed : out.points > 0 ? Status::partial : Status::failed;
  const Text said{compare::summary(r, compare::Language::kRomanian),
                  compare::summary(r, compare::Language::kEnglish)};
  out.feedback = Text{"Captura `" + spec.capture + "`: ", "Capture `" + spec.capture + "`: "};
  out.feedback = {out.feedback.ro + said.ro + ".", out.feedback.en + said.en + "."};

  out.evidence.push_back({"reference", reference.file.empty() ? reference.image : cv::Mat(),
                          reference.file});
  out.evidence.push_back({"submission", submission.file.empty() ? submission.image : cv::Mat(),
                          submission.file});
  if (!c.evidence.diff.empty()) out.evidence.push_back({"diff", c.evidence.diff, ""});
  if (!c.evidence.side_by_side.empty())
    out.evidence.push_back({"strip", c.evidence.side_by_side, ""});
}

}  // namespace glgrade::grade
