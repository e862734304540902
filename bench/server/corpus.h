// The programs a deadline burst hands in: every rubric's reference solution and the variants it
// lists (rubrics/), some broken on purpose (a compile error, a program that never returns from
// its start, one that crashes), each made distinct by a comment so that the service's reuse of
// an identical submission's grade does not hide the work.
#pragma once

#include <string>
#include <vector>

namespace glgrade::bench {

struct Program {
  std::string assignment;  // lab02/app1
  std::string name;        // as handed in: the rubric's file name, with the program's extension
  std::string content;
  std::string source;  // the file it came from, relative to the repository
  bool scene = false;  // a VRML lab (nothing to compile)
};

// What a submission is meant to be, to count the verdicts against.
enum class Kind { as_is, compile_error, loops, crashes };
const char* kind_name(Kind k);

struct Submission {
  Program program;
  Kind kind = Kind::as_is;
};

// Every reference and variant of the rubrics under `rubrics_dir` (throws on a rubric it cannot
// read).
std::vector<Program> load_programs(const std::string& rubrics_dir);

struct BurstShape {
  int n = 1000;
  double compile_errors = 0.05;
  double loops = 0.01;
  double crashes = 0.01;
  bool identical = false;   // every submission the same file (lab02/app1's reference), no comment
  bool references = false;  // each assignment's reference once (fills the reference cache)
  unsigned seed = 12;
};

// n submissions drawn from `programs` (deterministic for a seed), the broken ones made from C
// programs that call auxMainLoop.
std::vector<Submission> make_burst(const std::vector<Program>& programs, const BurstShape& shape);

}  // namespace glgrade::bench
