// SPDX-License-Identifier: MIT
// A test suite whose tests share one store made once in SetUpTestSuite (by
// fpo commands) and only read it: dir_ and store_ live for the whole suite.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "support/test_helpers.h"

namespace fpo_test {

// class MyCli : public SharedStoreSuite<MyCli> {
//   static void SetUpTestSuite() { make_suite_dir("my.sqlite"); ...run_fpo(..., *dir_)... }
// };
template <class Suite>
class SharedStoreSuite : public ::testing::Test {
 protected:
  // A fresh directory for the suite and the store's path in it.
  static void make_suite_dir(const std::string& store_name) {
    dir_ = new TempDir;
    store_ = dir_->file(store_name);
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static inline TempDir* dir_ = nullptr;
  static inline std::string store_;
};

}  // namespace fpo_test
