#include "sandbox/access.h"

#include <sys/acl.h>
#include <acl/libacl.h>

#include <cerrno>
#include <cstring>
#include <mutex>

namespace glgrade::sandbox {
namespace {

// Read-modify-write of one folder's ACL: two boxes started at once (a run's runner and its
// compile) must not drop each other's entry.
std::mutex g_acl_mu;

struct Acl {
  acl_t a = nullptr;
  ~Acl() {
    if (a) acl_free(a);
  }
};

std::string failed(const char* what, const std::string& dir) {
  return std::string(what) + " " + dir + ": " + std::strerror(errno);
}

// The folder's ACL with `uid`'s entry set to `perms` (0: removed).
std::string set_user_entry(const std::string& dir, uid_t uid, unsigned perms) {
  std::lock_guard<std::mutex> lock(g_acl_mu);
  Acl acl;
  acl.a = acl_get_file(dir.c_str(), ACL_TYPE_ACCESS);
  if (!acl.a) return failed("cannot read the ACL of", dir);
  acl_entry_t e = nullptr, found = nullptr;
  for (int id = ACL_FIRST_ENTRY; acl_get_entry(acl.a, id, &e) == 1; id = ACL_NEXT_ENTRY) {
    acl_tag_t tag;
    if (acl_get_tag_type(e, &tag) != 0 || tag != ACL_USER) continue;
    auto* q = static_cast<uid_t*>(acl_get_qualifier(e));
    const bool same = q && *q == uid;
    if (q) acl_free(q);
    if (same) {
      found = e;
      break;
    }
  }
  if (perms == 0) {
    if (!found) return {};
    if (acl_delete_entry(acl.a, found) != 0) return failed("cannot change the ACL of", dir);
  } else {
    if (!found) {
      if (acl_create_entry(&acl.a, &found) != 0 || acl_set_tag_type(found, ACL_USER) != 0 ||
          acl_set_qualifier(found, &uid) != 0)
        return failed("cannot change the ACL of", dir);
    }
    acl_permset_t ps;
    if (acl_get_permset(found, &ps) != 0 || acl_clear_perms(ps) != 0)
      return failed("cannot change the ACL of", dir);
    for (acl_perm_t p : {ACL_READ, ACL_WRITE, ACL_EXECUTE})
      if ((perms & p) && acl_add_perm(ps, p) != 0) return failed("cannot change the ACL of", dir);
    if (acl_set_permset(found, ps) != 0) return failed("cannot change the ACL of", dir);
  }
  if (acl_calc_mask(&acl.a) != 0) return failed("cannot change the ACL of", dir);
  if (acl_set_file(dir.c_str(), ACL_TYPE_ACCESS, acl.a) != 0)
    return failed("cannot set the ACL of", dir);
  return {};
}

}  // namespace

std::string open_to_uid(const std::string& dir, uid_t uid, bool writable) {
  return set_user_entry(dir, uid, ACL_READ | ACL_EXECUTE | (writable ? ACL_WRITE : 0));
}

bool keeps_acls(const std::string& dir) {
  // The highest UID short of (uid_t)-1: no account has it.
  const uid_t nobody_uses = static_cast<uid_t>(-2);
  if (!set_user_entry(dir, nobody_uses, ACL_READ).empty()) return false;
  return set_user_entry(dir, nobody_uses, 0).empty();
}

}  // namespace glgrade::sandbox
