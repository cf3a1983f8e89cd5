-- SPDX-License-Identifier: MIT
-- fpo-tiles store, schema version 5.
-- Applied by `fpo generate` to a new, empty SQLite file in one transaction.
-- Column meanings, the BLOB layout and the versioning rule: data-schema/README.md.

PRAGMA application_id = 1179668308;  -- 0x46504F54, ASCII "FPOT"
PRAGMA user_version = 5;

-- Free-form facts about the store (who created it, with which generator).
CREATE TABLE store_info (
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL
) WITHOUT ROWID;

-- One optimized point set on the unit torus, with its exact quality statistics.
CREATE TABLE point_set (
  set_id            INTEGER PRIMARY KEY,
  method            TEXT    NOT NULL,                  -- e.g. 'fpo-global'
  n                 INTEGER NOT NULL CHECK (n >= 2),
  seed              INTEGER NOT NULL CHECK (seed >= 0),
  params            TEXT    NOT NULL,                  -- canonical JSON of output-changing parameters
  generator_version TEXT    NOT NULL,
  passes            INTEGER NOT NULL CHECK (passes >= 0),
  stop_reason       TEXT    NOT NULL,
  seconds           REAL    NOT NULL,                  -- wall time of the optimization
  created_at        TEXT    NOT NULL,                  -- UTC, ISO 8601
  d_min             REAL    NOT NULL,                  -- global mindist d_X (toroidal)
  delta_min         REAL    NOT NULL,                  -- d_X / d_max
  d_avg             REAL    NOT NULL,                  -- average local mindist
  delta_avg         REAL    NOT NULL,                  -- d_avg / d_max
  -- Last, so that queries on the columns above never read the BLOB's pages.
  points            BLOB    NOT NULL CHECK (length(points) = 16 * n),
  UNIQUE (method, n, seed, params)
);

-- v4 small-n restarts
-- What the restarts of a run below its delta_X target did (docs/small-n.md).
ALTER TABLE point_set ADD COLUMN restarts INTEGER NOT NULL DEFAULT 0 CHECK (restarts >= 0);
ALTER TABLE point_set ADD COLUMN best_attempt INTEGER NOT NULL DEFAULT 0 CHECK (best_attempt >= 0);

-- The runtime's lookup: one best set per (n, method, seed).
CREATE INDEX point_set_by_n ON point_set (n, method, seed, delta_avg);

-- A split of one set into k subsets of m = n / k points each (k >= 2; k = 1
-- is the set itself and has no row). `permutation` lists the set's point
-- indices so that subset j is positions [j*m, (j+1)*m).
CREATE TABLE point_partition (
  partition_id          INTEGER PRIMARY KEY,
  set_id                INTEGER NOT NULL REFERENCES point_set (set_id) ON DELETE CASCADE,
  k                     INTEGER NOT NULL CHECK (k >= 2),
  method                TEXT    NOT NULL,          -- 'greedy' or 'refined'
  params                TEXT    NOT NULL,          -- canonical JSON of output-changing parameters
  generator_version     TEXT    NOT NULL,
  seconds               REAL    NOT NULL,          -- wall time of the partitioning
  created_at            TEXT    NOT NULL,          -- UTC, ISO 8601
  subset_delta_min_min  REAL    NOT NULL,          -- the worst subset's delta_X
  subset_delta_min_mean REAL    NOT NULL,
  subset_delta_avg_min  REAL    NOT NULL,
  subset_delta_avg_mean REAL    NOT NULL,
  permutation           BLOB    NOT NULL,          -- n x uint32, little-endian
  UNIQUE (set_id, k, method, params)
);

CREATE INDEX point_partition_by_set ON point_partition (set_id, k);

-- Exact statistics of each subset, normalized by the subset's own d_max
-- (that of m = n / k points).
CREATE TABLE partition_subset (
  partition_id INTEGER NOT NULL REFERENCES point_partition (partition_id) ON DELETE CASCADE,
  subset       INTEGER NOT NULL CHECK (subset >= 0),  -- j, 0-based
  d_min        REAL    NOT NULL,
  delta_min    REAL    NOT NULL,
  d_avg        REAL    NOT NULL,
  delta_avg    REAL    NOT NULL,
  PRIMARY KEY (partition_id, subset)
) WITHOUT ROWID;

