// SPDX-License-Identifier: MIT
/*
 * fpo-tiles runtime library — C API.
 *
 * This header is the API. It opens an fpo-tiles store (an SQLite file written
 * by the `fpo` generator) read-only, looks point sets up by their size n,
 * their number of subsets k and a seed index, keeps recently used sets decoded
 * in a bounded cache, and serves them with toroidal (Cranley–Patterson)
 * shifts, per-pixel hashed offsets and image-plane tiles. It depends on SQLite
 * alone; no CGAL or OpenEXR header is reachable from here.
 *
 * Conventions
 *   - Every function that can fail returns an int result code: FPO_OK (0) on
 *     success, a positive FPO_* code otherwise. fpo_errstr() names a code;
 *     fpo_store_errmsg() gives the detailed message of a store's last failure,
 *     fpo_open_errmsg() that of a failed open. A message is one line: a
 *     control byte in it (SQLite quoting a damaged schema) becomes a space.
 *   - Handles are opaque, and each kind of object ends one way:
 *       a store is opened and closed        fpo_store_open / fpo_store_close
 *       a reference-counted set is retained and released
 *                                           fpo_set_retain / fpo_set_release
 *       every other object is created and destroyed: tiles, catalogues,
 *       samplers                            fpo_*_create / fpo_*_destroy
 *                                           (a catalogue comes from
 *                                           fpo_store_catalog)
 *     Closing, releasing or destroying NULL is a no-op.
 *   - Options come in a struct with an fpo_*_init() function that fills in
 *     the defaults, so that a struct grows without a new function: there is
 *     one function per job. Old names stay for one release, deprecated
 *     (FPO_DEPRECATED makes the compiler warn where they are used), each the
 *     same function or field as its new name: fpo_store_open_v2
 *     (fpo_store_open), fpo_catalog_release (fpo_catalog_destroy),
 *     fpo_set_seed (fpo_set_stored_seed), the fields fpo_query.k and
 *     fpo_catalog_entry.k (subset_count) and fpo_catalog_entry.seeds
 *     (seed_count).
 *   - One word, one meaning: a seed is a stored set's seed (the value its
 *     generator ran with, fpo_set_stored_seed()) or the sampler's pattern
 *     seed; a seed index is the i-th stored seed of an n, from 0; a seed
 *     count is a number of seeds; the subset count k is the number of
 *     subsets a set is split into (1: the plain set).
 *   - Parameters a function writes through are named out_*. Each that
 *     receives a value (a handle, a pointer, a count, a struct, the one or
 *     two floats of a sample) is set on every path where it is not NULL: the
 *     result on success; NULL, 0 or all zeros on failure. Arrays whose size
 *     the caller gives (out_points of fpo_shift() and of the tile calls,
 *     out_indices, out_table, out_local_mindist) are written on success
 *     only, unless the function describes a partial write
 *     (FPO_BUFFER_TOO_SMALL).
 *   - Constants are macros, FPO_UPPER_CASE, grouped by a common prefix
 *     (FPO_OPEN_*, FPO_MISSING_N_*, ...).
 *   - Points are 2D, in [0,1)^2, interleaved: x0 y0 x1 y1 ... Counts are
 *     points, not coordinates.
 *   - No C++ exception crosses this boundary.
 *
 * Threading
 *   - An fpo_store may be shared between threads: fpo_store_lookup(),
 *     fpo_store_find(), fpo_store_count(), fpo_store_nearest(),
 *     fpo_store_catalog(), the cache calls and fpo_store_errmsg() may run
 *     concurrently on one store. Cache hits run in parallel (a short critical
 *     section, no SQLite); SQLite queries are serialized on the store's one
 *     connection.
 *   - fpo_store_errmsg() reports the most recent failure on the store from
 *     any thread; under concurrent failures rely on the returned codes.
 *   - fpo_store_close() must not run concurrently with other calls on the
 *     same store. Sets, catalogues and tiles stay valid after their store
 *     is closed.
 *   - An fpo_set is immutable and reference counted; its arrays may be read
 *     from any number of threads at once, and fpo_set_retain() /
 *     fpo_set_release() may be called from any thread. A lookup may hand
 *     several callers the same cached set.
 *   - An fpo_tile and an fpo_catalog are immutable after creation: any
 *     number of threads may query them; destroy once, when no
 *     thread uses them.
 *   - The free functions (fpo_shift*, fpo_hash, fpo_pixel_offset,
 *     fpo_measure, fpo_errstr, ...) are reentrant.
 */
#ifndef FPO_FPO_H
#define FPO_FPO_H

#include <stddef.h>
#include <stdint.h>

#include "fpo/sample_format.h" /* the sample table's format macros (FPO_SAMPLE_FLAG_*, ...) */

/* Symbols of the library. A shared build exports exactly these (everything
 * else is hidden); FPO_SHARED is set for consumers of a shared build by the
 * CMake package. */
#if defined(_WIN32) && defined(FPO_SHARED)
#ifdef FPO_BUILDING_LIBRARY
#define FPO_API __declspec(dllexport)
#else
#define FPO_API __declspec(dllimport)
#endif
#elif defined(__GNUC__)
#define FPO_API __attribute__((visibility("default")))
#else
#define FPO_API
#endif

/* Marks the old names kept for source compatibility; each says its new name. */
#if defined(__GNUC__) || defined(__clang__)
#define FPO_DEPRECATED(message) __attribute__((deprecated(message)))
#elif defined(_MSC_VER)
#define FPO_DEPRECATED(message) __declspec(deprecated(message))
#else
#define FPO_DEPRECATED(message)
#endif

/* A struct field renamed: `name`, and for one release its old name
 * `old_name`, deprecated, sharing its storage (an anonymous union: the
 * struct's layout is unchanged). Where the compiler has no anonymous unions
 * in C (before C11, outside GCC and Clang) only the new name exists. */
