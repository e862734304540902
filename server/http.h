// What every endpoint shares: errors as JSON with a status and a message (ApiError, thrown by
// handlers and turned into a response in one place), JSON bodies read with bounds on size and
// depth, times in ISO 8601, and a token-bucket rate limiter.
#pragma once

#include <httplib.h>

#include <chrono>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace glgrade::server {

using nlohmann::json;

struct ApiError {
  int status = 400;
  std::string message;
  json extra = json::object();  // merged into the error object (problems...)
  int retry_after = 0;          // seconds, for 429
};

[[noreturn]] inline void fail(int status, std::string message, json extra = json::object()) {
  throw ApiError{status, std::move(message), std::move(extra), 0};
}

const char* error_code(int status);
void send_json(httplib::Response& res, int status, const json& body);
void send_error(httplib::Response& res, const ApiError& e);

// A JSON body of at most `max_bytes`, nested at most `max_depth` deep; 400/413/415 otherwise.
json read_json(const httplib::Request& req, size_t max_bytes = 64 << 10, int max_depth = 16);

// Helpers for fields of a JSON body: 400 naming the key when missing or of the wrong type.
std::string str_field(const json& body, const char* key, bool required = true);

std::string iso8601(int64_t ms);
std::optional<int64_t> parse_iso8601(const std::string& s);  // "2026-12-20T21:59:00Z" (or +hh:mm)
json time_or_null(const std::optional<int64_t>& ms);

std::string percent_decode(const std::string& s);

// Token buckets by key: `burst` at once, refilled at `per_second`.
class RateLimiter {
 public:
  RateLimiter(double per_second, double burst) : rate_(per_second), burst_(burst) {}
  // True when the key may go on; else false and the seconds until it may.
  bool take(const std::string& key, int* retry_after);

 private:
  struct Bucket {
    double tokens;
    std::chrono::steady_clock::time_point at;
  };
  const double rate_, burst_;
  std::mutex mu_;
  std::map<std::string, Bucket> buckets_;
};

}  // namespace glgrade::server