-- Spectral summary of the sets of one (method, n), from `fpo spectrum`
-- (definitions: data-schema/README.md).
CREATE TABLE spectrum_summary (
  method                TEXT    NOT NULL,
  n                     INTEGER NOT NULL,
  size                  INTEGER NOT NULL,   -- S: frequencies k in [-S/2, S/2)^2
  sets                  INTEGER NOT NULL,   -- periodograms averaged
  seeds                 TEXT    NOT NULL,   -- the seeds used, as a list
  effective_nyquist     REAL,               -- in units of sqrt(n); NULL if not reached below S/2
  oscillation           REAL    NOT NULL,   -- the largest RAPS value over rings >= 1
  oscillation_frequency REAL    NOT NULL,   -- where it lies, in units of sqrt(n)
  generator_version     TEXT    NOT NULL,
  created_at            TEXT    NOT NULL,
  PRIMARY KEY (method, n, size)
) WITHOUT ROWID;

-- Zone-plate test renders from `fpo zoneplate`: the MSE of each
-- reconstruction against its analytic reference.
CREATE TABLE zoneplate_result (
  method            TEXT    NOT NULL,
  n                 INTEGER NOT NULL,
  spp               INTEGER NOT NULL,       -- samples per pixel
  filter            TEXT    NOT NULL,       -- 'box' or 'gaussian'
  width             INTEGER NOT NULL,       -- image of width x width pixels
  alpha             REAL    NOT NULL,       -- f = (1 + cos(alpha r^2)) / 2, r in pixels from the centre
  sets              INTEGER NOT NULL,
  mse               REAL    NOT NULL,
  generator_version TEXT    NOT NULL,
  created_at        TEXT    NOT NULL,
  PRIMARY KEY (method, n, spp, filter, width)
) WITHOUT ROWID;

-- The basic question: how good is each set?
CREATE VIEW set_quality AS
SELECT set_id, method, n, seed, passes, stop_reason,
       delta_min, delta_avg, d_min, d_avg, seconds
FROM point_set
ORDER BY method, n, seed, set_id;

-- The same per (method, n).
CREATE VIEW quality_summary AS
SELECT method, n,
       count(*)         AS sets,
       min(delta_min)   AS delta_min_min,
       avg(delta_min)   AS delta_min_mean,
       max(delta_min)   AS delta_min_max,
       min(delta_avg)   AS delta_avg_min,
       avg(delta_avg)   AS delta_avg_mean,
       max(delta_avg)   AS delta_avg_max,
       avg(passes)      AS passes_mean,
       avg(seconds)     AS seconds_mean
FROM point_set
GROUP BY method, n
ORDER BY method, n;

-- One row per partition: its set, k, method and the worst and mean subset.
CREATE VIEW partition_quality AS
SELECT p.partition_id, p.set_id, s.method AS set_method, s.n, s.seed, p.k, p.method,
       p.subset_delta_min_min, p.subset_delta_min_mean,
       p.subset_delta_avg_min, p.subset_delta_avg_mean, p.seconds
FROM point_partition AS p JOIN point_set AS s USING (set_id)
ORDER BY s.method, s.n, p.k, p.method, s.seed;

-- The worst subset per (set method, n, k, partition method): one query.
CREATE VIEW partition_summary AS
SELECT set_method, n, k, method,
       count(*)                   AS partitions,
       min(subset_delta_min_min)  AS worst_subset_delta_min,
       avg(subset_delta_min_min)  AS worst_subset_delta_min_mean,
       avg(subset_delta_min_mean) AS subset_delta_min_mean,
       avg(subset_delta_avg_mean) AS subset_delta_avg_mean,
       avg(seconds)               AS seconds_mean
FROM partition_quality
GROUP BY set_method, n, k, method
ORDER BY set_method, n, k, method;

