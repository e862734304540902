#include "http.h"

#include <cmath>
#include <ctime>

namespace glgrade::server {

const char* error_code(int status) {
  switch (status) {
    case 400:
      return "bad_request";
    case 401:
      return "unauthenticated";
    case 403:
      return "forbidden";
    case 404:
      return "not_found";
    case 405:
      return "method_not_allowed";
    case 408:
      return "timeout";
    case 409:
      return "conflict";
    case 413:
      return "too_large";
    case 414:
      return "too_large";
    case 415:
      return "unsupported_media_type";
    case 422:
      return "invalid";
    case 429:
      return "rate_limited";
    case 503:
      return "unavailable";
    default:
      return status >= 500 ? "internal" : "bad_request";
  }
}

void send_json(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(body.dump(-1, ' ', false, json::error_handler_t::replace),
                  "application/json; charset=utf-8");
}

void send_error(httplib::Response& res, const ApiError& e) {
  json err = {{"status", e.status}, {"code", error_code(e.status)}, {"message", e.message}};
  for (auto& [k, v] : e.extra.items()) err[k] = v;
  if (e.retry_after > 0) res.set_header("Retry-After", std::to_string(e.retry_after));
  if (e.status == 401) res.set_header("WWW-Authenticate", "Bearer");
  send_json(res, e.status, {{"error", err}});
}

namespace {
// Deepest nesting of arrays/objects, scanning the text without parsing it: a 10 MB "[[[[..."
// is refused before the parser sees it.
int nesting(const std::string& s, int limit) {
  int depth = 0, max = 0;
  bool in_string = false, escaped = false;
  for (char c : s) {
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"')
      in_string = true;
    else if (c == '[' || c == '{') {
      if (++depth > max) max = depth;
      if (max > limit) return max;
    } else if (c == ']' || c == '}')
      --depth;
  }
  return max;
}
}  // namespace

json read_json(const httplib::Request& req, size_t max_bytes, int max_depth) {
  const std::string type = req.get_header_value("Content-Type");
  if (!type.empty() && type.find("json") == std::string::npos &&
      type.find("x-www-form-urlencoded") == std::string::npos)  // curl -d sends this
    fail(415, "the body must be JSON (Content-Type: application/json), not " + type.substr(0, 60));
  if (req.body.size() > max_bytes)
    fail(413, "a JSON body here has at most " + std::to_string(max_bytes) + " bytes");
  if (nesting(req.body, max_depth) > max_depth)
    fail(400, "the JSON body is nested deeper than " + std::to_string(max_depth) + " levels");
  try {
    json j = json::parse(req.body);
    if (!j.is_object()) fail(400, "the JSON body must be an object");
    return j;
  } catch (const json::parse_error& e) {
    fail(400, std::string("the body is not valid JSON: ") + e.what());
  }
}

std::string str_field(const json& body, const char* key, bool required) {
  auto it = body.find(key);
  if (it == body.end() || it->is_null()) {
    if (required) fail(400, std::string("\"") + key + "\" is missing");
    return "";
  }
  if (!it->is_string()) fail(400, std::string("\"") + key + "\" must be a string");
  return it->get<std::string>();
}

std::string iso8601(int64_t ms) {
  const std::time_t t = static_cast<std::time_t>(ms / 1000);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::optional<int64_t> parse_iso8601(const std::string& s) {
  std::tm tm{};
  int y, mo, d, h, mi, sec = 0;
  char rest[16] = {0};
  const int n =
      std::sscanf(s.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%15s", &y, &mo, &d, &h, &mi, &sec, rest);
  if (n < 6 || mo < 1 || mo > 12 || d < 1 || d > 31 || h > 23 || mi > 59 || sec > 60)
    return std::nullopt;
  tm.tm_year = y - 1900;
  tm.tm_mon = mo - 1;
  tm.tm_mday = d;
  tm.tm_hour = h;
  tm.tm_min = mi;
  tm.tm_sec = sec;
  int64_t t = timegm(&tm);
  std::string r = rest;
  if (!r.empty() && r[0] == '.') {  // fractions of a second are dropped
    const size_t end = r.find_first_not_of("0123456789", 1);
    r = end == std::string::npos ? "" : r.substr(end);
  }
  if (r.empty() || r == "Z") return t * 1000;
  int oh = 0, om = 0;
  if ((r[0] == '+' || r[0] == '-') && std::sscanf(r.c_str() + 1, "%2d:%2d", &oh, &om) == 2) {
    const int64_t off = (oh * 60 + om) * 60;
    return (r[0] == '+' ? t - off : t + off) * 1000;
  }
  return std::nullopt;
}

json time_or_null(const std::optional<int64_t>& ms) {
  return ms ? json(iso8601(*ms)) : json(nullptr);
}

std::string percent_decode(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

bool RateLimiter::take(const std::string& key, int* retry_after) {
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(mu_);
  if (buckets_.size() > 100000) buckets_.clear();  // bounded: forgetting is the lenient side
  auto [it, fresh] = buckets_.try_emplace(key, Bucket{burst_, now});
  Bucket& b = it->second;
  if (!fresh) {
    b.tokens =
        std::min(burst_, b.tokens + std::chrono::duration<double>(now - b.at).count() * rate_);
    b.at = now;
  }
  if (b.tokens >= 1) {
    b.tokens -= 1;
    return true;
  }
  if (retry_after) *retry_after = std::max(1, static_cast<int>(std::ceil((1 - b.tokens) / rate_)));
  return false;
}

}  // namespace glgrade::server