#if defined(__GNUC__) || defined(__clang__)
#define FPO_RENAMED_FIELD(type, name, old_name) \
  __extension__ union {                         \
    type name;                                  \
    type old_name FPO_DEPRECATED("use " #name); \
  }
#elif defined(__cplusplus) || (defined(__STDC_VERSION__) && __STDC_VERSION__ >= 201112L)
#define FPO_RENAMED_FIELD(type, name, old_name) \
  union {                                       \
    type name;                                  \
    FPO_DEPRECATED("use " #name) type old_name; \
  }
#else
#define FPO_RENAMED_FIELD(type, name, old_name) type name
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Versions ----------------------------------------------------------- */

#define FPO_VERSION_MAJOR 0
#define FPO_VERSION_MINOR 1
#define FPO_VERSION_PATCH 0
#define FPO_VERSION_STRING "0.1.0"
/* MAJOR * 10000 + MINOR * 100 + PATCH, as fpo_version_number() returns. */
#define FPO_VERSION_NUMBER (FPO_VERSION_MAJOR * 10000 + FPO_VERSION_MINOR * 100 + FPO_VERSION_PATCH)

/* The SQLite `PRAGMA application_id` of every fpo-tiles store ("FPOT"). */
#define FPO_STORE_APPLICATION_ID 1179668308
/* The newest store schema version (`PRAGMA user_version`) this build reads;
 * it reads every version from 1 up to this one. Version 1 stores have no
 * partitions (k = 1 only). */
#define FPO_STORE_SCHEMA_VERSION 5

/* The library's version, e.g. "0.1.0" and 100. Comparing them with the
 * macros catches a header that does not match the linked library. The string
 * has static storage; never NULL. */
FPO_API const char* fpo_version(void);
FPO_API int fpo_version_number(void);

/* ---- Result codes ------------------------------------------------------- */

#define FPO_OK 0
#define FPO_NOT_FOUND                                                            \
  1                               /* no set with that n (and method), or no such \
                                     seed index */
#define FPO_INVALID_ARGUMENT 2    /* a NULL pointer, n < 2, a non-finite shift */
#define FPO_INVALID_HANDLE 3      /* a NULL store, set, tile or sampler handle */
#define FPO_CANNOT_OPEN 4         /* the file is missing or unreadable */
#define FPO_NOT_A_STORE 5         /* not SQLite, or SQLite from another application */
#define FPO_UNSUPPORTED_VERSION 6 /* a store schema this library cannot read */
#define FPO_CORRUPT 7             /* a store whose contents break the format */
#define FPO_OUT_OF_MEMORY 8
#define FPO_INTERNAL                             \
  9 /* an unexpected failure: an SQLite error no \
       code above covers (I/O, a busy or locked  \
       file), or a broken invariant inside the   \
       library; the message says which */
#define FPO_PARTITION_NOT_FOUND                                                 \
  10                            /* the set exists, but not split into k subsets \
                                   (or not by that partition method) */
#define FPO_BUFFER_TOO_SMALL 11 /* a caller buffer cannot hold the result */
#define FPO_ORDER_NOT_FOUND                          \
  12 /* no set of that n has a nested order (or none \
        by that order method) */
#define FPO_BUSY                                     \
  13 /* a writer held the store locked past the busy \
        timeout (fpo_open_options.busy_timeout_ms),  \
        or a killed writer left it mid-write: retry, \
        or let fpo recover it */

/* A short, static description of a result code ("not found", ...). Unknown
 * codes give "unknown result code". Never NULL. */
FPO_API const char* fpo_errstr(int code);

/* ---- Stores ------------------------------------------------------------- */

typedef struct fpo_store fpo_store;

/* Open flags, OR-ed together. */
#define FPO_OPEN_DEFAULT 0
/* The file is on read-only media and nobody changes it while it is open:
 * SQLite's `immutable=1`, no locking. SQLite then reads the file alone, so a
 * hot `-journal` (a writer killed mid-write) or a non-empty `-wal` beside it
 * makes fpo_store_open() return FPO_BUSY instead of reading a half-written
 * file or missing commits. */
#define FPO_OPEN_IMMUTABLE 1

/* The default bound of a store's cache of decoded sets: 4 MiB holds about
 * 40 sets of n = 4096 (a set costs 24 bytes per point, 28 with k > 1). */
#define FPO_DEFAULT_CACHE_BYTES ((size_t)4 << 20)

/* The default busy timeout in milliseconds: how long a read of a store waits
 * for a writer holding it locked (fpo commits in well under a second). The
 * fpo command waits as long for the locks it needs. */
#define FPO_DEFAULT_BUSY_TIMEOUT_MS 5000

typedef struct fpo_open_options {
  int flags;          /* FPO_OPEN_* bits */
  size_t cache_bytes; /* bound of the decoded-set cache; 0 disables it */
  /* How long the open, and each later read of the store, waits for a writer
   * that holds the store locked before it gives FPO_BUSY, in milliseconds;
   * 0 gives FPO_BUSY at once, a negative value FPO_INVALID_ARGUMENT.
   * FPO_OPEN_IMMUTABLE takes no locks, so it never waits. */
  int busy_timeout_ms;
} fpo_open_options;

/* Fills in the defaults: FPO_OPEN_DEFAULT, FPO_DEFAULT_CACHE_BYTES,
 * FPO_DEFAULT_BUSY_TIMEOUT_MS. Call it before setting fields, so that fields
 * added later get their defaults. */
FPO_API void fpo_open_options_init(fpo_open_options* out_options);

/* Opens the store at `path` read-only (SQLite `mode=ro`): the store file is
 * never written and no journal is created. A store in WAL mode (fpo writes
 * none; another tool may) is the one exception beside it: SQLite reads such
 * a store through its `-wal` and `-shm` files, so when they are missing it
 * creates them (an empty `-wal`, and a `-shm` index), and a read-only
 * connection cannot remove them at close; the store file is unchanged.
 * (`fpo upgrade --store S` makes it one file again; FPO_OPEN_IMMUTABLE
 * creates nothing.) The open checks the store's application id, its schema
 * version, that its tables match that version and that the columns the
 * lookups read have their declared types. `options` NULL means the
 * defaults. On success *out_store is a new handle; on failure it is NULL and
 * fpo_open_errmsg() describes the failure:
 *   FPO_CANNOT_OPEN          missing, a directory, unreadable
 *   FPO_NOT_A_STORE          not SQLite, another application id, no point_set
 *   FPO_UNSUPPORTED_VERSION  user_version above FPO_STORE_SCHEMA_VERSION or
 *                            below 1
 *   FPO_CORRUPT              SQLite reports corruption, the file is shorter
 *                            than its header says (truncated), or a table the
 *                            version requires is missing or wrong (a column
 *                            missing, or declared with another type, e.g. n
 *                            as TEXT)
 *   FPO_BUSY                 a writer held the store locked past
 *                            options->busy_timeout_ms, or left it mid-write
 * Flags other than the FPO_OPEN_* bits, a negative busy_timeout_ms, or a
 * path that names no file ("" and ":memory:", SQLite's temporary and
 * in-memory databases) give FPO_INVALID_ARGUMENT. Every other path is a file
 * name, never an SQLite URI ("file::memory:" names a file). */
FPO_API int fpo_store_open(const char* path, const fpo_open_options* options, fpo_store** out_store);

/* The default store: the store the library ships (scripts/default-store.json
 * lists its sets; fpo_sampler_options_init()'s defaults serve every spp from
 * 1 to 4096 from it). fpo_store_open_default() opens, in this order:
 *   1. the file $FPO_STORE names, when that variable is set and not empty
 *      (that file only: if it fails to open, so does this call);
 *   2. the installed store, `<datadir>/fpotiles/default-store.fpo` of the
 *      prefix the library was installed to;
 *   3. data/default-store.fpo of the source checkout the library was built
 *      from.
 * The first that exists is opened as fpo_store_open() does (`options` NULL:
 * the defaults) and its errors are returned. None exists: FPO_NOT_FOUND,
 * fpo_open_errmsg() naming the places looked at. NULL out_store:
 * FPO_INVALID_ARGUMENT. */
FPO_API int fpo_store_open_default(const fpo_open_options* options, fpo_store** out_store);

/* The path fpo_store_open_default() would open ($FPO_STORE when set, else
 * the first existing of the installed and the checkout's store), or NULL when
 * there is none. Static storage, or the environment's string. */
FPO_API const char* fpo_default_store_path(void);

/* The old name of fpo_store_open(), the same function. (The old
 * fpo_store_open(path, flags, out) is fpo_store_open() with options whose
 * flags are set; its FPO_OPEN_DEFAULT form still compiles and means the
 * defaults.) */
FPO_DEPRECATED("use fpo_store_open")
FPO_API int fpo_store_open_v2(const char* path, const fpo_open_options* options, fpo_store** out_store);

/* The message of the last open on the calling thread if it failed, else "".
 * Valid until the next open on this thread. Never NULL. */
FPO_API const char* fpo_open_errmsg(void);

/* Closes the store and drops its cache's references. NULL is a no-op. */
FPO_API void fpo_store_close(fpo_store* store);

/* The detailed message of the last failure on this store, or "" if none
 * (also "" for NULL). A success does not clear it. The text is a copy owned
 * by the calling thread: valid until its next fpo_store_errmsg() call.
 * Never NULL. */
FPO_API const char* fpo_store_errmsg(const fpo_store* store);

/* The store's schema version (PRAGMA user_version), 1 ..
 * FPO_STORE_SCHEMA_VERSION; 0 on failure (a NULL store). */
FPO_API int fpo_store_schema_version(const fpo_store* store, int* out_version);

/* ---- The decoded-set cache ---------------------------------------------- */

/* Each store keeps the sets its lookups returned, keyed by the lookup's
 * arguments, in a cache bounded by bytes (the decoded arrays of each set)
 * and evicted least recently used first. A repeated lookup is served from
 * the cache without touching SQLite, handing out another reference to the
 * same set. A set larger than the bound is returned but not kept. Evicting a
 * set drops only the cache's reference; callers keep theirs. Failed lookups
 * are not cached. The cache assumes the file does not change while the store
 * is open (stores are written once, by the generator): reopen to see new sets. */

typedef struct fpo_cache_stats {
  uint64_t hits;      /* lookups served from the cache */
  uint64_t misses;    /* successful lookups that queried SQLite */
  uint64_t evictions; /* sets dropped to stay within the bound */
  size_t sets;        /* sets held now */
  size_t bytes;       /* their decoded size */
  size_t limit;       /* the bound */
} fpo_cache_stats;

FPO_API int fpo_store_cache_stats(const fpo_store* store, fpo_cache_stats* out_stats);

/* Sets the bound, evicting down to it at once; 0 empties and disables the
 * cache. Safe to call while other threads look up. */
FPO_API int fpo_store_set_cache_limit(fpo_store* store, size_t bytes);

/* ---- Looking sets up ---------------------------------------------------- */

typedef struct fpo_set fpo_set;

/* What fpo_store_lookup() does when the store holds no set of n points. */
#define FPO_MISSING_N_FAIL 0          /* FPO_NOT_FOUND (the default) */
#define FPO_MISSING_N_NEAREST_ABOVE 1 /* use the smallest stored n' > n */

typedef struct fpo_query {
  uint32_t n;                                   /* points */
  FPO_RENAMED_FIELD(uint32_t, subset_count, k); /* subsets; 0 or 1 both mean the plain set (old name k) */
  uint32_t seed_index;                          /* i-th stored seed of that n, ascending, from 0 */
  const char* method;                           /* set method, e.g. "fpo-global"; NULL: any FPO method */
  const char* partition_method;                 /* "greedy", "refined"; NULL: the best present */
  int missing_n;                                /* FPO_MISSING_N_* */
  int nested;                                   /* nonzero: the points in nested order (k = 1) */
  const char* order_method;                     /* with nested: "greedy", "halving",
                                                   "progressive"; NULL: the best present */
} fpo_query;

/* Fills in n and the defaults: k = 1, seed index 0, any FPO method, the best
 * partition, FPO_MISSING_N_FAIL. A zero-initialized query means the same
 * with n = 0. */
FPO_API void fpo_query_init(fpo_query* out_query, uint32_t n);

/* Looks a set up.
 *
 * The set. Among the sets of n points (and method; NULL means any method
 * "fpo-..."), each stored seed counts once, by its set with the best average
 * mindist (delta_avg; ties to the lower set_id). Seed index i is the i-th of
 * those seeds in ascending order, so the same (n, seed index, method) gives
 * the same set for every k.
 *
 * Missing n. With FPO_MISSING_N_FAIL a store without n gives FPO_NOT_FOUND;
 * the message names the nearest stored n below and above (see also
 * fpo_store_nearest()). With FPO_MISSING_N_NEAREST_ABOVE the lookup uses the
 * smallest stored n' > n instead and returns that set, whose fpo_set_size()
 * is n'; it fails as above when no larger n is stored. No other n is ever
 * substituted. A seed index beyond the stored seeds is FPO_NOT_FOUND too.
 *
 * Subsets (k >= 2, schema version 2). The set's points come in subset order:
 * subset j is positions [j*m, (j+1)*m), m = n / k (fpo_set_subset()). With
 * partition_method NULL the partition with the best worst subset (highest
 * subset_delta_min_min; ties to the lower partition_id) is used. If the set
 * has no partition into k subsets (or none by that method; k not dividing n;
 * a version 1 store), the result is FPO_PARTITION_NOT_FOUND, distinct from
 * FPO_NOT_FOUND, and the message lists the k the set has.
 *
 * Nested order (nested != 0, schema version 4; docs/progressive.md). The
 * points come in a stored nested order: for every power of two m, the first
 * m points are a well-spaced set of m points, so a renderer may take any
 * prefix. Only sets with such an order count: among the sets of n points
 * (and method) that have one (by order_method, or any when NULL), each seed
 * counts once, by its order with the best worst prefix (highest
 * worst_prefix_delta_min; ties to the lower order_id), and seed index i is
 * the i-th of those seeds. With FPO_MISSING_N_NEAREST_ABOVE a missing n is
 * served by the smallest larger n that has a nested order: its first n
 * points are the prefix to use. None (or k >= 2, a store older than version
 * 4) gives FPO_ORDER_NOT_FOUND; nested with k >= 2 is FPO_INVALID_ARGUMENT.
 *
 * Errors: FPO_INVALID_HANDLE (NULL store), FPO_INVALID_ARGUMENT (NULL query
 * or out_set, unknown missing_n), FPO_CORRUPT (the chosen set's BLOBs break
 * the format: wrong length, a coordinate outside [0,1) or NaN, a permutation
 * that is not one of 0..n-1; its method, partition method or order method is
 * NULL, empty, holds a NUL byte or is not UTF-8; a negative seed; the next
 * larger n, nested or not, is not an integer from 2 to 4294967295 (never
 * truncated into another n); the store counts the seed index but holds no
 * set for it: its index and table disagree), FPO_OUT_OF_MEMORY, FPO_INTERNAL.
 *
 * On success *out_set is a new reference owned by the caller (release it with
 * fpo_set_release()); on failure it is NULL. The strings in `query` are only
 * read during the call. */
FPO_API int fpo_store_lookup(fpo_store* store, const fpo_query* query, fpo_set** out_set);

/* The plain set (k = 1) of n points at seed_index, exact n: fpo_store_lookup()
 * with those fields and the defaults. */
FPO_API int fpo_store_find(fpo_store* store, const char* method, uint32_t n, uint32_t seed_index, fpo_set** out_set);

/* The number of distinct seeds stored for `n` (and method; NULL = any FPO):
 * the valid seed indices are 0 .. count - 1. 0 when n is not stored. */
FPO_API int fpo_store_count(fpo_store* store, const char* method, uint32_t n, uint32_t* out_count);

/* The nearest stored n strictly below and above `n` (and method; NULL = any
 * FPO), 0 where there is none. Whether n itself is stored does not matter. */
FPO_API int fpo_store_nearest(fpo_store* store, const char* method, uint32_t n, uint32_t* out_below,
                              uint32_t* out_above);

/* ---- The catalogue ------------------------------------------------------ */

typedef struct fpo_catalog_entry {
  const char* method;                             /* the sets' method, e.g. "fpo-global" */
  uint32_t n;                                     /* points */
  FPO_RENAMED_FIELD(uint32_t, subset_count, k);   /* subsets: 1 for the plain sets (old name k) */
  FPO_RENAMED_FIELD(uint32_t, seed_count, seeds); /* distinct seeds of (method, n) with that
                                                     subset count (old name seeds) */
  const char* partition_methods;                  /* k >= 2: the methods present, sorted and
                                                     comma-separated ("greedy,refined");
                                                     "" for k = 1 */
} fpo_catalog_entry;

typedef struct fpo_catalog fpo_catalog;

/* Lists what the store holds: one entry per (method, n, k), ordered by
 * method, n and k, every method included (also non-FPO ones). For k = 1,
 * `seeds` is fpo_store_count() of that method; for k >= 2 it counts the
 * seeds with at least one such partition. It lists only what a lookup can
 * serve: a stored partition whose k does not divide n is left out (a lookup
 * of that k gives FPO_PARTITION_NOT_FOUND). A store whose rows break the
 * format where a lookup would refuse them gives FPO_CORRUPT: an n or k that
 * is not an integer from 2 to 4294967295, a set or partition method that is
 * NULL, empty, holds a NUL byte or is not UTF-8. The catalogue is a snapshot
 * that owns its strings (destroy it with fpo_catalog_destroy()); *out_catalog
 * is NULL on failure. */
FPO_API int fpo_store_catalog(fpo_store* store, fpo_catalog** out_catalog);
FPO_API void fpo_catalog_destroy(fpo_catalog* catalog);
/* The old name of fpo_catalog_destroy(). */
FPO_DEPRECATED("use fpo_catalog_destroy")
FPO_API void fpo_catalog_release(fpo_catalog* catalog);
FPO_API size_t fpo_catalog_size(const fpo_catalog* catalog); /* 0 for NULL */
/* Entry i, valid until the catalogue is destroyed; NULL if i >= size. */
FPO_API const fpo_catalog_entry* fpo_catalog_entry_at(const fpo_catalog* catalog, size_t i);

/* ---- Point sets --------------------------------------------------------- */

/* Adds a reference; returns `set`. NULL is a no-op returning NULL. */
FPO_API fpo_set* fpo_set_retain(fpo_set* set);

/* Drops a reference; the last one frees the set. NULL is a no-op. Every
 * pointer obtained from the set is valid while the caller holds a reference. */
FPO_API void fpo_set_release(fpo_set* set);

/* The set's point count n (0 for NULL). */
FPO_API size_t fpo_set_size(const fpo_set* set);

/* The points, 2n interleaved doubles in [0,1) exactly as stored, in subset
 * order when k >= 2. NULL for a NULL set. */
FPO_API const double* fpo_set_points(const fpo_set* set);

/* The same points as 2n floats: each coordinate rounded to nearest, and a
 * value that rounds to 1.0f becomes the largest float below 1. */
FPO_API const float* fpo_set_points_f32(const fpo_set* set);

/* The set's stored seed (the `seed` column: the value its generator ran
 * with, not a seed index), its method, and the store's set_id (0, "" and 0
 * for NULL). The method string lives as long as the set. */
FPO_API uint64_t fpo_set_stored_seed(const fpo_set* set);
FPO_API const char* fpo_set_method(const fpo_set* set);
FPO_API int64_t fpo_set_id(const fpo_set* set);

/* The number of subsets k (1 for a plain set, 0 for NULL), the subset size
 * m = n / k, and the partition's method ("" for k = 1). */
FPO_API uint32_t fpo_set_subset_count(const fpo_set* set);
FPO_API size_t fpo_set_subset_size(const fpo_set* set);
FPO_API const char* fpo_set_partition_method(const fpo_set* set);

/* The old name of fpo_set_stored_seed(), the same function. */
FPO_DEPRECATED("use fpo_set_stored_seed")
FPO_API uint64_t fpo_set_seed(const fpo_set* set);

/* The nested order's method ("greedy", "halving", "progressive") of a set
 * looked up with nested != 0, else "" (also for NULL). */
FPO_API const char* fpo_set_order_method(const fpo_set* set);

/* Subset j as a range of points: first = j * m, count = m; its points are
 * fpo_set_points(set) + 2 * first. j >= k gives FPO_INVALID_ARGUMENT. */
FPO_API int fpo_set_subset(const fpo_set* set, uint32_t j, size_t* out_first, size_t* out_count);

/* For k >= 2, n indices: position i holds the stored index of the point at
 * position i (the store's permutation). NULL for k = 1, where the points are
 * in stored order. */
FPO_API const uint32_t* fpo_set_permutation(const fpo_set* set);

/* ---- Toroidal shifts ---------------------------------------------------- */

/* Writes the n points of `in` shifted by (u, v) on the unit torus into
 * `out_points` (2n doubles; it may equal `in`): x' = x + u, minus 1 if >= 1, clamped
 * below 1, so that rounding never yields 1.0. u and v must be finite; any
 * real value is accepted and reduced modulo 1 first. The input points must lie
 * in [0,1) (as every stored set does); they are not checked, for speed. NULL
 * `in` or `out_points` gives FPO_INVALID_ARGUMENT unless n == 0, which does nothing.
 * The shift keeps every toroidal distance, so a shifted FPO set keeps its
 * quality, and under a uniformly random (u, v) each point is uniform in
 * [0,1)^2: estimates from shifted sets are unbiased. */
FPO_API int fpo_shift(const double* in, size_t n, double u, double v, double* out_points);

/* The same, into float32 output (2n floats), each coordinate in [0,1): a
 * value that rounds to 1.0f becomes the largest float below 1. */
FPO_API int fpo_shift_f32(const double* in, size_t n, double u, double v, float* out_points);

/* ---- Hashed per-pixel offsets ------------------------------------------- */

/* A 64-bit hash of (pixel x, pixel y, dimension, seed), the same on every
 * platform (integer arithmetic modulo 2^64 only):
 *
 *   mix(z) = z ^= z >> 30; z *= 0xbf58476d1ce4e5b9;
 *            z ^= z >> 27; z *= 0x94d049bb133111eb; z ^ (z >> 31)
 *            (the SplitMix64 finalizer)
 *   G = 0x9e3779b97f4a7c15
 *   h = mix(seed + G)
 *   h = mix(h ^ ((py << 32 | px) + 2G))
 *   h = mix(h ^ (dim + 3G))
 *
 * `dim` names the integral a sample pattern drives (e.g. 0 for the lens, 1
 * for the light), so patterns of different dimensions are independent. */
FPO_API uint64_t fpo_hash(uint32_t px, uint32_t py, uint32_t dim, uint64_t seed);

/* The Cranley–Patterson offset of pixel (px, py) for dimension `dim`:
 *   h = fpo_hash(px, py, dim, seed)
 *   u = (mix(h ^ (4G)) >> 11) * 2^-53,  v = (mix(h ^ (4G + 1)) >> 11) * 2^-53
 * each in [0,1) with 53 random bits. Over pixels (or seeds) the offsets are
 * uniform, so fpo_shift() by them gives unbiased per-pixel estimates with
 * decorrelated patterns. A NULL output gives FPO_INVALID_ARGUMENT (the
 * other, when not NULL, is set to 0). */
FPO_API int fpo_pixel_offset(uint32_t px, uint32_t py, uint32_t dim, uint64_t seed, double* out_u, double* out_v);

/* ---- Image-plane tiles -------------------------------------------------- */

/* A tile spreads one set over T x T pixels and repeats over the image: point
 * (x, y) of the set lies in tile pixel (floor(x*T), floor(y*T)), and image
 * pixel (px, py) gets the points of tile pixel (px mod T, py mod T), each as
 * its position inside the pixel, (x*T - floor(x*T), y*T - floor(y*T)) in
 * [0,1)^2; the image-plane sample is (px + lx, py + ly).
 *
 * Samples per pixel: n / T^2 on average (n = 1024, T = 8 gives 16; n = 4096,
 * T = 16 gives 16; n = 4096, T = 32 gives 4). The set is not stratified by
 * pixel, so counts vary around that mean (a blue-noise set keeps them close:
 * see fpo_tile_max_samples()); every point is in exactly one pixel, so a
 * tile's pixels together hold exactly the set's n points.
 *
 * The index is built once, O(n + T^2); each pixel query is then O(1) plus
 * its samples. The tile copies what it needs: the set may be released. */

typedef struct fpo_tile fpo_tile;

/* Largest T accepted by fpo_tile_create(). */
#define FPO_TILE_MAX_SIZE 4096

/* Builds the pixel index of `set` over T x T pixels, 1 <= T <=
 * FPO_TILE_MAX_SIZE. Within each pixel the samples keep the set's order, so
 * with k >= 2 a pixel's samples come subset by subset. */
FPO_API int fpo_tile_create(const fpo_set* set, uint32_t tile_size, fpo_tile** out_tile);
FPO_API void fpo_tile_destroy(fpo_tile* tile);

/* T (0 for NULL). */
FPO_API uint32_t fpo_tile_size(const fpo_tile* tile);

/* A capacity that holds the result of any pixel query, shifted or not: the
 * largest number of points in any 2 x 2 block of tile pixels (toroidally).
 * 0 for NULL. */
FPO_API size_t fpo_tile_max_samples(const fpo_tile* tile);

/* The samples of image pixel (px, py), unshifted, without copying:
 * *out_points is count pixel-local points (2 * count coordinates), and
 * *out_indices (optional, may be NULL) their positions in the set. The arrays
 * live as long as the tile. */
FPO_API int fpo_tile_pixel(const fpo_tile* tile, uint32_t px, uint32_t py, const double** out_points,
                           const uint32_t** out_indices, size_t* out_count);
FPO_API int fpo_tile_pixel_f32(const fpo_tile* tile, uint32_t px, uint32_t py, const float** out_points,
                               const uint32_t** out_indices, size_t* out_count);

/* The samples of image pixel (px, py) after shifting the tile's set by
 * (u, v) on its torus (in tile widths; any finite value, reduced modulo 1),
 * e.g. a per-tile offset fpo_pixel_offset(px / T, py / T, dim, seed, &u, &v).
 * With u reduced to [0,1), a = floor(u*T) whole pixels and f = u*T - a, a
 * point in tile column c at pixel-local lx moves to column
 * (c + a + [lx + f >= 1]) mod T at local lx + f (minus 1 if >= 1); likewise
 * y. That is the torus shift by (u, v) computed pixel by pixel (it agrees
 * with fpo_shift() to rounding), so every point lands in exactly one pixel.
 * The pixel's samples, drawn from up to four source pixels, are written to
 * `out_points` (2 * capacity coordinates, pixel-local) ordered by their position in
 * the set, and those positions to `out_indices` (capacity entries; optional,
 * may be NULL). capacity >= fpo_tile_max_samples() always suffices; with a
 * smaller one that cannot hold this pixel's samples the result is
 * FPO_BUFFER_TOO_SMALL, *out_count the number needed and the first
 * `capacity` samples written (out_points may be NULL when capacity is 0). Cost:
 * O(samples of the four source pixels). */
FPO_API int fpo_tile_pixel_shifted(const fpo_tile* tile, uint32_t px, uint32_t py, double u, double v,
                                   double* out_points, uint32_t* out_indices, size_t capacity, size_t* out_count);
FPO_API int fpo_tile_pixel_shifted_f32(const fpo_tile* tile, uint32_t px, uint32_t py, double u, double v,
                                       float* out_points, uint32_t* out_indices, size_t capacity, size_t* out_count);

/* ---- The sampler --------------------------------------------------------- */

/* Sample `index` of pixel (px, py) in dimension `dim`, as a renderer asks for
 * it (pbrt-v4's StartPixelSample/Get2D, Mitsuba's next_2d), in O(1) without
 * allocation. Built once from a store for one spp; immutable afterwards, so
 * any number of threads may sample from it at once.
 *
 * What it computes is specified, formula by formula, in fpo/sample.h: the
 * sampler holds a float32 table of stored sets in that header's layout and
 * calls its functions, so a GPU kernel or a Python port given the same table
 * (fpo_sampler_table(), fpo_store_sample_table(), `fpo export --format
 * table`) gets the same bits. Per (pixel, dimension, seed) a 32-bit key
 * chooses (a) which stored set serves the dimension, (b) a toroidal shift of
 * it and (c) a permutation of the sample indices; a pixel's spp samples of
 * one dimension are then one whole FPO set, shifted, and different
 * dimensions are independent. 1D samples are stratified: one per stratum
 * [k/spp, (k+1)/spp), the stratum chosen by the permuted index.
 *
 * The method. A sampler serves the sets of one method: `method`, or when it
 * is NULL the default for the strata setting: with strata "fpo-nrooks" (FPO
 * sets that are also n-rooks), without strata "fpo-global" (plain FPO).
 * "fpo-net" (FPO sets that are base-2 (0,m,2)-nets, n a power of two) is
 * the option for renderers whose integrands favour nets: it is served with
 * the XOR shift that keeps them nets (see "Strata"). Sets of other methods
 * in the store are never mixed in, so adding sets to a store does not
 * change what an existing sampler serves unless they are of its method and
 * size. A table of several spp (fpo_store_sample_table) takes the same
 * method for each spp; a request rounded up to a size that another spp of
 * the list serves exactly shares that entry.
 *
 * The sets. subset_count (k) = 0 or 1: the stored sets of n = spp points,
 * one per stored seed (as fpo_store_lookup() chooses them for seed index 0,
 * 1, ...), at most `seed_count` of them (0: every stored seed). k >= 2: the k subsets of each
 * stored set of n = spp * k points split into k (a stored partition; each
 * subset is a well-spaced set of spp points), so there are k times as many
 * sets per seed.
 *
 * spp 1 (k <= 1) needs no stored set: a set of one point is the same for
 * every method (and a store holds none, n >= 2), so the sampler serves one
 * point, shifted per pixel and dimension as any set is: each pixel's sample
 * of a dimension is uniform and independent of the other dimensions'. No
 * stratification across pixels is made (a one-sample pixel has nothing to
 * stratify within it).
 *
 * Missing spp. When the store has no such sets (n = spp, or n = spp * k
 * split into k), missing_spp decides:
 *   FPO_MISSING_SPP_ROUND_UP (the default) serves the whole sets of the
 *     smallest stored size above, n > spp (k <= 1; or n = m * k, m > spp,
 *     with a partition into k), as Mitsuba's and pbrt's samplers round their
 *     counts: the sampler then takes n (m) samples per pixel, its spp
 *     becomes n (m), and fpo_sampler_get_info() reports it (requested_spp
 *     keeps the spp asked for). fpo_store_sample_table() gives such an spp
 *     the entry of the size it rounds up to. With strata the sets are
 *     n-rooks sets of n, stratified as exact ones.
 *   FPO_MISSING_SPP_PREFIX serves the first spp points of the sets of that
 *     next size, spp unchanged (never with strata: a prefix of a larger
 *     n-rooks set is not n-rooks). With k <= 1, if sets of that n have a
 *     stored nested order (fpo order, fpo generate --progressive), the sets
 *     served are those, each in its nested order (exactly the points
 *     fpo_store_lookup() with nested = 1 returns for seed index 0, 1, ...),
 *     and the flag FPO_SAMPLE_FLAG_NESTED says so; otherwise (no order, or
 *     k >= 2) they are the first spp points in stored order, spaced like a
 *     random subset of the set, not like an FPO set of spp points. Each
 *     sample is still uniform over pixels, so estimates stay unbiased, but a
 *     prefix need not be balanced over the square (halves and quarters may
 *     miss their share by more than random points do): prefer ROUND_UP.
 *     fpo_sampler_get_info() gives the n served and FPO_SAMPLE_FLAG_PREFIX.
 *   FPO_MISSING_SPP_FAIL serves exact sets only.
 * When nothing serves spp the result is FPO_NOT_FOUND (or
 * FPO_PARTITION_NOT_FOUND when sets of n = spp * k exist but none split into
 * k), with a message naming the `fpo generate` command that makes the sets.
 *
 * Strata. strata = FPO_STRATA_ALL (the default) or FPO_STRATA_PIXEL serves
 * n-rooks sets (each of the spp columns and rows of width 1/spp holds one
 * point) and replaces the toroidal shift by the stratum-keeping shift of
 * fpo/sample.h, which keeps them n-rooks: the spp 2D samples of one pixel
 * and dimension are then exactly n-rooks. FPO_STRATA_PIXEL does so for the
 * pixel dimension FPO_SAMPLE_PIXEL_DIM (0xffffffff,
 * fpo::PixelSampler::get_pixel_2d()) alone, the other 2D dimensions get the
 * same sets with the toroidal shift; FPO_STRATA_ALL for every 2D dimension.
 * FPO_STRATA_NONE: toroidal shifts only. 1D samples are unchanged (already
 * stratified). Estimates stay unbiased (each sample is uniform; sample.h).
 * Sets of method "fpo-net" are served with the XOR shift instead (entry
 * flag FPO_SAMPLE_FLAG_STRATA_XOR, the same scope): stratum indices move by
 * XOR with the shift's, which maps dyadic intervals onto dyadic intervals,
 * so a pixel's samples of such a dimension are a (0,m,2)-net, and n-rooks.
 * The sets served are checked to be n-rooks (and fpo-net sets to be base-2
 * nets) on their float32 points when the table is built (FPO_NOT_FOUND
 * with a message if not). k >= 2 with
 * strata is FPO_INVALID_ARGUMENT (a subset of an n-rooks set is not
 * n-rooks).
 *
 * Screen-space keys. screen = FPO_SCREEN_KEYS correlates neighbouring
 * pixels so that their errors cancel: the error image becomes blue noise
 * (high frequencies), which a blur, a denoiser or the eye removes far
 * better than white noise of the same MSE; each pixel's own error (raw
 * MSE) is that of independent pixels. The store must hold a key tile for
 * the method and n served (`fpo screen-keys --store S --method M --spp
 * LIST` makes them, docs/sampler.md): every pixel of a T x T tile has an
 * optimised key (which of the tile's candidate sets, and an offset), and
 * one uniform move per (tile, dimension, seed, frame) keeps every sample
 * uniform, so estimates stay unbiased (fpo/sample.h, "Screen-space
 * keys"). The key tile's move replaces the strata setting (strata is not
 * read); method NULL then means "fpo-net" (nets, with the XOR move that
 * keeps every pixel's points a net). spp the store lacks: ROUND_UP as
 * above (the keys of the size rounded up to); PREFIX and subset_count >= 2
 * are not served with keys (FPO_NOT_FOUND, FPO_INVALID_ARGUMENT). No key
 * tile for the (method, n) served: FPO_NOT_FOUND with a message naming the
 * `fpo screen-keys` command, never a silent fall back to independent
 * pixels. Of several tiles of one (method, n) the first stored serves. The
 * frame index (fpo_sampler_sample_2d_frame) changes the tiles' moves, so
 * accumulated frames average independent blue-noise errors. */

typedef struct fpo_sampler fpo_sampler;

#define FPO_MISSING_SPP_PREFIX 0   /* serve a prefix of the next larger sets */
#define FPO_MISSING_SPP_FAIL 1     /* FPO_NOT_FOUND */
#define FPO_MISSING_SPP_ROUND_UP 2 /* serve the next larger sets whole; spp becomes their n (the default) */

#define FPO_STRATA_NONE 0  /* toroidal shifts only */
#define FPO_STRATA_PIXEL 1 /* n-rooks (or net) sets; stratum-keeping shift on the pixel dimension */
#define FPO_STRATA_ALL 2   /* n-rooks (or net) sets; stratum-keeping shift on every 2D dimension (the default) */

#define FPO_SCREEN_NONE 0 /* every pixel randomised on its own (the default) */
#define FPO_SCREEN_KEYS 1 /* the store's optimised key tile: blue-noise error across the screen */

/* The most samples per pixel a sampler serves. */
#define FPO_SAMPLER_MAX_SPP 65536

typedef struct fpo_sampler_options {
  uint32_t spp;                                   /* samples per pixel, 1 .. FPO_SAMPLER_MAX_SPP */
  FPO_RENAMED_FIELD(uint32_t, subset_count, k);   /* 0 or 1: whole sets; >= 2: subsets of
                                                     partitioned sets (old name k) */
  FPO_RENAMED_FIELD(uint32_t, seed_count, seeds); /* the most stored seeds used; 0: all
                                                     (old name seeds) */
  uint32_t seed;                                  /* the sampler seed: each seed gives other patterns */
  const char* method;                             /* set method; NULL: "fpo-nrooks" with strata,
                                                     "fpo-global" without (see "The method") */
  int missing_spp;                                /* FPO_MISSING_SPP_*: see "Missing spp" above */
  int strata;                                     /* FPO_STRATA_*: see "Strata" above */
  int screen;                                     /* FPO_SCREEN_*: see "Screen-space keys" above */
} fpo_sampler_options;

/* Fills in spp and the defaults: subset_count 1, every stored seed, seed 0,
 * method NULL (the default method of the strata setting: "fpo-nrooks"),
 * FPO_MISSING_SPP_ROUND_UP, FPO_STRATA_ALL, FPO_SCREEN_NONE. With the default store (fpo_store_open_default()) these
 * serve every spp from 1 to 4096. */
FPO_API void fpo_sampler_options_init(fpo_sampler_options* out_options, uint32_t spp);

/* Builds a sampler (the store may be closed afterwards). Errors:
 * FPO_INVALID_HANDLE (NULL store), FPO_INVALID_ARGUMENT (NULL options or
 * out_sampler, spp 0 or above FPO_SAMPLER_MAX_SPP, an unknown missing_spp or
 * strata, strata with k >= 2, a table that would exceed
 * FPO_SAMPLE_MAX_WORDS, an unknown screen, screen keys with k >= 2),
 * FPO_NOT_FOUND (no sets to serve spp: see "Missing spp"; no key tile:
 * see "Screen-space keys"), FPO_PARTITION_NOT_FOUND, and the lookup
 * errors (FPO_CORRUPT, FPO_OUT_OF_MEMORY, FPO_INTERNAL); the message is on
 * the store (fpo_store_errmsg()). *out_sampler is NULL on failure. */
FPO_API int fpo_sampler_create(fpo_store* store, const fpo_sampler_options* options, fpo_sampler** out_sampler);
FPO_API void fpo_sampler_destroy(fpo_sampler* sampler);

/* 2D sample `index` (0 <= index < spp) of pixel (px, py) in dimension `dim`:
 * out_xy[0], out_xy[1] in [0,1), exactly fpo_sample_2d() of fpo/sample.h
 * over fpo_sampler_table() with the sampler's seed. Any px, py and dim. A
 * NULL sampler gives FPO_INVALID_HANDLE, NULL out_xy or index >= spp
 * FPO_INVALID_ARGUMENT; on failure out_xy (when not NULL) is 0, 0. The
 * header's fpo_sample_2d() has no error path: it folds an index >= spp into
 * [0, spp) (sample.h, "The permutation") and returns that index's sample. */
FPO_API int fpo_sampler_sample_2d(const fpo_sampler* sampler, uint32_t px, uint32_t py, uint32_t index, uint32_t dim,
                                  float* out_xy);

/* 1D sample `index` of pixel (px, py) in dimension `dim`, in [0,1): exactly
 * fpo_sample_1d(), x = (permute(index) + u) / spp. Errors as above; on
 * failure *out_x (when not NULL) is 0. */
FPO_API int fpo_sampler_sample_1d(const fpo_sampler* sampler, uint32_t px, uint32_t py, uint32_t index, uint32_t dim,
                                  float* out_x);

/* The same samples of frame `frame` of an animation or an accumulation:
 * exactly fpo_sample_2d_frame() / fpo_sample_1d_frame() of fpo/sample.h.
 * With screen keys the frame changes every tile's move, so frames are
 * independent blue-noise images; without keys the frame is not read (vary
 * the seed per frame instead). fpo_sampler_sample_2d() and _1d() are frame
 * 0. Pure in (sampler, px, py, index, dim, frame); errors as above. */
FPO_API int fpo_sampler_sample_2d_frame(const fpo_sampler* sampler, uint32_t px, uint32_t py, uint32_t index,
                                        uint32_t dim, uint32_t frame, float* out_xy);
FPO_API int fpo_sampler_sample_1d_frame(const fpo_sampler* sampler, uint32_t px, uint32_t py, uint32_t index,
                                        uint32_t dim, uint32_t frame, float* out_x);

/* What a sampler serves. */
typedef struct fpo_sampler_info {
  uint32_t spp;                                 /* samples per pixel the sampler takes: the spp asked for,
                                                   or the size it was rounded up to (FPO_MISSING_SPP_ROUND_UP) */
  uint32_t n;                                   /* points per set served: spp, or more when flags has
                                                   FPO_SAMPLE_FLAG_PREFIX */
  FPO_RENAMED_FIELD(uint32_t, subset_count, k); /* subsets per stored set (1: whole sets; old name k) */
  uint32_t sets;                                /* sets the dimensions choose from */
  uint32_t seed;                                /* the sampler seed */
  uint32_t flags;                               /* FPO_SAMPLE_FLAG_* (fpo/sample.h): PREFIX = 1, SUBSETS = 2,
                                                   NESTED = 4 (a prefix in a stored nested order),
                                                   STRATA_PIXEL = 8, STRATA_ALL = 16, STRATA_XOR = 32
                                                   (with 8 or 16: the XOR shift of net sets),
                                                   SCREEN = 64 (screen-space keys), SCREEN_XOR = 128
                                                   (with 64: the keys' digital move) */
  uint32_t requested_spp;                       /* the spp in the options it was built with */
  uint32_t screen_tile;                         /* the key tile's side T with screen keys, else 0 */
} fpo_sampler_info;

FPO_API int fpo_sampler_get_info(const fpo_sampler* sampler, fpo_sampler_info* out_info);

/* The sampler's table (fpo/sample.h layout, one entry, entry index 0):
 * *out_words floats owned by the sampler, valid while it lives. */
FPO_API int fpo_sampler_table(const fpo_sampler* sampler, const float** out_table, size_t* out_words);

/* Writes a table serving every spp in `spp_list` (count values, each 1 ..
 * FPO_SAMPLER_MAX_SPP, any order, duplicates ignored) into `out_table`
 * (capacity floats); options->spp and options->seed are not read (an entry
 * serves any seed). Entries that serve the same stored sets share their
 * points. *out_words is the table's size; with a smaller capacity the result
 * is FPO_BUFFER_TOO_SMALL and nothing is written (out_table may be NULL when
 * capacity is 0). The bytes of a table file (`fpo export --format table`)
 * are these floats, little-endian. Errors otherwise as fpo_sampler_create(). */
FPO_API int fpo_store_sample_table(fpo_store* store, const fpo_sampler_options* options, const uint32_t* spp_list,
                                   size_t count, float* out_table, size_t capacity, size_t* out_words);

/* ---- Quality measure ---------------------------------------------------- */

/* Mindist statistics under the toroidal metric on [0,1)^2, computed exactly
 * (every nearest neighbour is found; grid-accelerated, O(n) expected, and
 * O(n) for coincident points too: a point stops at its first coincident
 * neighbour). */
typedef struct fpo_quality {
  double d_min;     /* global mindist d_X: the smallest pairwise distance */
  double d_avg;     /* average mindist: the mean over points of the distance
                       to the nearest other point */
  double d_max;     /* sqrt(2 / (sqrt(3) n)), the hexagonal-packing bound */
  double delta_min; /* d_min / d_max */
  double delta_avg; /* d_avg / d_max */
} fpo_quality;

/* Measures n >= 2 points (2n interleaved doubles, each in [0,1); -0.0 counts
 * as 0). Coincident points give d_min = 0. `out_local_mindist`, if not NULL,
 * receives n doubles: each point's distance to its nearest other point.
 * Distances are sqrt(dx^2 + dy^2) with dx = min(|xa - xb|, 1 - |xa - xb|)
 * (likewise dy); d_avg sums the local mindists in index order. NULL pointers,
 * n < 2, or a coordinate outside [0,1) (NaN included) give
 * FPO_INVALID_ARGUMENT; on failure *out_quality (when not NULL) is all
 * zeros and out_local_mindist is not written. */
FPO_API int fpo_measure(const double* points, size_t n, fpo_quality* out_quality, double* out_local_mindist);

/* sqrt(2 / (sqrt(3) n)); 0 for n == 0. */
FPO_API double fpo_d_max(size_t n);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* FPO_FPO_H */