-- The paper's comparison table, one row per (method, n), from SQL alone:
-- mean delta_X and delta_avg, effective Nyquist (the largest spectrum size
-- measured), and the method's box-filter zone-plate MSE at 16 samples per
-- pixel (rendered with its sets of n = 16).
CREATE VIEW method_comparison AS
SELECT q.method, q.n, q.sets,
       q.delta_min_mean AS delta_min,
       q.delta_avg_mean AS delta_avg,
       (SELECT s.effective_nyquist FROM spectrum_summary AS s
         WHERE s.method = q.method AND s.n = q.n ORDER BY s.size DESC LIMIT 1) AS effective_nyquist,
       (SELECT z.mse FROM zoneplate_result AS z
         WHERE z.method = q.method AND z.spp = 16 AND z.filter = 'box'
         ORDER BY z.width DESC LIMIT 1) AS zoneplate_mse_spp16
FROM quality_summary AS q
ORDER BY q.n, q.delta_min_mean;

-- v4 render benchmark
-- `fpo render-bench`: per (integrand, sampler, spp, image width, scene seed)
-- the MSE of per-pixel estimates against their reference values, over
-- `seeds` independent images (definitions: data-schema/README.md).
CREATE TABLE render_bench_result (
  integrand         TEXT    NOT NULL,  -- 'zoneplate-pixel', 'disc-edge', 'smooth', 'pixel-x-light', 'half-plane', 'square-light'
  sampler           TEXT    NOT NULL,  -- 'random', 'jittered', 'owen-sobol', 'fpo', 'fpo+d4', 'fpo+baker', ...
  spp               INTEGER NOT NULL,  -- samples per pixel
  width             INTEGER NOT NULL,  -- image of width x width pixels
  scene_seed        INTEGER NOT NULL,  -- the integrands' per-pixel parameters
  seeds             INTEGER NOT NULL,  -- independent images: sampler seeds 0 .. seeds-1
  mse               REAL    NOT NULL,  -- mean over the images of the mean over pixels of (estimate - reference)^2
  mse_stderr        REAL    NOT NULL,  -- standard error of mse over the images
  mean_error        REAL    NOT NULL,  -- mean of (estimate - reference) over pixels and images
  mean_error_stderr REAL    NOT NULL,  -- its standard error: |mean_error| within ~3 of these if unbiased
  ratio_to_random   REAL,              -- mse / mse of 'random' in the same run; NULL without it
  ratio_stderr      REAL,
  sets              TEXT,              -- the stored sets behind 'fpo...' samplers, e.g. 'fpo-global seeds 0-3'
  generator_version TEXT    NOT NULL,
  created_at        TEXT    NOT NULL,
  PRIMARY KEY (integrand, sampler, spp, width, scene_seed)
) WITHOUT ROWID;

-- Which sampler wins where: every result ranked by MSE within its
-- (integrand, spp, width, scene seed); `winner` is the lowest MSE, and
-- `tied_with_winner` is 1 when the MSE is within 2 combined standard errors
-- of the winner's ((mse - best)^2 <= 4 (se^2 + se_best^2)).
CREATE VIEW render_bench_ranking AS
SELECT integrand, spp, width, scene_seed, sampler,
       rank() OVER w                        AS rank,
       first_value(sampler) OVER w          AS winner,
       mse, mse_stderr, ratio_to_random,
       mse / first_value(mse) OVER w        AS mse_over_winner,
       (mse - first_value(mse) OVER w) * (mse - first_value(mse) OVER w)
         <= 4 * (mse_stderr * mse_stderr + first_value(mse_stderr) OVER w * first_value(mse_stderr) OVER w)
                                            AS tied_with_winner
FROM render_bench_result
WINDOW w AS (PARTITION BY integrand, spp, width, scene_seed ORDER BY mse, sampler)
ORDER BY integrand, spp, width, scene_seed, rank;

