#include "auth.h"

#include <sodium.h>

#include <cctype>
#include <condition_variable>
#include <mutex>
#include <stdexcept>

namespace glgrade::server::auth {

namespace {
// Each hash holds 64 MiB while it runs: at most two at once keeps an idle-sized process from
// growing by a log-in flood's worth of memory.
struct Slots {
  std::mutex mu;
  int free = 2;
  std::condition_variable cv;
} slots;

struct Slot {
  Slot() {
    std::unique_lock<std::mutex> l(slots.mu);
    slots.cv.wait(l, [] { return slots.free > 0; });
    --slots.free;
  }
  ~Slot() {
    std::lock_guard<std::mutex> l(slots.mu);
    ++slots.free;
    slots.cv.notify_one();
  }
};

std::string hex(const unsigned char* p, size_t n) {
  std::string out(n * 2, '\0');
  sodium_bin2hex(out.data(), out.size() + 1, p, n);
  return out;
}

const std::string& nobody_hash() {
  static const std::string h = hash_password("no such user: the time of a real check");
  return h;
}
}  // namespace

void init() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium cannot start");
}

std::string hash_password(const std::string& password) {
  char out[crypto_pwhash_STRBYTES];
  Slot s;
  if (crypto_pwhash_str(out, password.data(), password.size(), crypto_pwhash_OPSLIMIT_INTERACTIVE,
                        crypto_pwhash_MEMLIMIT_INTERACTIVE) != 0)
    throw std::runtime_error("out of memory hashing a password");
  return out;
}

bool verify_password(const std::string& hash, const std::string& password) {
  Slot s;
  return crypto_pwhash_str_verify(hash.c_str(), password.data(), password.size()) == 0;
}

void verify_nobody(const std::string& password) {
  verify_password(nobody_hash(), password);
}

std::string new_token() {
  unsigned char b[32];
  randombytes_buf(b, sizeof b);
  return hex(b, sizeof b);
}

std::string sha256_hex(const std::string& bytes) {
  unsigned char h[crypto_hash_sha256_BYTES];
  crypto_hash_sha256(h, reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
  return hex(h, sizeof h);
}

std::string token_hash(const std::string& token) {
  return sha256_hex(token);
}

std::string new_password() {
  // 4 groups of 4 from an alphabet without look-alikes (0/O, 1/l): ~80 bits, easy to read out.
  static const char* a = "abcdefghjkmnpqrstuvwxyz23456789";
  std::string out;
  for (int g = 0; g < 4; ++g) {
    if (g) out += '-';
    for (int i = 0; i < 4; ++i) out += a[randombytes_uniform(31)];
  }
  return out;
}

std::string check_password(const std::string& p) {
  if (p.size() < 8) return "a password has at least 8 characters";
  if (p.size() > 256) return "a password has at most 256 characters";
  return "";
}

std::string check_username(const std::string& u) {
  if (u.empty() || u.size() > 64) return "a user name has 1 to 64 characters";
  for (unsigned char c : u)
    if (!(std::isalnum(c) || c == '.' || c == '_' || c == '-' || c == '@'))
      return "a user name has only letters, digits and . _ - @";
  if (u[0] == '.' || u[0] == '-') return "a user name does not start with . or -";
  return "";
}

}  // namespace glgrade::server::auth
