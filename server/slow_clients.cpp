#include "slow_clients.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdlib>
#include <set>
#include <vector>

#include "common/descriptors.h"

namespace glgrade::server {

namespace {
long long now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// "addr:port" of the peer of a TCP socket accepted on `local_port`, or "" for anything else.
std::string peer_of(int fd, int local_port) {
  sockaddr_storage local{}, peer{};
  socklen_t ll = sizeof local, pl = sizeof peer;
  if (::getsockname(fd, reinterpret_cast<sockaddr*>(&local), &ll) != 0) return "";
  int lport = 0;
  if (local.ss_family == AF_INET)
    lport = ntohs(reinterpret_cast<sockaddr_in*>(&local)->sin_port);
  else if (local.ss_family == AF_INET6)
    lport = ntohs(reinterpret_cast<sockaddr_in6*>(&local)->sin6_port);
  else
    return "";
  if (lport != local_port) return "";
  if (::getpeername(fd, reinterpret_cast<sockaddr*>(&peer), &pl) != 0) return "";  // the listener
  char buf[INET6_ADDRSTRLEN] = {0};
  int pport = 0;
  if (peer.ss_family == AF_INET) {
    auto* a = reinterpret_cast<sockaddr_in*>(&peer);
    ::inet_ntop(AF_INET, &a->sin_addr, buf, sizeof buf);
    pport = ntohs(a->sin_port);
  } else {
    auto* a = reinterpret_cast<sockaddr_in6*>(&peer);
    ::inet_ntop(AF_INET6, &a->sin6_addr, buf, sizeof buf);
    pport = ntohs(a->sin6_port);
  }
  return std::string(buf) + ":" + std::to_string(pport);
}
}  // namespace

SlowClientGuard::SlowClientGuard(int port, int header_seconds, int body_seconds)
    : port_(port), header_ms_(header_seconds * 1000), body_ms_(body_seconds * 1000) {
  thread_ = std::thread([this] { loop(); });
}

SlowClientGuard::~SlowClientGuard() {
  {
    std::lock_guard<std::mutex> l(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void SlowClientGuard::request_started(const std::string& addr, int port) {
  std::lock_guard<std::mutex> l(mu_);
  Peer& p = peers_[addr + ":" + std::to_string(port)];
  p.request_ms = now_ms();
  if (!p.seen) p.since_ms = p.request_ms, p.seen = true;
}

void SlowClientGuard::answered(const std::string& addr, int port) {
  std::lock_guard<std::mutex> l(mu_);
  Peer& p = peers_[addr + ":" + std::to_string(port)];
  p.since_ms = now_ms();
  p.request_ms = 0;
  p.seen = true;
}

void SlowClientGuard::handling(const std::string& addr, int port) {
  std::lock_guard<std::mutex> l(mu_);
  peers_[addr + ":" + std::to_string(port)].request_ms = -1;
}

void SlowClientGuard::loop() {
  std::unique_lock<std::mutex> lock(mu_);
  while (!cv_.wait_for(lock, std::chrono::milliseconds(500), [this] { return stop_; })) {
    const long long now = now_ms();
    std::set<std::string> open;
    std::vector<std::pair<int, std::string>> drop;
    // None at all (the listening socket is one): no /proc, nothing known this round.
    const std::vector<int> fds = open_descriptors(3);
    if (fds.empty()) continue;
    for (const int fd : fds) {
      struct stat st;
      if (::fstat(fd, &st) != 0 || !S_ISSOCK(st.st_mode)) continue;
      const std::string peer = peer_of(fd, port_);
      if (peer.empty()) continue;
      open.insert(peer);
      Peer& p = peers_[peer];
      if (!p.seen) {
        p.seen = true;
        p.since_ms = now;
      }
      const bool in_headers = p.request_ms == 0;
      // Bytes not read yet: the connection waits for a free thread, the client is not slow.
      int unread = 0;
      if (::ioctl(fd, FIONREAD, &unread) == 0 && unread > 0) continue;
      if ((in_headers && now - p.since_ms > header_ms_) ||
          (p.request_ms > 0 && now - p.request_ms > body_ms_))
        drop.emplace_back(fd, peer);
    }
    for (const auto& [fd, peer] : drop)
      if (peer_of(fd, port_) == peer) {  // the same connection still (the fd was not reused)
        ::shutdown(fd, SHUT_RDWR);
        ++dropped_;
        peers_.erase(peer);
      }
    for (auto it = peers_.begin(); it != peers_.end();)
      it = open.count(it->first) ? std::next(it) : peers_.erase(it);
  }
}

}  // namespace glgrade::server
