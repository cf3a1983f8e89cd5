// SPDX-License-Identifier: MIT
// The default store: the one the library ships (installed beside it, or in
// the source checkout it was built from), or the file $FPO_STORE names.
#include <sys/stat.h>

#include <cstdlib>
#include <string>

#include "internal.h"

namespace {

// Compiled in by lib/CMakeLists.txt: "" when the build has no such place.
#ifndef FPO_INSTALLED_STORE_PATH
#define FPO_INSTALLED_STORE_PATH ""
#endif
#ifndef FPO_SOURCE_STORE_PATH
#define FPO_SOURCE_STORE_PATH ""
#endif

bool is_file(const char* path) {
  struct stat st {};
  return path[0] != '\0' && stat(path, &st) == 0 && (st.st_mode & S_IFMT) == S_IFREG;
}

const char* environment_store() {
  const char* env = std::getenv("FPO_STORE");
  return env != nullptr && env[0] != '\0' ? env : nullptr;
}

}  // namespace

extern "C" const char* fpo_default_store_path(void) {
  if (const char* env = environment_store()) return env;
  if (is_file(FPO_INSTALLED_STORE_PATH)) return FPO_INSTALLED_STORE_PATH;
  if (is_file(FPO_SOURCE_STORE_PATH)) return FPO_SOURCE_STORE_PATH;
  return nullptr;
}

extern "C" int fpo_store_open_default(const fpo_open_options* options, fpo_store** out_store) {
  if (out_store == nullptr) {
    fpo::internal::set_open_error("fpo_store_open_default: out_store is NULL");
    return FPO_INVALID_ARGUMENT;
  }
  *out_store = nullptr;
  const char* path = fpo_default_store_path();
  if (path == nullptr) {
    std::string where = "the default store is missing: FPO_STORE is unset";
    if (FPO_INSTALLED_STORE_PATH[0] != '\0') where += std::string(", no ") + FPO_INSTALLED_STORE_PATH;
    if (FPO_SOURCE_STORE_PATH[0] != '\0') where += std::string(", no ") + FPO_SOURCE_STORE_PATH;
    fpo::internal::set_open_error(where + "; set FPO_STORE to a store (scripts/make-default-store makes one)");
    return FPO_NOT_FOUND;
  }
  // $FPO_STORE is opened as given, its failure reported as is: a store the
  // user named is never silently replaced by another.
  return fpo_store_open(path, options, out_store);
}
