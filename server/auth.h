// Passwords and tokens. Passwords: libsodium's crypto_pwhash (Argon2id, memory-hard) in its
// self-describing string form; verification takes the same time whether the user exists or not.
// Tokens: 256 random bits shown once to the client; the store keeps only their SHA-256, so a
// copy of the database does not log anyone in.
#pragma once

#include <string>

namespace glgrade::server::auth {

void init();  // sodium_init; throws if libsodium cannot start

std::string hash_password(const std::string& password);
bool verify_password(const std::string& hash, const std::string& password);
// Spends what a verification of an existing user would, for a name that does not exist.
void verify_nobody(const std::string& password);

std::string new_token();                           // 64 hex digits
std::string token_hash(const std::string& token);  // sha256, hex
std::string new_password();  // for accounts made for people (roster, first admin)
std::string sha256_hex(const std::string& bytes);

// Empty when acceptable; why not otherwise.
std::string check_password(const std::string& password);
std::string check_username(const std::string& username);

}  // namespace glgrade::server::auth
