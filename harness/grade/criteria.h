// One function per criterion kind, each a pure function of the criterion and what the runs gave.
// They fill points, status, feedback (what was observed, with figures), figures and evidence;
// grade.cpp adds the rubric's own feedback and the pitfalls to a lost criterion.
#pragma once

#include <opencv2/core.hpp>

#include "harness/grade/conditions.h"
#include "harness/grade/grade.h"

namespace glgrade::grade {

// A frame of the submission (or reference) with the file it came from, if any.
struct Frame {
  cv::Mat image;
  std::string file;
};

// Evidence: the two frames, and where they differ the difference picture and the strip of all
// three (of an identical pair too with `all_evidence`).
void grade_image(const ImageSpec& spec, const Frame& reference, const Frame& submission,
                 const cv::Mat& mask, CriterionResult& out, bool all_evidence = false);

// `frames`: the submission's captures by name; `context`: what the script did between the two
// captures, in words ("pressing UP 3 times"), empty if nothing or not known.
void grade_behaviour(const BehaviourSpec& spec, const std::map<std::string, Frame>& frames,
                     const Text& context, CriterionResult& out);

// What a scenario's script does between two of its captures, in words; empty when they are in
// different scenarios or nothing happens between them.
Text steps_between(const Rubric& rubric, const std::string& from, const std::string& to);

void grade_trace(const TraceSpec& spec, const TraceView& view, CriterionResult& out);

// Points for a fraction of the criterion, to the hundredth.
double points_for(double fraction, double max_points);

}  // namespace glgrade::grade
