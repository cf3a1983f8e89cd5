// SPDX-License-Identifier: MIT
// Whether a file's SQLite header names an fpo-tiles store of a schema version
// this build knows: the one check the runtime's open and the generator's
// reads and writes share, with one wording of each refusal.
#pragma once

#include <string>

#include "fpo/fpo.h"

namespace fpo::detail {

// What a store's PRAGMA application_id and user_version say about it.
enum class StoreIdentity {
  ours,             // an fpo-tiles store of version 1 .. FPO_STORE_SCHEMA_VERSION
  foreign,          // another application's database (or an empty one)
  newer_version,    // written by a newer fpo-tiles
  invalid_version,  // a version no fpo-tiles store has (below 1)
};

inline StoreIdentity store_identity(long long application_id, long long version) noexcept {
  if (application_id != FPO_STORE_APPLICATION_ID) return StoreIdentity::foreign;
  if (version > FPO_STORE_SCHEMA_VERSION) return StoreIdentity::newer_version;
  if (version < 1) return StoreIdentity::invalid_version;
  return StoreIdentity::ours;
}

// "" for StoreIdentity::ours, else what follows the store's name in the
// refusal ("is not an fpo-tiles store (SQLite application_id 42)").
// `reader` names what refuses ("this library", "this fpo").
inline std::string store_identity_problem(long long application_id, long long version, const char* reader) {
  const std::string supported = std::to_string(FPO_STORE_SCHEMA_VERSION);
  switch (store_identity(application_id, version)) {
    case StoreIdentity::ours:
      return "";
    case StoreIdentity::foreign:
      return "is not an fpo-tiles store (SQLite application_id " + std::to_string(application_id) + ")";
    case StoreIdentity::newer_version:
      return "has store schema version " + std::to_string(version) + ", newer than " + reader + " supports (" +
             supported + ")";
    case StoreIdentity::invalid_version:
      break;
  }
  return "has store schema version " + std::to_string(version) + ", which no fpo-tiles store has (" + reader +
         " reads 1 to " + supported + ")";
}

}  // namespace fpo::detail
