-- SPDX-License-Identifier: MIT
-- Upgrades a version 4 store to version 5 (see data-schema/README.md).

-- v5 hierarchies
-- Hierarchical partitions of a stored set for screen-space sampling
-- (docs/internals/screen-space.md): a permutation of the set's n = tile^2 * spp
-- points whose every aligned block of 4^j * spp consecutive points, for
-- j = 0 .. log2(tile), is a well-spaced subset (the samples of an aligned
-- 2^j x 2^j block of pixels, pixels in Morton order).
CREATE TABLE point_hierarchy (
  hierarchy_id      INTEGER PRIMARY KEY,
  set_id            INTEGER NOT NULL REFERENCES point_set (set_id) ON DELETE CASCADE,
  tile              INTEGER NOT NULL CHECK (tile >= 2 AND (tile & (tile - 1)) = 0),  -- T, pixels per tile side
  spp               INTEGER NOT NULL CHECK (spp >= 1),   -- points per pixel
  method            TEXT    NOT NULL,                    -- the partitioner of each 4-way split: 'greedy' or 'refined'
  params            TEXT    NOT NULL,                    -- canonical JSON of output-changing parameters
  generator_version TEXT    NOT NULL,
  seconds           REAL    NOT NULL,                    -- wall time of making the order
  created_at        TEXT    NOT NULL,                    -- UTC, ISO 8601
  permutation       BLOB    NOT NULL CHECK (length(permutation) = 4 * tile * tile * spp),
                                                         -- n x uint32, little-endian: position i holds point permutation[i]
  UNIQUE (set_id, tile, spp, method, params)  -- its index also serves a set's hierarchies
);

-- Exact statistics (fpo_measure) of the blocks of each level with at least 2
-- points, normalized by d_max of block_points points.
CREATE TABLE hierarchy_level (
  hierarchy_id    INTEGER NOT NULL REFERENCES point_hierarchy (hierarchy_id) ON DELETE CASCADE,
  level           INTEGER NOT NULL CHECK (level >= 0),         -- 0: one pixel; log2(tile): the whole set
  block_points    INTEGER NOT NULL CHECK (block_points >= 2),  -- 4^level * spp
  blocks          INTEGER NOT NULL CHECK (blocks >= 1),        -- (tile / 2^level)^2
  delta_min_worst REAL    NOT NULL,                            -- min over the blocks of delta_X
  delta_min_mean  REAL    NOT NULL,
  delta_avg_worst REAL    NOT NULL,                            -- min over the blocks of delta-bar
  delta_avg_mean  REAL    NOT NULL,
  PRIMARY KEY (hierarchy_id, level)
) WITHOUT ROWID;

-- One row per (hierarchy, level), with its set.
CREATE VIEW hierarchy_quality AS
SELECT s.set_id, s.method AS set_method, s.n, s.seed, h.hierarchy_id, h.tile, h.spp, h.method AS hierarchy_method,
       l.level, l.block_points, l.blocks, l.delta_min_worst, l.delta_min_mean, l.delta_avg_worst, l.delta_avg_mean
FROM hierarchy_level AS l
JOIN point_hierarchy AS h USING (hierarchy_id)
JOIN point_set AS s USING (set_id)
ORDER BY s.n, s.method, h.tile, h.spp, s.seed, l.level;

PRAGMA user_version = 5;
