#include <dlfcn.h>

#include "load.h"

namespace glgrade::runner {
namespace {

// The build renames main to glgrade_user_main (so `void main` is valid C++ too); in C++ it keeps
// C++ linkage, so its mangled name depends on the parameters.
MainFn find_main(void* h) {
  static const char* names[] = {
      "glgrade_user_main",          "_Z17glgrade_user_mainv",       "_Z17glgrade_user_mainiPPc",
      "_Z17glgrade_user_mainiPPKc", "_Z17glgrade_user_mainiPPcS0_", "_Z17glgrade_user_mainiPKPc"};
  for (const char* n : names)
    if (void* p = dlsym(h, n)) return reinterpret_cast<MainFn>(p);
  return nullptr;
}

}  // namespace

Loaded load_shared_object(const std::string& path) {
  Loaded l;
  void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!h) {
    l.error = std::string("the program could not be loaded: ") + dlerror();
    return l;
  }
  l.ok = true;
  l.program.main = find_main(h);
  l.program.win_main = reinterpret_cast<WinMainFn>(dlsym(h, "WinMain"));
  return l;
}

}  // namespace glgrade::runner
