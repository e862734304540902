// SHA-256 over pieces of data (OpenSSL), for cache keys and rubric versions.
#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace glgrade::grade {

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256& add(std::string_view data);
  // A piece with its length in front, so that ("ab","c") and ("a","bc") differ.
  Sha256& field(std::string_view data);
  // The file's bytes as a field; throws std::runtime_error naming it if it cannot be read.
  Sha256& file(const std::string& path);
  std::string hex();  // lower-case; ends the digest

 private:
  struct Ctx;
  std::unique_ptr<Ctx> ctx_;
};

}  // namespace glgrade::grade
