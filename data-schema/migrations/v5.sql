-- SPDX-License-Identifier: MIT
-- Upgrades a version 4 store to version 5 (see data-schema/README.md).

-- v5 prefix balance
-- The worst prefix balance of each nested order (docs/progressive.md,
-- "Prefix balance"). SQL cannot compute it: the orders already stored get
-- NULL here, and the fpo that runs this migration (fpo upgrade, generate,
-- order, merge) fills them in the same transaction.
ALTER TABLE point_order ADD COLUMN worst_prefix_balance REAL CHECK (worst_prefix_balance >= 0);

PRAGMA user_version = 5;
