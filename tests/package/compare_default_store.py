#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Checks that two stores hold the same sets, bit for bit: every point set (points, statistics,
parameters, run outcome), every partition (permutation, statistics) and its subsets, every screen
key tile (keys, options, held-out energies) with its candidate sets, keyed by what
identifies them rather than by row ids (which follow the order parallel jobs finish in). Creation
times, run times and the generator's version are not compared: they say when and by what a set was
made, not what it is. The schemas must match, and every other table must be empty in both.

Usage: compare_default_store.py TRACKED REGENERATED"""
import sqlite3
import sys

SET_COLUMNS = ("method", "n", "seed", "params", "passes", "stop_reason", "d_min", "delta_min", "d_avg",
               "delta_avg", "restarts", "best_attempt", "points")
PARTITION_COLUMNS = ("k", "method", "params", "subset_delta_min_min", "subset_delta_min_mean",
                     "subset_delta_avg_min", "subset_delta_avg_mean", "permutation")
KEY_COLUMNS = ("method", "n", "tile", "shift", "set_count", "params", "objective", "objective_shuffled", "keys")
COMPARED_TABLES = {"point_set", "point_partition", "partition_subset", "store_info", "screen_keys", "screen_keys_set"}


def rows(db, sql):
    return db.execute(sql).fetchall()


def content(path):
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    schema = sorted(rows(db, "SELECT type, name, sql FROM sqlite_master WHERE name NOT LIKE 'sqlite_%'"))
    version = rows(db, "PRAGMA user_version")[0][0]
    sets = {}
    for set_id, *values in rows(db, f"SELECT set_id, {', '.join(SET_COLUMNS)} FROM point_set"):
        sets[set_id] = tuple(values)
    partitions = {}
    for pid, set_id, *values in rows(db, f"SELECT partition_id, set_id, {', '.join(PARTITION_COLUMNS)} "
                                         "FROM point_partition"):
        partitions[pid] = (sets[set_id][:4], tuple(values))
    subsets = sorted((partitions[pid][0], partitions[pid][1][:3], rest)
                     for pid, *rest in rows(db, "SELECT partition_id, subset, d_min, delta_min, d_avg, delta_avg "
                                                "FROM partition_subset"))
    info = sorted(rows(db, "SELECT key, value FROM store_info WHERE key <> 'created_at'"))
    tiles = {}
    for keys_id, *values in rows(db, f"SELECT keys_id, {', '.join(KEY_COLUMNS)} FROM screen_keys"):
        tiles[keys_id] = (tuple(values), [])
    for keys_id, position, set_id in rows(db, "SELECT keys_id, position, set_id FROM screen_keys_set "
                                             "ORDER BY keys_id, position"):
        tiles[keys_id][1].append((position, sets[set_id][:3]))
    key_tiles = sorted((values, tuple(members)) for values, members in tiles.values())
    others = {}
    for (name,) in rows(db, "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%'"):
        if name not in COMPARED_TABLES:
            others[name] = rows(db, f"SELECT count(*) FROM {name}")[0][0]
    db.close()
    return {"schema": schema, "user_version": version, "sets": sorted(sets.values()),
            "partitions": sorted(partitions.values()), "subsets": subsets, "store_info": info,
            "key_tiles": key_tiles, "others": others}


def first_difference(a, b):
    for i, (x, y) in enumerate(zip(a, b)):
        if x != y:
            fields = [j for j, (u, v) in enumerate(zip(x, y)) if u != v] if isinstance(x, tuple) else []
            return f"row {i} ({str(x[:4] if fields else x)[:160]}): fields {fields} differ"
    return f"{len(a)} rows against {len(b)}"


def main():
    if len(sys.argv) != 3:
        print(__doc__.splitlines()[-1], file=sys.stderr)
        return 2
    tracked, fresh = content(sys.argv[1]), content(sys.argv[2])
    failed = False
    for key in tracked:
        if tracked[key] != fresh[key]:
            failed = True
            detail = (first_difference(tracked[key], fresh[key]) if isinstance(tracked[key], list)
                      else f"{tracked[key]} != {fresh[key]}")
            print(f"{sys.argv[1]} and {sys.argv[2]} differ in {key}: {detail}", file=sys.stderr)
    nonempty = {name: count for name, count in tracked["others"].items() if count}
    if nonempty:
        failed = True
        print(f"{sys.argv[1]} has rows in tables the default store leaves empty: {nonempty}", file=sys.stderr)
    if failed:
        return 1
    print(f"same sets: {len(tracked['sets'])} sets, {len(tracked['partitions'])} partitions, "
          f"{len(tracked['subsets'])} subsets")
    return 0


if __name__ == "__main__":
    sys.exit(main())
