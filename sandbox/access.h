// Host folders made for one submission (the work folder), closed to the host's other users.
//
// A box runs as its slot's UID, and bubblewrap resolves its binds as that UID: a work folder
// that every user may search (0755, with world-writable src/ and build/ inside) let any local
// account of the grading host read a submission's sources while it was graded, or plant a
// header in src/ that the next program would #include. The folder is now mode 0700, and each
// box that binds it gives its own UID read and search on the folder itself by a POSIX ACL
// entry (Bind::private_folder), as it starts. What lies inside keeps its modes: nobody but the
// host and the boxes' UIDs can reach it.
#pragma once

#include <sys/types.h>

#include <string>

namespace glgrade::sandbox {

// Gives `uid` read and search on the folder itself (and write when `writable`) by an ACL
// entry, replacing an earlier entry of that UID. Returns what failed, empty when done.
std::string open_to_uid(const std::string& dir, uid_t uid, bool writable);

// Whether the file system of `dir` keeps ACL entries: tried with an entry for a UID nobody
// uses, which is removed again.
bool keeps_acls(const std::string& dir);

}  // namespace glgrade::sandbox
