// SPDX-License-Identifier: GPL-3.0-or-later
// fpo upgrade: migrates a store to the current schema version in place.
#include <cstdio>
#include <fstream>

#include "cmd/cli.h"
#include "store/store.h"

namespace fpo::gen {

int run_upgrade(const std::vector<std::string>& args) {
  const Options options(args, {{"store", true}});
  if (options.help()) {
    std::fputs(
        "usage: fpo upgrade --store PATH\n\nUpgrades an existing store to the current schema version in one\n"
        "transaction, and measures the prefix balance of stored orders that lack it (a version 4\n"
        "store's). A current store with every order measured is left as it is.\n\noptions:\n"
        "  --store PATH   an existing store\n"
        "  --help         this text\n",
        stdout);
    return kExitOk;
  }
  const std::string path = options.required("store");
  if (!std::ifstream(path)) throw StoreError("no store at '" + path + "'");
  Store store = Store::open(path, Store::Mode::CreateOrOpen);
  std::printf("'%s' is at store schema version %d\n", path.c_str(), store.schema_version());
  return finish_writing(store, "upgrade", kExitOk);
}

}  // namespace fpo::gen
