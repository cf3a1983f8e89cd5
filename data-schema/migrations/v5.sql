-- SPDX-License-Identifier: MIT
-- Upgrades a version 4 store to version 5 (see data-schema/README.md).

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

PRAGMA user_version = 5;
