// SPDX-License-Identifier: MIT
// Screen entries of sampler tables: a store's key tile (tables screen_keys
// and screen_keys_set, schema version 5) and its candidate sets, laid out as
// fpo/sample.h specifies ("Screen-space keys").
#include "sample_table_screen.h"

#include <sqlite3.h>

#include <memory>
#include <string>

#include "decode.h"
#include "fpo/sample.h"
#include "store.h"

namespace fpo::internal {
namespace {

using Statement = std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)>;

Statement prepare(const fpo_store* store, const char* sql) {
  sqlite3_stmt* raw = nullptr;
  sqlite3_prepare_v2(store->db, sql, -1, &raw, nullptr);
  return Statement(raw, sqlite3_finalize);
}

std::string command_hint(const char* method, uint32_t n) {
  return "make it with: fpo screen-keys --store STORE --method " + std::string(method) + " --spp " + std::to_string(n);
}

// The key tile as stored (read under the store's lock).
struct StoredTile {
  int64_t keys_id = 0;
  uint32_t tile = 0, sets = 0;
  bool xor_move = false;
  std::string keys;  // the BLOB
};

int sqlite_failure(const fpo_store* store) {
  return store_fail(store, from_sqlite(sqlite3_errcode(store->db)),
                    std::string("SQLite: ") + sqlite3_errmsg(store->db));
}

int find_tile(const fpo_store* store, const char* method, uint32_t n, StoredTile& out) {
  const std::string what = "no screen key tile for " + std::to_string(n) + "-point sets of method '" + method + "'";
  if (store->schema_version < 5)
    return store_fail(store, FPO_NOT_FOUND,
                      what + " (the store is at schema version " + std::to_string(store->schema_version) +
                          "; fpo screen-keys upgrades it); " + command_hint(method, n));
  Statement q = prepare(store,
                        "SELECT keys_id, tile, shift, set_count, keys FROM screen_keys "
                        "WHERE method = ?1 AND n = ?2 ORDER BY keys_id LIMIT 1");
  if (!q) return sqlite_failure(store);
  sqlite3_bind_text(q.get(), 1, method, -1, SQLITE_STATIC);
  sqlite3_bind_int64(q.get(), 2, n);
  const int rc = sqlite3_step(q.get());
  if (rc == SQLITE_DONE) return store_fail(store, FPO_NOT_FOUND, what + "; " + command_hint(method, n));
  if (rc != SQLITE_ROW) return sqlite_failure(store);
  out.keys_id = sqlite3_column_int64(q.get(), 0);
  const int64_t tile = sqlite3_column_int64(q.get(), 1), sets = sqlite3_column_int64(q.get(), 3);
  const unsigned char* shift = sqlite3_column_text(q.get(), 2);
  const std::string shift_text = shift ? reinterpret_cast<const char*>(shift) : "";
  const std::string where = "screen key tile " + std::to_string(out.keys_id) + ": ";
  if (tile < FPO_SAMPLE_SCREEN_MIN_TILE || tile > FPO_SAMPLE_SCREEN_MAX_TILE || (tile & (tile - 1)) != 0)
    return store_fail(store, FPO_CORRUPT,
                      where + "tile " + std::to_string(tile) + " is not a power of two in [4, 256]");
  if (sets < 1 || sets > FPO_SAMPLE_MAX_SETS || (n == 1 && sets != 1))
    return store_fail(store, FPO_CORRUPT, where + "set_count " + std::to_string(sets) + " is out of range");
  if (shift_text != "xor" && shift_text != "toroidal")
    return store_fail(store, FPO_CORRUPT, where + "shift '" + shift_text + "' is not xor or toroidal");
  out.tile = static_cast<uint32_t>(tile);
  out.sets = static_cast<uint32_t>(sets);
  out.xor_move = shift_text == "xor";
  const void* blob = sqlite3_column_blob(q.get(), 4);
  const size_t bytes = static_cast<size_t>(sqlite3_column_bytes(q.get(), 4));
  if (sqlite3_column_type(q.get(), 4) != SQLITE_BLOB || bytes != size_t{10} * out.tile * out.tile)
    return store_fail(store, FPO_CORRUPT, where + "keys is not a BLOB of 10 * tile^2 bytes");
  out.keys.assign(static_cast<const char*>(blob), bytes);
  return FPO_OK;
}

// The candidate sets, position 0 .. S-1, as float32 points onto `table`.
int append_candidates(const fpo_store* store, const StoredTile& tile, uint32_t n, std::vector<float>& table) {
  const std::string where = "screen key tile " + std::to_string(tile.keys_id) + ": ";
  if (n == 1) {  // the single point, as the keys were optimised for
    table.push_back(0.0f);
    table.push_back(0.0f);
    return FPO_OK;
  }
  Statement q = prepare(store,
                        "SELECT m.position, s.n, s.points FROM screen_keys_set AS m "
                        "JOIN point_set AS s USING (set_id) WHERE m.keys_id = ?1 ORDER BY m.position");
  if (!q) return sqlite_failure(store);
  sqlite3_bind_int64(q.get(), 1, tile.keys_id);
  std::vector<double> points;
  std::vector<float> points_f32;
  uint32_t count = 0;
  for (int rc; (rc = sqlite3_step(q.get())) != SQLITE_DONE;) {
    if (rc != SQLITE_ROW) return sqlite_failure(store);
    if (sqlite3_column_int64(q.get(), 0) != count || sqlite3_column_int64(q.get(), 1) != n || count >= tile.sets)
      return store_fail(store, FPO_CORRUPT,
                        where + "its sets are not " + std::to_string(tile.sets) + " sets of n = " + std::to_string(n) +
                            " at positions 0 .. S-1");
    const auto* blob = static_cast<const unsigned char*>(sqlite3_column_blob(q.get(), 2));
    const std::string error =
        decode_points(blob, static_cast<size_t>(sqlite3_column_bytes(q.get(), 2)), n, points, points_f32);
    if (!error.empty())
      return store_fail(store, FPO_CORRUPT, where + "set at position " + std::to_string(count) + ": " + error);
    table.insert(table.end(), points_f32.begin(), points_f32.end());
    ++count;
  }
  if (count != tile.sets)
    return store_fail(store, FPO_CORRUPT,
                      where + "lists " + std::to_string(count) + " sets, set_count says " + std::to_string(tile.sets));
  return FPO_OK;
}

uint32_t little_endian(const std::string& bytes, size_t at, int count) {
  uint32_t v = 0;
  for (int b = count - 1; b >= 0; --b) v = (v << 8) | static_cast<unsigned char>(bytes[at + b]);
  return v;
}

// t[K] = T, then per pixel (s, OX, OY): the stored digits' leading 24 bits.
int append_key_tile(const fpo_store* store, const StoredTile& tile, std::vector<float>& table) {
  table.push_back(static_cast<float>(tile.tile));
  const size_t records = size_t{tile.tile} * tile.tile;
  for (size_t r = 0; r < records; ++r) {
    const uint32_t s = little_endian(tile.keys, 10 * r, 2);
    if (s >= tile.sets)
      return store_fail(store, FPO_CORRUPT,
                        "screen key tile " + std::to_string(tile.keys_id) + ": key " + std::to_string(r) +
                            " names set " + std::to_string(s) + " of " + std::to_string(tile.sets));
    table.push_back(static_cast<float>(s));
    table.push_back(static_cast<float>(little_endian(tile.keys, 10 * r + 2, 4) >> 8));
    table.push_back(static_cast<float>(little_endian(tile.keys, 10 * r + 6, 4) >> 8));
  }
  return FPO_OK;
}

}  // namespace

int place_screen_sets(fpo_store* store, const char* method, uint32_t n, std::vector<float>& table, ScreenPlaced& out) {
  return with_db_locked(store, [&]() -> int {
    StoredTile tile;
    if (const int rc = find_tile(store, method, n, tile)) return rc;
    out.offset = static_cast<uint32_t>(table.size());
    out.sets = tile.sets;
    out.tile = tile.tile;
    out.flags = FPO_SAMPLE_FLAG_SCREEN | (tile.xor_move ? FPO_SAMPLE_FLAG_SCREEN_XOR : 0u);
    if (size_t{2} * n * tile.sets + 1 + size_t{3} * tile.tile * tile.tile + table.size() >= FPO_SAMPLE_MAX_WORDS)
      return store_fail(store, FPO_INVALID_ARGUMENT, "the table would exceed 2^24 words; use fewer spp values");
    if (const int rc = append_candidates(store, tile, n, table)) return rc;
    return append_key_tile(store, tile, table);
  });
}

}  // namespace fpo::internal
