// SPDX-License-Identifier: MIT
// Shared by the parts of fpotiles._core: the error path, the store handle
// and the text a store hands out.
#pragma once

#include <nanobind/nanobind.h>

#include <cstring>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "fpo/fpo.h"

namespace fpotiles {

// A failed C call, raised in Python as fpotiles.Error(code, message).
struct CallError {
  int code;
  std::string message;
};

inline void check(int rc, const char* message) {
  if (rc == FPO_OK) return;
  std::string text = (message != nullptr && *message != '\0') ? message : fpo_errstr(rc);
  throw CallError{rc, std::move(text)};
}

[[noreturn]] inline void invalid_argument(std::string message) {
  throw CallError{FPO_INVALID_ARGUMENT, std::move(message)};
}

// Text read from a store (a method name, a partition method) as a Python
// str. A damaged store may hold bytes that are not UTF-8: that is damage,
// so FPO_CORRUPT, never a UnicodeDecodeError.
inline nanobind::str store_text(const char* text) {
  if (text == nullptr) text = "";
  PyObject* s = PyUnicode_DecodeUTF8(text, static_cast<Py_ssize_t>(std::strlen(text)), "strict");
  if (s == nullptr) {
    PyErr_Clear();
    throw CallError{FPO_CORRUPT, "the store holds a name that is not UTF-8 text"};
  }
  return nanobind::steal<nanobind::str>(s);
}

// An open store (the Python Store holds one). Calls use it through a Use,
// which counts them: close() marks the handle closed at once (later calls
// raise InvalidHandleError), and the fpo_store is freed when the last call
// in flight (one that released the GIL) has ended, never under it.
class StoreHandle {
 public:
  StoreHandle(const std::string& path, bool immutable, std::optional<size_t> cache_bytes) {
    if (path.find('\0') != std::string::npos) invalid_argument("the store path contains a NUL character");
    fpo_open_options options;
    fpo_open_options_init(&options);
    if (immutable) options.flags |= FPO_OPEN_IMMUTABLE;
    if (cache_bytes) options.cache_bytes = *cache_bytes;
    int rc;
    {
      nanobind::gil_scoped_release unlocked;
      rc = fpo_store_open(path.c_str(), &options, &store_);
    }
    check(rc, fpo_open_errmsg());
  }
  StoreHandle(const StoreHandle&) = delete;
  StoreHandle& operator=(const StoreHandle&) = delete;
  ~StoreHandle() { fpo_store_close(store_); }  // no Use can outlive the Python object

  // One call on the open store; raises InvalidHandleError once closed.
  class Use {
   public:
    explicit Use(StoreHandle& handle) : handle_(handle), store_(handle.acquire()) {}
    Use(const Use&) = delete;
    Use& operator=(const Use&) = delete;
    ~Use() { handle_.release(); }
    fpo_store* get() const { return store_; }
    // Raises the store's message for a failed call (read while in use).
    void check(int rc) const { fpotiles::check(rc, fpo_store_errmsg(store_)); }

   private:
    StoreHandle& handle_;
    fpo_store* store_;
  };

  void close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
    if (calls_ == 0) close_locked();
  }
  bool closed() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return closing_ || store_ == nullptr;
  }

 private:
  fpo_store* acquire() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closing_ || store_ == nullptr) throw CallError{FPO_INVALID_HANDLE, "the store is closed"};
    ++calls_;
    return store_;
  }
  void release() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (--calls_ == 0 && closing_) close_locked();
  }
  void close_locked() {
    fpo_store_close(store_);
    store_ = nullptr;
  }

  mutable std::mutex mutex_;  // guards the three fields below, held only briefly
  fpo_store* store_ = nullptr;
  unsigned calls_ = 0;
  bool closing_ = false;
};

}  // namespace fpotiles
