#include "json_reader.h"

#include <cctype>
#include <cmath>

namespace glgrade::grade {

using nlohmann::json;

namespace {
std::string type_of(const json& v) { return v.type_name(); }

// A short quote of a value for messages: rubrics are ours, but a 10 kB string still helps no one.
std::string quote(const json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}
}  // namespace

void Node::fail(const std::string& why) const {
  throw RubricError(file_ + ": " + (path_.empty() ? std::string("(top)") : path_) + ": " + why);
}

std::string Node::child(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool Node::has(const char* key) const { return v_->is_object() && v_->contains(key); }

Node Node::operator[](const char* key) const {
  expect_object();
  auto it = v_->find(key);
  if (it == v_->end()) fail(std::string("missing \"") + key + "\"");
  return Node(*it, file_, child(key));
}

std::optional<Node> Node::get(const char* key) const {
  expect_object();
  auto it = v_->find(key);
  if (it == v_->end() || it->is_null()) return std::nullopt;
  return Node(*it, file_, child(key));
}

Node Node::at(std::size_t i) const {
  return Node((*v_)[i], file_, path_ + "[" + std::to_string(i) + "]");
}

std::vector<Node> Node::items() const {
  if (!v_->is_array()) fail("expected an array, found " + type_of(*v_));
  std::vector<Node> out;
  for (std::size_t i = 0; i < v_->size(); ++i) out.push_back(at(i));
  return out;
}

std::vector<std::pair<std::string, Node>> Node::members() const {
  expect_object();
  std::vector<std::pair<std::string, Node>> out;
  for (auto it = v_->begin(); it != v_->end(); ++it)
    out.emplace_back(it.key(), Node(it.value(), file_, child(it.key())));
  return out;
}

void Node::expect_object() const {
  if (!v_->is_object()) fail("expected an object, found " + type_of(*v_));
}

void Node::expect_keys(const std::set<std::string>& known) const {
  expect_object();
  for (auto it = v_->begin(); it != v_->end(); ++it) {
    if (known.count(it.key())) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    Node(it.value(), file_, child(it.key())).fail("unknown key (known here: " + list + ")");
  }
}

std::string Node::str() const {
  if (!v_->is_string()) fail("expected a string, found " + type_of(*v_));
  return v_->get<std::string>();
}

std::string Node::id() const {
  std::string s = str();
  if (s.empty() || s.size() > 64) fail("expected a name of 1 to 64 characters");
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      fail("\"" + s + "\": a name may hold only letters, digits, '_', '-' and '.'");
  return s;
}

bool Node::boolean() const {
  if (!v_->is_boolean()) fail("expected true or false, found " + type_of(*v_));
  return v_->get<bool>();
}

double Node::number(double lo, double hi) const {
  if (!v_->is_number()) fail("expected a number, found " + type_of(*v_));
  const double d = v_->get<double>();
  if (!(d >= lo && d <= hi))
    fail(quote(*v_) + " is outside [" + nlohmann::json(lo).dump() + ", " + nlohmann::json(hi).dump() + "]");
  return d;
}

int Node::integer(int lo, int hi) const {
  if (!v_->is_number_integer() && !v_->is_number_unsigned())
    fail("expected a whole number, found " + quote(*v_));
  const long long n = v_->get<long long>();
  if (n < lo || n > hi)
    fail(std::to_string(n) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
         "]");
  return static_cast<int>(n);
}

std::vector<std::string> Node::strings() const {
  if (v_->is_string()) return {str()};
  std::vector<std::string> out;
  for (const Node& n : items()) out.push_back(n.str());
  return out;
}

std::string Node::str_or(const char* key, const std::string& dflt) const {
  auto n = get(key);
  return n ? n->str() : dflt;
}
double Node::number_or(const char* key, double dflt, double lo, double hi) const {
  auto n = get(key);
  return n ? n->number(lo, hi) : dflt;
}
int Node::integer_or(const char* key, int dflt, int lo, int hi) const {
  auto n = get(key);
  return n ? n->integer(lo, hi) : dflt;
}
bool Node::boolean_or(const char* key, bool dflt) const {
  auto n = get(key);
  return n ? n->boolean() : dflt;
}

}  // namespace glgrade::grade
