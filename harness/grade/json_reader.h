// Reading a rubric's JSON with the key path of every value at hand, so that a mistake is reported
// as `lab07/app3.json: criteria[2].capture: no scenario captures "rotated"` and not as a bare
// type error. A Node is a value plus its path; every read checks the type and names the path.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace glgrade::grade {

// A rubric that cannot be used; what() is "FILE: PATH: why".
struct RubricError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

class Node {
 public:
  Node(const nlohmann::json& value, std::string file, std::string path = "")
      : v_(&value), file_(std::move(file)), path_(std::move(path)) {}

  const nlohmann::json& json() const { return *v_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& why) const;

  bool has(const char* key) const;
  Node operator[](const char* key) const;  // required member of an object
  std::optional<Node> get(const char* key) const;
  Node at(std::size_t i) const;
  std::vector<Node> items() const;  // of an array
  // The members of an object, each under its key's path.
  std::vector<std::pair<std::string, Node>> members() const;

  void expect_object() const;
  // An object whose keys are all in `known` (typos are errors, not silently ignored).
  void expect_keys(const std::set<std::string>& known) const;

  std::string str() const;
  // A string matching [a-z0-9_-]+ (identifiers of criteria, scenarios, captures' rubric names).
  std::string id() const;
  bool boolean() const;
  double number(double lo, double hi) const;
  int integer(int lo, int hi) const;
  std::vector<std::string> strings() const;  // an array of strings, or one string

  std::string str_or(const char* key, const std::string& dflt) const;
  double number_or(const char* key, double dflt, double lo, double hi) const;
  int integer_or(const char* key, int dflt, int lo, int hi) const;
  bool boolean_or(const char* key, bool dflt) const;

 private:
  std::string child(const std::string& key) const;
  const nlohmann::json* v_;
  std::string file_, path_;
};

}  // namespace glgrade::grade
