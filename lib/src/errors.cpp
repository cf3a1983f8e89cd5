// SPDX-License-Identifier: MIT
// Result-code names, versions, and the failure messages.
#include <sqlite3.h>

#include "store.h"

namespace {

// fpo_store_open() has no handle to carry its message, so it lives here.
thread_local std::string open_message;

// fpo_store_errmsg() hands out a copy, so a failure on another thread cannot
// change the text under the caller.
thread_local std::string store_message_copy;

}  // namespace

extern "C" const char* fpo_version(void) { return FPO_VERSION_STRING; }

extern "C" int fpo_version_number(void) { return FPO_VERSION_NUMBER; }

extern "C" const char* fpo_errstr(int code) {
  switch (code) {
    case FPO_OK:
      return "ok";
    case FPO_NOT_FOUND:
      return "not found";
    case FPO_INVALID_ARGUMENT:
      return "invalid argument";
    case FPO_INVALID_HANDLE:
      return "invalid handle";
    case FPO_CANNOT_OPEN:
      return "cannot open";
    case FPO_NOT_A_STORE:
      return "not an fpo-tiles store";
    case FPO_UNSUPPORTED_VERSION:
      return "unsupported store version";
    case FPO_CORRUPT:
      return "corrupt store";
    case FPO_OUT_OF_MEMORY:
      return "out of memory";
    case FPO_INTERNAL:
      return "internal error";
    case FPO_PARTITION_NOT_FOUND:
      return "partition not found";
    case FPO_BUFFER_TOO_SMALL:
      return "buffer too small";
    case FPO_ORDER_NOT_FOUND:
      return "nested order not found";
    case FPO_BUSY:
      return "store busy";
    default:
      return "unknown result code";
  }
}

extern "C" const char* fpo_open_errmsg(void) { return open_message.c_str(); }

extern "C" const char* fpo_store_errmsg(const fpo_store* store) {
  if (store == nullptr) return "";
  try {
    std::lock_guard<std::mutex> lock(store->error_mutex);
    store_message_copy = store->errmsg;
    return store_message_copy.c_str();
  } catch (...) {
    return "out of memory";
  }
}

namespace fpo::internal {

// A message is one line: SQLite's own messages may quote a damaged schema's
// SQL, newlines and control bytes included; each becomes a space.
namespace {
void one_line(std::string& message) noexcept {
  for (char& c : message)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
}
}  // namespace

void set_open_error(const std::string& message) noexcept {
  try {
    open_message = message;
    one_line(open_message);
  } catch (...) {
    // Fits in any string's capacity (at least the small buffer): no allocation.
    open_message = "out of memory";
  }
}

void clear_open_error() noexcept { open_message.clear(); }

int store_fail(const fpo_store* store, int code, const std::string& message) noexcept {
  try {
    std::lock_guard<std::mutex> lock(store->error_mutex);
    try {
      store->errmsg = message;
      one_line(store->errmsg);
    } catch (...) {
      store->errmsg.clear();  // keeps the old capacity: "" never allocates
    }
  } catch (...) {  // the lock itself
  }
  return code;
}

int from_sqlite(int sqlite_rc) noexcept {
  switch (sqlite_rc & 0xff) {  // the primary code of an extended one
    case SQLITE_OK:
      return FPO_OK;
    case SQLITE_NOMEM:
      return FPO_OUT_OF_MEMORY;
    case SQLITE_CANTOPEN:
    case SQLITE_PERM:
    case SQLITE_AUTH:
      return FPO_CANNOT_OPEN;
    case SQLITE_NOTADB:
      return FPO_NOT_A_STORE;
    case SQLITE_CORRUPT:
    case SQLITE_FORMAT:
      return FPO_CORRUPT;
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      return FPO_BUSY;
    default:
      return FPO_INTERNAL;
  }
}

}  // namespace fpo::internal