-- The FPO sampler against the references, one row per (integrand, spp,
-- width, scene seed): MSE ratios below 1 mean 'fpo' wins.
CREATE VIEW render_bench_fpo AS
SELECT f.integrand, f.spp, f.width, f.scene_seed,
       f.mse                                                   AS fpo_mse,
       f.ratio_to_random                                       AS fpo_over_random,
       f.mse / (SELECT o.mse FROM render_bench_result AS o
                 WHERE o.sampler = 'owen-sobol' AND o.integrand = f.integrand AND o.spp = f.spp
                   AND o.width = f.width AND o.scene_seed = f.scene_seed) AS fpo_over_owen_sobol,
       f.mse / (SELECT j.mse FROM render_bench_result AS j
                 WHERE j.sampler = 'jittered' AND j.integrand = f.integrand AND j.spp = f.spp
                   AND j.width = f.width AND j.scene_seed = f.scene_seed) AS fpo_over_jittered
FROM render_bench_result AS f
WHERE f.sampler = 'fpo'
ORDER BY f.integrand, f.spp, f.width, f.scene_seed;

-- v4 stratification
-- Exact stratification flags and irregularity measures of each set, from
-- `fpo stratification` (definitions: data-schema/README.md, "Stratification").
CREATE TABLE set_stratification (
  set_id            INTEGER PRIMARY KEY REFERENCES point_set (set_id) ON DELETE CASCADE,
  stratified_x      INTEGER NOT NULL CHECK (stratified_x IN (0, 1)),  -- one point per 1/n column
  stratified_y      INTEGER NOT NULL CHECK (stratified_y IN (0, 1)),  -- one point per 1/n row
  net               INTEGER NOT NULL CHECK (net IN (0, 1)),           -- a (0,m,2)-net in base 2 (n = 2^m)
  psi6              REAL    NOT NULL,   -- global hexatic order |mean_j psi6_j|
  psi6_local        REAL    NOT NULL,   -- mean_j |psi6_j|
  spectrum_size     INTEGER NOT NULL,   -- S of the periodogram behind spectrum_peak
  spectrum_peak     REAL    NOT NULL,   -- max over k != 0 of P(k) / RAPS(round |k|)
  generator_version TEXT    NOT NULL,
  created_at        TEXT    NOT NULL
);

-- The stratification trade per (method, n): spacing, regularity and the
-- stratification every set of the group has (1 = all sets).
CREATE VIEW stratification_summary AS
SELECT p.method, p.n, COUNT(*) AS sets,
       AVG(p.delta_min) AS delta_min, MIN(p.delta_min) AS delta_min_worst,
       AVG(p.delta_avg) AS delta_avg, MIN(p.delta_avg) AS delta_avg_worst,
       AVG(s.psi6) AS psi6, AVG(s.psi6_local) AS psi6_local, AVG(s.spectrum_peak) AS spectrum_peak,
       MIN(s.stratified_x) AS stratified_x, MIN(s.stratified_y) AS stratified_y, MIN(s.net) AS net,
       AVG(p.seconds) AS seconds
FROM point_set AS p JOIN set_stratification AS s USING (set_id)
GROUP BY p.method, p.n
ORDER BY p.n, p.method;

-- v4 nested orders
-- Nested (progressive) orders of a stored set: a permutation whose every
-- power-of-two prefix is a well-spaced set (docs/progressive.md).
CREATE TABLE point_order (
  order_id               INTEGER PRIMARY KEY,
  set_id                 INTEGER NOT NULL REFERENCES point_set (set_id) ON DELETE CASCADE,
  method                 TEXT    NOT NULL,  -- 'greedy', 'halving' or 'progressive'
  params                 TEXT    NOT NULL,  -- canonical JSON of output-changing parameters
  generator_version      TEXT    NOT NULL,
  seconds                REAL    NOT NULL,  -- wall time of making the order (and moving the points)
  created_at             TEXT    NOT NULL,  -- UTC, ISO 8601
  worst_prefix_delta_min REAL    NOT NULL,  -- min delta_X over the stored prefixes with m >= min(16, n)
  worst_prefix_delta_avg REAL    NOT NULL,  -- min delta-bar over the same prefixes
  permutation            BLOB    NOT NULL,  -- n x uint32, little-endian: position i holds point permutation[i]
  UNIQUE (set_id, method, params)
);

CREATE INDEX point_order_by_set ON point_order (set_id);

