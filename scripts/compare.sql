-- SPDX-License-Identifier: MIT
-- The paper's comparison table from a store: sqlite3 STORE < scripts/compare.sql
-- delta = mindist / d_max (toroidal); nyquist in units of sqrt(n);
-- zoneplate = box-filter MSE at 16 samples per pixel; — where a method and n
-- have no spectrum or zone plate stored.
.mode box
SELECT method, n, sets,
       printf('%.3f', delta_min)            AS "δ_X",
       printf('%.3f', delta_avg)            AS "δ̄_X",
       CASE WHEN effective_nyquist IS NULL THEN '—'
            ELSE printf('%.3f', effective_nyquist) END   AS "ν_eff",
       CASE WHEN zoneplate_mse_spp16 IS NULL THEN '—'
            ELSE printf('%.2e', zoneplate_mse_spp16) END AS "zone-plate MSE"
FROM method_comparison
WHERE n > 16
ORDER BY n, delta_min;
