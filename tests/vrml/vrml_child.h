// Runs glgrade-vrml the way the host does (cwd = a submission folder, fd 3 = a pipe) and decodes
// the protocol stream it writes: u32 LE header length | JSON header | payload_bytes of payload.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vrmltest {

struct Message {
  nlohmann::json header;
  std::vector<uint8_t> payload;
  std::string type() const { return header.value("type", ""); }
};

struct Result {
  int exit_code = -1;  // -1: killed by a signal
  std::vector<Message> messages;
  bool stream_ok = true;  // false if the stream ended inside a message
  std::vector<const Message*> of_type(const std::string& type) const;
  const Message* first(const std::string& type) const;
};

// A fresh folder under the test temp dir, removed by the destructor.
class Submission {
 public:
  Submission();
  ~Submission();
  std::filesystem::path write(const std::string& name, const std::string& text) const;
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

// glgrade-vrml [--script script] scene, cwd = dir.
Result run_vrml(const std::filesystem::path& dir, const std::string& scene,
                const std::string& script = "");

// Pixel (x, y) of a frame, y counted from the top as in the payload.
std::array<int, 4> pixel(const Message& frame, int x, int y);

}  // namespace vrmltest
