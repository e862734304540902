// Slow clients (slowloris): cpp-httplib gives each connection a thread and times out each read,
// not the whole request, so a client trickling a header byte every few seconds would hold its
// thread for ever, and a few dozen such clients every thread. This guard ends such connections:
// every half second it looks at the process's TCP connections on the service's port and shuts
// down those that have not completed a request's headers within `header_seconds` of their
// opening or their last answer, or a request's body within `body_seconds` (a connection with
// bytes the server has not read yet only waits for a free thread, and is left). The HTTP thread
// blocked on that socket then sees the connection end and goes back to serving others.
#pragma once

#include <atomic>
#include <condition_variable>
#include <map>
#include <mutex>
#include <string>
#include <thread>

namespace glgrade::server {

class SlowClientGuard {
 public:
  SlowClientGuard(int port, int header_seconds, int body_seconds);
  ~SlowClientGuard();
  // From the request's own thread: its headers were read / its answer was sent.
  void request_started(const std::string& addr, int port);
  void answered(const std::string& addr, int port);
  // The body was read and a handler runs: never cut, however long it takes.
  void handling(const std::string& addr, int port);
  long dropped() const { return dropped_; }

 private:
  void loop();
  struct Peer {
    long long since_ms = 0;    // opened, or last answered
    long long request_ms = 0;  // headers of the current request read (0: none; -1: handling)
    bool seen = false;
  };
  const int port_, header_ms_, body_ms_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::map<std::string, Peer> peers_;  // "addr:port" of the client
  std::atomic<long> dropped_{0};
  std::thread thread_;
};

}  // namespace glgrade::server