-- Exact statistics (fpo_measure) of the first m points of each order, for m
-- every power of two from 2 up to n and m = n, normalized by d_max of m points.
CREATE TABLE order_prefix (
  order_id  INTEGER NOT NULL REFERENCES point_order (order_id) ON DELETE CASCADE,
  m         INTEGER NOT NULL CHECK (m >= 2),
  d_min     REAL    NOT NULL,
  delta_min REAL    NOT NULL,
  d_avg     REAL    NOT NULL,
  delta_avg REAL    NOT NULL,
  PRIMARY KEY (order_id, m)
) WITHOUT ROWID;

-- One row per (order, prefix).
CREATE VIEW prefix_quality AS
SELECT s.set_id, s.method AS set_method, s.n, s.seed, o.order_id, o.method AS order_method,
       p.m, p.delta_min, p.delta_avg
FROM order_prefix AS p
JOIN point_order AS o USING (order_id)
JOIN point_set AS s USING (set_id)
ORDER BY s.n, s.method, o.method, s.seed, p.m;

-- v5 screen keys
-- Optimised per-pixel randomisation keys for the screen-space sampler
-- (docs/internals/screen-space.md), from `fpo screen-keys`: one row per
-- T x T tile of keys over the candidate sets of one (method, n). The sets
-- are listed in screen_keys_set (key order); n = 1 has none (the single
-- point (0, 0)). Deleting a listed set deletes the tile (its keys name it).
CREATE TABLE screen_keys (
  keys_id            INTEGER PRIMARY KEY,
  method             TEXT    NOT NULL,  -- the candidate sets' method, e.g. 'fpo-net'
  n                  INTEGER NOT NULL CHECK (n >= 1 AND n <= 65536),  -- spp: the candidate sets' size
  tile               INTEGER NOT NULL CHECK (tile IN (4, 8, 16, 32, 64, 128, 256)),  -- T
  shift              TEXT    NOT NULL CHECK (shift IN ('xor', 'toroidal')),
  set_count          INTEGER NOT NULL CHECK (set_count >= 1 AND set_count <= 65536),  -- S (1 for n = 1)
  params             TEXT    NOT NULL,  -- canonical JSON of the optimiser's options
  objective          REAL    NOT NULL,  -- held-out blurred error energy of the keys
  objective_shuffled REAL    NOT NULL,  -- the same keys shuffled over the tile
  generator_version  TEXT    NOT NULL,
  seconds            REAL    NOT NULL,  -- wall time of the optimisation
  created_at         TEXT    NOT NULL,  -- UTC, ISO 8601
  keys               BLOB    NOT NULL CHECK (length(keys) = 10 * tile * tile),
                     -- T^2 records, row-major: uint16 set, uint32 x digits, uint32 y digits (LE)
  UNIQUE (method, n, tile, shift, params)
);

-- The candidate sets of a key tile: position p is the key's set number p.
CREATE TABLE screen_keys_set (
  keys_id  INTEGER NOT NULL REFERENCES screen_keys (keys_id) ON DELETE CASCADE,
  position INTEGER NOT NULL CHECK (position >= 0 AND position < 65536),
  set_id   INTEGER NOT NULL REFERENCES point_set (set_id) ON DELETE CASCADE,
  PRIMARY KEY (keys_id, position)
) WITHOUT ROWID;

CREATE INDEX screen_keys_set_by_set ON screen_keys_set (set_id);

-- A listed set must be of the tile's method and n.
CREATE TRIGGER screen_keys_set_matches BEFORE INSERT ON screen_keys_set
WHEN NOT EXISTS (SELECT 1 FROM screen_keys AS k JOIN point_set AS s
                 WHERE k.keys_id = NEW.keys_id AND s.set_id = NEW.set_id AND s.method = k.method AND s.n = k.n)
BEGIN
  SELECT RAISE(ABORT, 'screen_keys_set: the set is not of the key tile''s method and n');
END;

-- A tile whose set is gone is deleted with it (its keys name the set).
CREATE TRIGGER screen_keys_set_gone AFTER DELETE ON screen_keys_set
BEGIN
  DELETE FROM screen_keys WHERE keys_id = OLD.keys_id;
END;
