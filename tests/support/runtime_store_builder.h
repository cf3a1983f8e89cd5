// SPDX-License-Identifier: MIT
// Builds small stores with SQLite for the runtime tests: the real schema
// (data-schema/schema.sql), rows written directly, damage on request.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fpo_rt {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The on-disk layouts: little-endian, written byte by byte.
inline std::string encode(const std::vector<double>& pts) {
  std::string blob;
  for (double c : pts) {
    uint64_t bits;
    std::memcpy(&bits, &c, sizeof bits);
    for (int b = 0; b < 8; ++b) blob += static_cast<char>((bits >> (8 * b)) & 0xff);
  }
  return blob;
}
inline std::string encode(const std::vector<uint32_t>& perm) {
  std::string blob;
  for (uint32_t v : perm)
    for (int b = 0; b < 4; ++b) blob += static_cast<char>((v >> (8 * b)) & 0xff);
  return blob;
}

// Deterministic points in [0,1) for (n, seed): an LCG, the same everywhere.
inline std::vector<double> points_for(uint32_t n, uint64_t seed) {
  std::vector<double> pts(2 * size_t{n});
  uint64_t s = seed * 1000003 + n;
  for (double& c : pts) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    c = static_cast<double>(s >> 11) * 0x1p-53;
  }
  return pts;
}

// A deterministic permutation of 0..n-1 (Fisher-Yates on an LCG).
inline std::vector<uint32_t> permutation_for(uint32_t n, uint64_t seed) {
  std::vector<uint32_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0u);
  uint64_t s = seed * 7919 + 17;
  for (uint32_t i = n; i > 1; --i) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    std::swap(perm[i - 1], perm[(s >> 33) % i]);
  }
  return perm;
}

struct SetRow {
  SetRow() = default;
  SetRow(std::string m, uint32_t count, int64_t s, double davg = 0.9)
      : method(std::move(m)), n(count), seed(s), delta_avg(davg) {}

  std::string method = "fpo-global";
  uint32_t n = 0;
  int64_t seed = 0;
  double delta_avg = 0.9;
  std::string params = "{}";
  std::string blob;  // empty: encode(points_for(n, seed))
};

class StoreBuilder {
 public:
  explicit StoreBuilder(const std::string& path) {
    if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) throw std::runtime_error("cannot create " + path);
    exec("PRAGMA synchronous = OFF; PRAGMA journal_mode = MEMORY");  // test files: speed
    exec(read_text(FPO_SCHEMA_SQL_PATH));
    exec("PRAGMA ignore_check_constraints = ON");  // lets corrupt rows in
  }
  ~StoreBuilder() { sqlite3_close(db_); }
  StoreBuilder(const StoreBuilder&) = delete;
  StoreBuilder& operator=(const StoreBuilder&) = delete;

  void exec(const std::string& sql) {
    char* err = nullptr;
    const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err);
    const std::string msg = err ? err : "";
    sqlite3_free(err);
    if (rc != SQLITE_OK) throw std::runtime_error("SQLite: " + msg + " in: " + sql.substr(0, 200));
  }

  int64_t add_set(const SetRow& r) {
    const std::string blob = r.blob.empty() ? encode(points_for(r.n, static_cast<uint64_t>(r.seed))) : r.blob;
    sqlite3_stmt* st = prepare(
        "INSERT INTO point_set (method, n, seed, params, generator_version, passes,"
        " stop_reason, seconds, created_at, points, d_min, delta_min, d_avg, delta_avg)"
        " VALUES (?, ?, ?, ?, 'test', 1, 'converged', 0.5, '2024-01-01T00:00:00Z', ?, 0.01,"
        " 0.8, 0.02, ?)");
    sqlite3_bind_text(st, 1, r.method.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_int64(st, 2, r.n);
    sqlite3_bind_int64(st, 3, r.seed);
    sqlite3_bind_text(st, 4, r.params.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_blob(st, 5, blob.data(), static_cast<int>(blob.size()), SQLITE_TRANSIENT);
    sqlite3_bind_double(st, 6, r.delta_avg);
    return run_insert(st);
  }

  // A set of explicit points (e.g. an FPO set read from another store).
  int64_t add_points(const std::vector<double>& pts, int64_t seed, const std::string& method = "fpo-global") {
    SetRow r;
    r.method = method;
    r.n = static_cast<uint32_t>(pts.size() / 2);
    r.seed = seed;
    r.blob = encode(pts);
    return add_set(r);
  }

  // A partition row; `blob` empty means encode(perm).
  int64_t add_partition(int64_t set_id, uint32_t k, const std::string& method, double worst,
                        const std::vector<uint32_t>& perm, const std::string& blob = "",
                        const std::string& params = "{}") {
    const std::string b = blob.empty() ? encode(perm) : blob;
    sqlite3_stmt* st = prepare(
        "INSERT INTO point_partition (set_id, k, method, params, generator_version, seconds,"
        " created_at, subset_delta_min_min, subset_delta_min_mean, subset_delta_avg_min,"
        " subset_delta_avg_mean, permutation) VALUES (?, ?, ?, ?, 'test', 0.1,"
        " '2024-01-01T00:00:00Z', ?, ?, 0.5, 0.6, ?)");
    sqlite3_bind_int64(st, 1, set_id);
    sqlite3_bind_int64(st, 2, k);
    sqlite3_bind_text(st, 3, method.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(st, 4, params.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_double(st, 5, worst);
    sqlite3_bind_double(st, 6, worst + 0.05);
    sqlite3_bind_blob(st, 7, b.data(), static_cast<int>(b.size()), SQLITE_TRANSIENT);
    return run_insert(st);
  }

  // A nested-order row (the schema version 4 columns: worst_prefix_balance
  // is NULL, which the sampler reads as unknown); `blob` empty means encode(perm).
  int64_t add_order(int64_t set_id, const std::string& method, double worst, const std::vector<uint32_t>& perm,
                    const std::string& blob = "") {
    const std::string b = blob.empty() ? encode(perm) : blob;
    sqlite3_stmt* st = prepare(
        "INSERT INTO point_order (set_id, method, params, generator_version, seconds, created_at,"
        " worst_prefix_delta_min, worst_prefix_delta_avg, permutation)"
        " VALUES (?, ?, '{}', 'test', 0.1, '2024-01-01T00:00:00Z', ?, ?, ?)");
    sqlite3_bind_int64(st, 1, set_id);
    sqlite3_bind_text(st, 2, method.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_double(st, 3, worst);
    sqlite3_bind_double(st, 4, worst + 0.05);
    sqlite3_bind_blob(st, 5, b.data(), static_cast<int>(b.size()), SQLITE_TRANSIENT);
    return run_insert(st);
  }

  // Turns the store into a schema version 1 store (no partition objects).
  void make_version_1() {
    exec(
        "DROP VIEW partition_summary; DROP VIEW partition_quality;"
        " DROP TABLE partition_subset; DROP TABLE point_partition; PRAGMA user_version = 1");
  }

  sqlite3* db() const { return db_; }

 private:
  sqlite3_stmt* prepare(const char* sql) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, sql, -1, &st, nullptr) != SQLITE_OK)
      throw std::runtime_error(std::string("SQLite: ") + sqlite3_errmsg(db_));
    return st;
  }
  int64_t run_insert(sqlite3_stmt* st) {
    const int rc = sqlite3_step(st);
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE) throw std::runtime_error(std::string("SQLite insert: ") + sqlite3_errmsg(db_));
    return sqlite3_last_insert_rowid(db_);
  }

  sqlite3* db_ = nullptr;
};

}  // namespace fpo_rt
