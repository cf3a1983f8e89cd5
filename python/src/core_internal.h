// SPDX-License-Identifier: MIT
// Shared by the parts of fpotiles._core: the error path and the store handle.
#pragma once

#include <nanobind/nanobind.h>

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

// An open store (the Python Store holds one); live() raises once closed.
class StoreHandle {
 public:
  StoreHandle(const std::string& path, bool immutable, std::optional<size_t> cache_bytes) {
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
  ~StoreHandle() { fpo_store_close(store_); }

  void close() {
    fpo_store_close(store_);
    store_ = nullptr;
  }
  bool closed() const { return store_ == nullptr; }
  fpo_store* live() const {
    if (store_ == nullptr) throw CallError{FPO_INVALID_HANDLE, "the store is closed"};
    return store_;
  }

 private:
  fpo_store* store_ = nullptr;
};

}  // namespace fpotiles
