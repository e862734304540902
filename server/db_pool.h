// Connections shared by the threads of a process: a thread takes one for a transaction and gives
// it back. Both back ends use it.
#pragma once

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace glgrade::server {

template <typename Conn>
class ConnectionPool {
 public:
  explicit ConnectionPool(std::vector<std::unique_ptr<Conn>> conns) : free_(std::move(conns)) {}

  // Calls fn(conn) with a connection no other thread holds meanwhile.
  template <typename Fn>
  void with(Fn&& fn) {
    std::unique_ptr<Conn> c;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [&] { return !free_.empty(); });
      c = std::move(free_.back());
      free_.pop_back();
    }
    struct Back {
      ConnectionPool* p;
      std::unique_ptr<Conn>* c;
      ~Back() {
        std::lock_guard<std::mutex> lock(p->mu_);
        p->free_.push_back(std::move(*c));
        p->cv_.notify_one();
      }
    } back{this, &c};
    fn(*c);
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<std::unique_ptr<Conn>> free_;
};

}  // namespace glgrade::server
