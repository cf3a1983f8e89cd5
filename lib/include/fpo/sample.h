// SPDX-License-Identifier: MIT
/*
 * fpo-tiles sampler — the specification, header-only.
 *
 * Sample `index` of pixel (px, py) in dimension `dim`, computed from a flat
 * float32 table of stored point sets. This header is C99 and C++, includes
 * only <stddef.h> and <stdint.h>, allocates nothing and touches no SQLite, so
 * a GPU kernel, a shader port or a vectorized Python port can compute the
 * very samples the library's fpo_sampler gives (the library builds such a
 * table and calls these functions). Every formula is written out below; a
 * port that follows them with uint32 and IEEE-754 binary32 arithmetic
 * (round to nearest even, no fast-math, no flush of the table's values)
 * reproduces the samples bit for bit.
 *
 * Define FPO_HOST_DEVICE before including to qualify every function, e.g.
 *   `#define FPO_HOST_DEVICE __host__ __device__`
 * for CUDA or HIP. It is empty by default. The table format's macros are in
 * fpo/sample_format.h, which this header includes (copy both).
 *
 * Entry points (what a GPU kernel or a port calls; every other function is
 * a stage of these, exposed so ports and tests can check each formula):
 *   fpo_sample_table_check(table, words)  once, after loading a table
 *   fpo_sample_find(table, spp)           the entry serving spp, -1 if none
 *   fpo_sample_2d(table, e, px, py, index, dim, seed, out_xy)
 *   fpo_sample_1d(table, e, px, py, index, dim, seed)
 *   fpo_sample_2d_frame / fpo_sample_1d_frame   the same with a frame index
 *                                         (fpo_sample_2d is frame 0)
 * and, for a sampler that keeps a pixel sample's key across dimensions (as
 * fpo::PixelSampler does), fpo_sample_pixel_key(), fpo_sample_dim_key(),
 * fpo_sample_2d_dim_keyed() and fpo_sample_1d_keyed().
 *
 * ---- The table --------------------------------------------------------------
 *
 * An array t[0 .. W) of float32 words, little-endian when stored in a file.
 * Integer fields are stored as float values, exact because every integer in
 * a table is below 2^24 (so is W); read them with a float-to-uint32
 * conversion.
 *
 *   t[0] = 1, 2, 3 or 4         table format version: 4 when any entry has
 *                               FPO_SAMPLE_FLAG_SCREEN (a version-3 reader,
 *                               which knows no key tiles, must refuse it),
 *                               else 3 when any entry has
 *                               FPO_SAMPLE_FLAG_STRATA_XOR (a version-2
 *                               reader, which knows no XOR shift, must
 *                               refuse it: it would serve other samples),
 *                               else 2 when any entry has a STRATA flag (a
 *                               version-1 reader, which knows no strata, must
 *                               refuse it), else 1. The words are laid out
 *                               alike in all four.
 *   t[1] = W                    total words, header included
 *   t[2] = E                    number of entries, E >= 1
 *   t[3] = 6                    words per entry (FPO_SAMPLE_ENTRY_WORDS)
 *   entry e (0 <= e < E) at b = 4 + 6e:
 *   t[b+0] = spp                samples per pixel this entry serves,
 *                               1 <= spp <= 65536;
 *                               entries are in strictly ascending spp
 *   t[b+1] = n                  points per stored set (the stride), n >= spp
 *   t[b+2] = S                  number of sets, 1 <= S <= 65536
 *   t[b+3] = O                  word offset of the entry's points
 *   t[b+4] = 1.0f / spp         in float32 (one correctly rounded division),
 *                               used by the 1D sample
 *   t[b+5] = flags              FPO_SAMPLE_FLAG_* bits
 *   point i (0 <= i < n) of set s (0 <= s < S): x = t[O + 2(s n + i)],
 *                                               y = t[O + 2(s n + i) + 1],
 *   each in [0,1). A sample uses points 0 .. spp-1 of a set. Entries may share
 *   point data (equal n and O).
 *   Strata entries (flags has FPO_SAMPLE_FLAG_STRATA_PIXEL or _ALL; then
 *   n = spp) are followed by their stratum bounds, 2 spp words at
 *   B = O + 2 n S: for each stratum k of [0, spp),
 *     lo[k] = t[B + 2k]     the smallest float32 >= k / spp
 *     hi[k] = t[B + 2k + 1] the largest float32 < (k + 1) / spp
 *   (exact: floor(z spp) = k in real arithmetic for every float32 z in
 *   [lo[k], hi[k]], and for no other). Such entries share no point data.
 *   Screen entries (flags has FPO_SAMPLE_FLAG_SCREEN; no other flag but
 *   SCREEN_XOR; n = spp) are followed by their key tile at K = O + 2 n S:
 *     t[K] = T              the tile side, a power of two in [4, 256]
 *     record r = ly T + lx (0 <= lx, ly < T), 3 words at K + 1 + 3r:
 *     s = t[K+1+3r]         the key's set, an integer in [0, S)
 *     OX = t[K+2+3r], OY = t[K+3+3r]   its offsets, integers in [0, 2^24)
 *   Such entries share no point data; their sets are the key tile's
 *   candidates in key order (spp 1: S = 1, the point (0, 0)).
 *
 * Flags: FPO_SAMPLE_FLAG_PREFIX — the store has no set of spp points; the
 * entry serves the first spp points of sets of n > spp points (see
 * fpo_sampler in fpo.h for the rule). FPO_SAMPLE_FLAG_SUBSETS — the sets are
 * the subsets of partitioned stored sets (each a well-spaced set itself).
 * FPO_SAMPLE_FLAG_NESTED (with PREFIX) — the sets' points are in a stored
 * nested order, so the first spp of them are a well-spaced spp-set.
 * FPO_SAMPLE_FLAG_STRATA_PIXEL — every set is n-rooks in the columns c(x0)
 * and rows c(y0) below (each of the spp columns and rows holds one point),
 * and the 2D samples of the pixel dimension dim = FPO_SAMPLE_PIXEL_DIM
 * (0xffffffff, what fpo::PixelSampler::get_pixel_2d() asks for) use the
 * stratum-keeping shift below instead of the toroidal one.
 * FPO_SAMPLE_FLAG_STRATA_ALL — the same for the 2D samples of every
 * dimension. At most one of the two is set.
 * FPO_SAMPLE_FLAG_STRATA_XOR (with _PIXEL or _ALL, which keep their scope;
 * spp = 2^w) — every set is also a base-2 (0,w,2)-net, and the
 * stratum-keeping shift moves stratum indices by XOR instead of addition
 * mod spp (the digital shift below), which keeps the net.
 * FPO_SAMPLE_FLAG_SCREEN — screen-space keys: every pixel's set and offset
 * come from an optimised tile of keys (below), so that neighbouring pixels'
 * errors cancel. FPO_SAMPLE_FLAG_SCREEN_XOR (with SCREEN) — the offsets and
 * the tile's move are digital (XOR), else toroidal.
 *
 * ---- The hash ---------------------------------------------------------------
 *
 * All integer arithmetic is on uint32, modulo 2^32.
 *
 *   mix(x) = x ^= x >> 17; x *= 0xed5ad4bb;
 *            x ^= x >> 11; x *= 0xac4c1b51;
 *            x ^= x >> 15; x *= 0x31848bab;
 *            x ^ (x >> 14)
 *            (Wellons' "triple32": a bijection, near-ideal avalanche)
 *   G = 0x9e3779b9
 *   seed_key(seed)          = mix(seed + G)
 *   pixel_key(px, py, seed) = mix(mix(seed_key(seed) ^ (px + 2G)) ^ (py + 3G))
 *   H = dim_key(P, dim)     = mix(P ^ (dim + 4G)),  P = pixel_key(px, py, seed)
 *
 * Each step is a bijection of the running word given the new input, so two
 * pixels of one row (or one column), or two dimensions of one pixel, never
 * share a key. From H, per (pixel, dimension, seed):
 *
 *   a = mix(H ^ 0x68e31da4),  b = mix(H ^ 0xb5297a4d)
 *   (a) the set:    s = ((((a & 0xff) << 8) | (b & 0xff)) * S) >> 16
 *                   (16 hash bits scaled to [0, S); no division)
 *   (b) the shift:  u = (a >> 8) * 2^-24,  v = (b >> 8) * 2^-24
 *                   (exact float32 values in [0,1) on a 2^-24 grid, from
 *                   bits that (a) does not use)
 *   (c) the index:  j = permute(index, spp, H)
 *
 * ---- The permutation --------------------------------------------------------
 *
 * permute(i, l, p) is a bijection of [0, l) for each key p (1 <= l <= 2^16),
 * after Kensler's "Correlated Multi-Jittered Sampling" (Pixar TM 13-01,
 * 2013): an invertible hash on the w low bits, w the bits of l - 1, walked
 * until it lands below l (cycle walking: since 2^w < 2l, fewer than 2 rounds
 * are expected), then rotated by r = ((p >> 16) * l) >> 16 in [0, l), which
 * needs no division. (Kensler rotates by (i + p) mod l on uint32, which
 * wraps at 2^32 and then is no bijection when l does not divide 2^32; the
 * rotation below cannot wrap.)
 *
 *   m = l - 1; m |= m >> 1; m |= m >> 2; m |= m >> 4; m |= m >> 8; m |= m >> 16
 *   i &= m;  if i >= l: i -= l       (the fold: the identity for i < l)
 *   repeat:
 *     i ^= p;               i *= 0xe170893d;
 *     i ^= p >> 16;         i ^= (i & m) >> 4;
 *     i ^= p >> 8;          i *= 0x0929eb3f;
 *     i ^= p >> 23;         i ^= (i & m) >> 1;
 *     i *= 1 | (p >> 27);   i *= 0x6935fa69;
 *     i ^= (i & m) >> 11;   i *= 0x74dcb303;
 *     i ^= (i & m) >> 2;    i *= 0x9e501cc3;
 *     i ^= (i & m) >> 2;    i *= 0xc860a3df;
 *     i &= m;               i ^= i >> 5;
 *   until i < l
 *   i += ((p >> 16) * l) >> 16;  if i >= l: i -= l
 *   permute = i
 *
 * Every step maps the low w bits through an invertible map that depends on
 * those bits alone, so the loop is a permutation of [0, 2^w) and walking it
 * restricted to [0, l) is a permutation of [0, l). Cost: O(1) expected per
 * element, no table, no state. The fold first maps any index, however
 * large, into [0, l) (an i < l is left as it is), so every index returns a
 * value below l after the same bounded walk as an index below l; only
 * 0 <= i < l is the bijection, an index >= l repeats one of them. Without
 * the fold an i >= l may start on a cycle of the round that lies wholly in
 * [l, 2^w), and the walk would never end.
 *
 * ---- A sample ---------------------------------------------------------------
 *
 *   2D: (x0, y0) = point j of set s;  x = wrap(x0 + u), y = wrap(y0 + v),
 *       wrap(z) = min(z >= 1 ? z - 1 : z, 0x1.fffffep-1), all in float32.
 *   2D with strata (see the STRATA flags): per coordinate, z0 = x0 with the
 *       hash word a (for u), or y0 with b (for v); l = spp; uint32
 *       arithmetic (mod 2^32), float-to-uint32 conversions truncate:
 *         col(q)  = (((q >> 12) * l) + (((q & 0xfff) * l) >> 12)) >> 12
 *                   (= floor(q l / 2^24) exactly, for q < 2^24)
 *         frac(q) = (q * l) & 0xffffff   (= q l mod 2^24)
 *         U = a >> 8                     (u = U 2^-24, as above)
 *         Z = uint32(z0 * 16777216.0f)   (z0 on the 2^-24 grid, exact product)
 *         k = col(Z) + col(U);  if k >= l: k = k - l
 *             (with FPO_SAMPLE_FLAG_STRATA_XOR: k = col(Z) XOR col(U))
 *         R = (frac(Z) + frac(U)) & 0xffffff
 *         z = ((float)k + (float)R * 2^-24) * t[b+4]       (float32)
 *         z = min(max(z, lo[k]), hi[k])
 *       In units of strata, Z is in stratum col(Z) at offset frac(Z) 2^-24
 *       and the shift moves it by col(U) strata plus frac(U) 2^-24 of one:
 *       that is the toroidal shift, except that an offset that would carry
 *       into the next stratum wraps inside (R is mod 2^24). So stratum c
 *       goes to stratum (c + col(U)) mod l, always; the columns of a set
 *       being a permutation (the n-rooks check below), the spp samples of a
 *       pixel and dimension are n-rooks exactly (z lies in [k/l, (k+1)/l) in
 *       real arithmetic: lo and hi are exact), and every point keeps its
 *       neighbours' offsets except across the wrap. The integer steps are
 *       exact and the float32 steps are one add then one multiply, so a
 *       compiler that fuses multiply-adds (nvcc by default) gets the same
 *       bits. Unbiased like the toroidal shift: for a fixed point, U uniform
 *       makes k uniform over the strata and R uniform over the offsets (to
 *       the 2^-24 grid), so z is uniform in [0,1); u and v are independent.
 *       The n-rooks check (done by the library when it builds the table):
 *       in every set, col(uint32(x0 * 2^24)) equals floor(x0 l) in real
 *       arithmetic for every point and is a permutation of [0, l); the same
 *       for y0.
 *   The XOR shift (FPO_SAMPLE_FLAG_STRATA_XOR, l = 2^w): col(Z) is then the
 *       w high bits of Z's 24, and floor(z0 2^a) for a <= w is the a high
 *       bits of col(Z). XOR by the fixed col(U) is a bijection of [0, l)
 *       that flips the same high bits of every stratum index, so it maps
 *       the dyadic intervals [c 2^-a, (c+1) 2^-a) of every level a <= w onto
 *       dyadic intervals of that level; the offset R stays inside its
 *       stratum. A set that is a (0,w,2)-net (every box of 2^a columns by
 *       2^(w-a) rows, a = 0 .. w, of area 1/l holds one point) therefore
 *       stays one: the spp samples of a pixel and dimension are a
 *       (0,w,2)-net, so n-rooks too (a = w and a = 0). Unbiased as the
 *       additive shift: col(U) uniform makes k uniform. The net check (done
 *       by the library when it builds the table, besides the n-rooks check):
 *       in every set, for every a = 0 .. w, the points' pairs
 *       (col(X) >> (w - a), col(Y) >> a), X and Y the Z of x0 and y0, are
 *       all different (a bijection onto [0, 2^a) x [0, 2^(w-a))).
 *   1D: x = min((float(j) + u) * t[b+4], 0x1.fffffep-1), in float32:
 *       the spp samples of a pixel fall one in each stratum [k/spp, (k+1)/spp)
 *       (up to rounding at a stratum's edge), shifted together by u.
 *
 * ---- Screen-space keys (FPO_SAMPLE_FLAG_SCREEN) --------------------------
 *
 * A screen entry replaces (a) and (b): per (pixel, dimension) the set and a
 * first offset are read from the key tile, and the second move g is one
 * per (tile of T x T pixels, dimension, seed, frame f). With SK = seed_key(seed),
 * t = log2 T, and mix, pixel_key_seeded, dim_key as above:
 *   LK   = mix(SK ^ 0x2545f491),    look = dim_key(LK, dim)
 *   lx   = (px + (look & 0xff)) & (T-1),  ly = (py + ((look >> 16) & 0xff)) & (T-1)
 *   (s, OX, OY) = record ly T + lx
 *   FK   = mix(mix(SK ^ 0x5cee5cee) ^ (f + 5G))
 *   GH   = dim_key(pixel_key_seeded(FK, px >> t, py >> t), dim)
 *   GX   = mix(GH ^ 0x68e31da4) >> 8,  GY = mix(GH ^ 0xb5297a4d) >> 8
 *   j    = permute(index, spp, H) as in (c), H = dim_key(P, dim)
 *   (x0, y0) = point j of set s;  X = uint32(x0 * 16777216.0f) (exact
 *       product, truncating conversion), Y likewise
 *   move(z, o) = z ^ o with FPO_SAMPLE_FLAG_SCREEN_XOR, else (z + o) & 0xffffff
 *   x = move(X, move(OX, GX)) * 2^-24,  y = move(Y, move(OY, GY)) * 2^-24
 *       (integers below 2^24, so the float32 values are exact)
 *   1D: the x of the 2D sample of the same (pixel, index, dimension, frame).
 * Unbiased: whatever the keys, GX and GY are uniform 24-bit words over
 * seeds, and move(z, .) is a bijection, so x and y are uniform on the
 * 2^-24 grid. A pixel's spp samples are one stored set under a uniform
 * move, as without keys (the same raw error); the keys only correlate
 * neighbouring pixels. The XOR move maps dyadic intervals onto dyadic
 * intervals, so over base-2 (0,m,2)-nets every pixel's samples are a net.
 * The frame f enters g alone; frame 0 is what fpo_sample_2d gives, and
 * entries without SCREEN ignore f.
 *
 * Why this is unbiased and keeps dimensions apart: for fixed (index, dim),
 * over pixels or seeds the shift (u, v) is uniform, so each sample is
 * uniform in [0,1)^2 (to the 2^-24 grid) whatever the stored points are.
 * Different dimensions get unrelated H: another set, another shift and
 * another pairing of sample indices to points, so products over dimensions
 * average to products of the integrals. Within one pixel and dimension the
 * spp samples are the whole shifted set (or the shifted strata in 1D): that
 * is where the variance reduction comes from.
 */
#ifndef FPO_SAMPLE_H
#define FPO_SAMPLE_H

#include <stddef.h>
#include <stdint.h>

#ifndef FPO_HOST_DEVICE
#define FPO_HOST_DEVICE
#endif

/* Forces the per-sample functions inline where the compiler knows how (a
 * call per sample costs as much as the rest of the sample). Define it empty
 * before including to leave the choice to the compiler. */
#ifndef FPO_SAMPLE_INLINE
#if defined(__GNUC__) && !defined(__CUDACC__) && !defined(__HIPCC__)
#define FPO_SAMPLE_INLINE __attribute__((always_inline))
#else
#define FPO_SAMPLE_INLINE
#endif
#endif

#include "sample_format.h" /* the table format: version, sizes, entry flags, the pixel dimension */

/* The largest float32 below 1, 1 - 2^-24. */
#define FPO_SAMPLE_BELOW_ONE 0.99999994f

#ifdef __cplusplus
extern "C" {
#endif

/* mix(x) above: Wellons' triple32. */
FPO_HOST_DEVICE static inline uint32_t fpo_sample_mix(uint32_t x) {
  x ^= x >> 17;
  x *= 0xed5ad4bbu;
  x ^= x >> 11;
  x *= 0xac4c1b51u;
  x ^= x >> 15;
  x *= 0x31848babu;
  return x ^ (x >> 14);
}

#define FPO_SAMPLE_GOLDEN 0x9e3779b9u

/* seed_key(seed): the same for every sample of a sampler; computed once. */
FPO_HOST_DEVICE static inline uint32_t fpo_sample_seed_key(uint32_t seed) {
  return fpo_sample_mix(seed + FPO_SAMPLE_GOLDEN);
}

/* P from a precomputed seed_key. */
FPO_HOST_DEVICE static inline uint32_t fpo_sample_pixel_key_seeded(uint32_t seed_key, uint32_t px, uint32_t py) {
  const uint32_t h = fpo_sample_mix(seed_key ^ (px + 2u * FPO_SAMPLE_GOLDEN));
  return fpo_sample_mix(h ^ (py + 3u * FPO_SAMPLE_GOLDEN));
}

/* P: computed once per pixel sample by a renderer's sampler. */
FPO_HOST_DEVICE static inline uint32_t fpo_sample_pixel_key(uint32_t px, uint32_t py, uint32_t seed) {
  return fpo_sample_pixel_key_seeded(fpo_sample_seed_key(seed), px, py);
}

/* H: the key of one dimension of one pixel. */
FPO_HOST_DEVICE static inline uint32_t fpo_sample_dim_key(uint32_t pixel_key, uint32_t dim) {
  return fpo_sample_mix(pixel_key ^ (dim + 4u * FPO_SAMPLE_GOLDEN));
}

/* m of permute: the bits of l - 1 (0 for l = 1). */
FPO_HOST_DEVICE static inline uint32_t fpo_sample_permute_mask(uint32_t l) {
  uint32_t m = l - 1u;
  m |= m >> 1;
  m |= m >> 2;
  m |= m >> 4;
  m |= m >> 8;
  return m | (m >> 16);
}

/* The words of permute's key p that a round reads, derived once per key. */
typedef struct fpo_sample_permute_key {
  uint32_t p, p16, p8, p23; /* p, p >> 16, p >> 8, p >> 23 */
  uint32_t odd;             /* 1 | (p >> 27) */
} fpo_sample_permute_key;

FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline fpo_sample_permute_key fpo_sample_permute_key_of(uint32_t p) {
  fpo_sample_permute_key k;
  k.p = p;
  k.p16 = p >> 16;
  k.p8 = p >> 8;
  k.p23 = p >> 23;
  k.odd = 1u | (p >> 27);
  return k;
}

/* One round of permute's invertible hash on the low bits m, from the
 * derived key words. */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline uint32_t fpo_sample_permute_round_keyed(uint32_t i,
                                                                                        const fpo_sample_permute_key* k,
                                                                                        uint32_t m) {
  i ^= k->p;
  i *= 0xe170893du;
  i ^= k->p16;
  i ^= (i & m) >> 4;
  i ^= k->p8;
  i *= 0x0929eb3fu;
  i ^= k->p23;
  i ^= (i & m) >> 1;
  i *= k->odd;
  i *= 0x6935fa69u;
  i ^= (i & m) >> 11;
  i *= 0x74dcb303u;
  i ^= (i & m) >> 2;
  i *= 0x9e501cc3u;
  i ^= (i & m) >> 2;
  i *= 0xc860a3dfu;
  i &= m;
  return i ^ (i >> 5);
}

/* One round of permute's invertible hash on the low bits m; permute repeats
 * it until the value falls below l (cycle walking). Vectorized ports call it
 * lane by lane. */
FPO_HOST_DEVICE static inline uint32_t fpo_sample_permute_round(uint32_t i, uint32_t p, uint32_t m) {
  const fpo_sample_permute_key k = fpo_sample_permute_key_of(p);
  return fpo_sample_permute_round_keyed(i, &k, m);
}

/* permute's rotation r = ((p >> 16) l) >> 16, in [0, l): fixed per key. */
FPO_HOST_DEVICE static inline uint32_t fpo_sample_permute_rotation(uint32_t l, uint32_t p) {
  return ((p >> 16) * l) >> 16;
}

/* permute(i, l, p) with m = fpo_sample_permute_mask(l), the key words and
 * r = fpo_sample_permute_rotation(l, p) given (all fixed per key). */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline uint32_t fpo_sample_permute_rotated(uint32_t i, uint32_t l, uint32_t m,
                                                                                    const fpo_sample_permute_key* k,
                                                                                    uint32_t r) {
  /* Fold any index into [0, l) first: an identity for i < l, and since
   * 2^w < 2l, (i & m) - l is below l. Without it an i >= l could start on a
   * cycle of the round that never comes below l, and the walk would not end. */
  i &= m;
  if (i >= l) i -= l;
  do {
    i = fpo_sample_permute_round_keyed(i, k, m);
  } while (i >= l);
  i += r;
  return i >= l ? i - l : i;
}

/* permute(i, l, p) with m = fpo_sample_permute_mask(l) given. */
FPO_HOST_DEVICE static inline uint32_t fpo_sample_permute_masked(uint32_t i, uint32_t l, uint32_t m, uint32_t p) {
  const fpo_sample_permute_key k = fpo_sample_permute_key_of(p);
  return fpo_sample_permute_rotated(i, l, m, &k, fpo_sample_permute_rotation(l, p));
}

/* permute(i, l, p) above (after Kensler 2013). */
FPO_HOST_DEVICE static inline uint32_t fpo_sample_permute(uint32_t i, uint32_t l, uint32_t p) {
  return fpo_sample_permute_masked(i, l, fpo_sample_permute_mask(l), p);
}

/* The decoded fields of entry e (see the layout above). */
typedef struct fpo_sample_entry {
  uint32_t spp;      /* samples per pixel */
  uint32_t n;        /* points per set (stride) */
  uint32_t sets;     /* S */
  uint32_t offset;   /* O */
  float inv_spp;     /* 1.0f / spp in float32 */
  uint32_t flags;    /* FPO_SAMPLE_FLAG_* */
  uint32_t mask;     /* fpo_sample_permute_mask(spp), derived, not stored */
  uint32_t bounds;   /* O + 2 n S, derived, not stored: the stratum bounds of
                        a strata entry, the key tile K of a screen entry */
  uint32_t tile;     /* screen entries: T = t[K], else 0 */
  uint32_t tile_log; /* screen entries: log2 T, else 0 */
} fpo_sample_entry;

/* Entry e's stored fields and those derived from them alone (tile and
 * tile_log are left 0: they are read from the key tile). */
FPO_HOST_DEVICE static inline fpo_sample_entry fpo_sample_entry_fields_at(const float* table, uint32_t e) {
  const float* b = table + FPO_SAMPLE_HEADER_WORDS + FPO_SAMPLE_ENTRY_WORDS * e;
  fpo_sample_entry r;
  r.spp = (uint32_t)b[0];
  r.n = (uint32_t)b[1];
  r.sets = (uint32_t)b[2];
  r.offset = (uint32_t)b[3];
  r.inv_spp = b[4];
  r.flags = (uint32_t)b[5];
  r.mask = fpo_sample_permute_mask(r.spp);
  r.bounds = r.offset + 2u * r.n * r.sets;
  r.tile = 0u;
  r.tile_log = 0u;
  return r;
}

/* Entry e of a valid table, e < t[2]. Unchecked, for the hot path. */
FPO_HOST_DEVICE static inline fpo_sample_entry fpo_sample_entry_at(const float* table, uint32_t e) {
  fpo_sample_entry r = fpo_sample_entry_fields_at(table, e);
  if (r.flags & FPO_SAMPLE_FLAG_SCREEN) {
    r.tile = (uint32_t)table[r.bounds];
    while ((2u << r.tile_log) <= r.tile) ++r.tile_log;
  }
  return r;
}

/* The index of the entry that serves `spp` in a valid table, or -1 if none
 * does (binary search over the ascending spp). */
FPO_HOST_DEVICE static inline int32_t fpo_sample_find(const float* table, uint32_t spp) {
  uint32_t lo = 0, hi = (uint32_t)table[2];
  while (lo < hi) {
    const uint32_t mid = lo + (hi - lo) / 2u;
    const uint32_t s = (uint32_t)table[FPO_SAMPLE_HEADER_WORDS + FPO_SAMPLE_ENTRY_WORDS * mid];
    if (s == spp) return (int32_t)mid;
    if (s < spp)
      lo = mid + 1u;
    else
      hi = mid;
  }
  return -1;
}

/* z in [0,2) to [0,1): subtract the integer part (0 or 1), clamp below 1.
 * Truncating through int32 keeps compilers from emitting a branch (a select
 * on a float compare becomes one under -ftrapping-math, and it would
 * mispredict half the time); z - 0 is z, so the bits are those of
 * z >= 1 ? z - 1 : z. */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline float fpo_sample_wrap(float z) {
  z -= (float)(int32_t)z;
  return z < FPO_SAMPLE_BELOW_ONE ? z : FPO_SAMPLE_BELOW_ONE;
}

/* The 24 high bits of a hash word as an exact float in [0,1). */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline float fpo_sample_unit(uint32_t word) {
  return (float)(word >> 8) * (1.0f / 16777216.0f);
}

#define FPO_SAMPLE_SALT_U 0x68e31da4u
#define FPO_SAMPLE_SALT_V 0xb5297a4du

/* col(q) of "2D with strata": floor(q l / 2^24) for q < 2^24, l <= 2^16. */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline uint32_t fpo_sample_stratum_of(uint32_t q, uint32_t l) {
  return (((q >> 12) * l) + (((q & 0xfffu) * l) >> 12)) >> 12;
}

/* What one (pixel, dimension) fixes for all its sample indices, derived
 * from its key H and the entry: the hash words a and b, the set's first
 * word, the shift (u, v) and permute's key and rotation. A renderer that
 * draws every index of a pixel in turn derives it once per dimension
 * (fpo::PixelSampler does) instead of once per sample; the samples are the
 * same bits. */
typedef struct fpo_sample_dim_state {
  fpo_sample_permute_key key; /* permute's key p = H, its derived words */
  uint32_t rotation;          /* fpo_sample_permute_rotation(spp, H) */
  uint32_t a, b;              /* mix(H ^ SALT_U), mix(H ^ SALT_V) */
  uint32_t points;            /* word of point 0 of set s: O + 2 s n */
  float u, v;                 /* the toroidal shift: unit(a), unit(b) */
  /* The stratum-keeping shift's parts (strata entries): with U = a >> 8,
   * V = b >> 8, l = spp: col(U), col(V), U l and V l (mod 2^32). */
  uint32_t ucol, vcol, ul, vl;
  /* Screen entries (fpo_sample_screen_state_of): the key's offsets moved by
   * the tile's g, move(OX, GX) and move(OY, GY), 24 bits each. */
  uint32_t sx, sy;
} fpo_sample_dim_state;

/* The state of the dimension whose key is H (see fpo_sample_dim_key). */
FPO_HOST_DEVICE static inline fpo_sample_dim_state fpo_sample_dim_state_of(fpo_sample_entry ent, uint32_t dim_key) {
  fpo_sample_dim_state d;
  uint32_t s;
  d.key = fpo_sample_permute_key_of(dim_key);
  d.rotation = fpo_sample_permute_rotation(ent.spp, dim_key);
  d.a = fpo_sample_mix(dim_key ^ FPO_SAMPLE_SALT_U);
  d.b = fpo_sample_mix(dim_key ^ FPO_SAMPLE_SALT_V);
  s = ((((d.a & 0xffu) << 8) | (d.b & 0xffu)) * ent.sets) >> 16;
  d.points = ent.offset + 2u * s * ent.n;
  d.u = fpo_sample_unit(d.a);
  d.v = fpo_sample_unit(d.b);
  d.ucol = fpo_sample_stratum_of(d.a >> 8, ent.spp);
  d.vcol = fpo_sample_stratum_of(d.b >> 8, ent.spp);
  d.ul = (d.a >> 8) * ent.spp;
  d.vl = (d.b >> 8) * ent.spp;
  d.sx = d.sy = 0u;
  return d;
}

/* j = permute(index, spp, H) of a dimension state. */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline uint32_t fpo_sample_dim_index(fpo_sample_entry ent,
                                                                              const fpo_sample_dim_state* d,
                                                                              uint32_t index) {
  return fpo_sample_permute_rotated(index, ent.spp, ent.mask, &d->key, d->rotation);
}

/* 2D sample `index` (< spp) of a dimension state, toroidal shift. */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline void fpo_sample_2d_state(const float* table, fpo_sample_entry ent,
                                                                         const fpo_sample_dim_state* d, uint32_t index,
                                                                         float* out_xy) {
  const float* p = table + d->points + 2u * fpo_sample_dim_index(ent, d, index);
  out_xy[0] = fpo_sample_wrap(p[0] + d->u);
  out_xy[1] = fpo_sample_wrap(p[1] + d->v);
}

/* 2D sample `index` (< spp) of the dimension whose key is H (see
 * fpo_sample_dim_key), from entry `ent`, with the toroidal shift (what every
 * entry without a STRATA flag serves; fpo_sample_2d_dim_keyed chooses). */
FPO_HOST_DEVICE static inline void fpo_sample_2d_keyed(const float* table, fpo_sample_entry ent, uint32_t dim_key,
                                                       uint32_t index, float* out_xy) {
  const fpo_sample_dim_state d = fpo_sample_dim_state_of(ent, dim_key);
  fpo_sample_2d_state(table, ent, &d, index, out_xy);
}

/* The stratum that stratum c goes to under a shift by ucol = col(U)
 * strata: c + ucol mod spp, or c XOR ucol for an XOR entry (the digital
 * shift, which maps dyadic intervals onto dyadic intervals and so keeps a
 * net a net; both are bijections of the strata). */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline uint32_t fpo_sample_strata_move(fpo_sample_entry ent, uint32_t c,
                                                                                uint32_t ucol) {
  uint32_t k;
  if (ent.flags & FPO_SAMPLE_FLAG_STRATA_XOR) return c ^ ucol;
  k = c + ucol;
  return k >= ent.spp ? k - ent.spp : k;
}

/* The stratum-keeping shift of one coordinate z0 (see "2D with strata")
 * given the shift's parts col(U) and U l (mod 2^32): entry `ent`, stratum
 * bounds at `bounds`. */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline float fpo_sample_strata_shift_by(const float* bounds,
                                                                                 fpo_sample_entry ent, float z0,
                                                                                 uint32_t ucol, uint32_t ul) {
  const uint32_t l = ent.spp, z = (uint32_t)(z0 * 16777216.0f);
  const uint32_t k = fpo_sample_strata_move(ent, fpo_sample_stratum_of(z, l), ucol);
  const uint32_t r = ((z * l) + ul) & 0xffffffu;
  float x, lo, hi;
  x = ((float)k + (float)r * (1.0f / 16777216.0f)) * ent.inv_spp;
  lo = bounds[2u * k];
  hi = bounds[2u * k + 1u];
  x = x > lo ? x : lo;
  return x < hi ? x : hi;
}

/* The same by the hash word `word` (U = word >> 8). */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline float fpo_sample_strata_shift(const float* bounds, fpo_sample_entry ent,
                                                                              float z0, uint32_t word) {
  const uint32_t u = word >> 8;
  return fpo_sample_strata_shift_by(bounds, ent, z0, fpo_sample_stratum_of(u, ent.spp), u * ent.spp);
}

/* 2D sample `index` (< spp) with the stratum-keeping shift, from a strata
 * entry (flags & FPO_SAMPLE_FLAG_STRATA): the same set, index and shift
 * words as fpo_sample_2d_keyed. */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline void fpo_sample_2d_strata_state(const float* table,
                                                                                fpo_sample_entry ent,
                                                                                const fpo_sample_dim_state* d,
                                                                                uint32_t index, float* out_xy) {
  const float* p = table + d->points + 2u * fpo_sample_dim_index(ent, d, index);
  out_xy[0] = fpo_sample_strata_shift_by(table + ent.bounds, ent, p[0], d->ucol, d->ul);
  out_xy[1] = fpo_sample_strata_shift_by(table + ent.bounds, ent, p[1], d->vcol, d->vl);
}

/* The same from the dimension's key H. */
FPO_HOST_DEVICE static inline void fpo_sample_2d_strata_keyed(const float* table, fpo_sample_entry ent,
                                                              uint32_t dim_key, uint32_t index, float* out_xy) {
  const fpo_sample_dim_state d = fpo_sample_dim_state_of(ent, dim_key);
  fpo_sample_2d_strata_state(table, ent, &d, index, out_xy);
}

/* Whether dimension `dim` of entry `ent` uses the stratum-keeping shift. */
FPO_HOST_DEVICE static inline int fpo_sample_uses_strata(fpo_sample_entry ent, uint32_t dim) {
  return (ent.flags & FPO_SAMPLE_FLAG_STRATA_ALL) != 0 ||
         ((ent.flags & FPO_SAMPLE_FLAG_STRATA_PIXEL) != 0 && dim == FPO_SAMPLE_PIXEL_DIM);
}

/* 2D sample `index` of dimension `dim` whose key is H = dim_key(P, dim):
 * the stratum-keeping shift where the entry's flags ask for it for `dim`,
 * else fpo_sample_2d_keyed. */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline void fpo_sample_2d_dim_keyed(const float* table, fpo_sample_entry ent,
                                                                             uint32_t dim_key, uint32_t dim,
                                                                             uint32_t index, float* out_xy) {
  if (fpo_sample_uses_strata(ent, dim))
    fpo_sample_2d_strata_keyed(table, ent, dim_key, index, out_xy);
  else
    fpo_sample_2d_keyed(table, ent, dim_key, index, out_xy);
}

/* 1D sample `index` (< spp) from j = permute(index, spp, H), u = unit(a). */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline float fpo_sample_1d_of(fpo_sample_entry ent, uint32_t j, float u) {
  const float x = ((float)j + u) * ent.inv_spp;
  return x < FPO_SAMPLE_BELOW_ONE ? x : FPO_SAMPLE_BELOW_ONE;
}

/* 1D sample `index` (< spp) of a dimension state. */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline float fpo_sample_1d_state(fpo_sample_entry ent,
                                                                          const fpo_sample_dim_state* d,
                                                                          uint32_t index) {
  return fpo_sample_1d_of(ent, fpo_sample_dim_index(ent, d, index), d->u);
}

/* 1D sample `index` (< spp) of the dimension whose key is H (it needs
 * neither b nor the set). */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline float fpo_sample_1d_keyed(fpo_sample_entry ent, uint32_t dim_key,
                                                                          uint32_t index) {
  const uint32_t j = fpo_sample_permute_masked(index, ent.spp, ent.mask, dim_key);
  return fpo_sample_1d_of(ent, j, fpo_sample_unit(fpo_sample_mix(dim_key ^ FPO_SAMPLE_SALT_U)));
}

/* ---- Screen-space keys (entries with FPO_SAMPLE_FLAG_SCREEN) ------------ */

#define FPO_SAMPLE_SALT_LOOK 0x2545f491u
#define FPO_SAMPLE_SALT_TILE 0x5cee5ceeu

/* LK = mix(seed_key ^ SALT_LOOK): where pixels read the key tile, per seed. */
FPO_HOST_DEVICE static inline uint32_t fpo_sample_screen_look_key(uint32_t seed_key) {
  return fpo_sample_mix(seed_key ^ FPO_SAMPLE_SALT_LOOK);
}

/* FK = mix(mix(seed_key ^ SALT_TILE) ^ (frame + 5G)): the key of the tiles'
 * moves g, per seed and frame. */
FPO_HOST_DEVICE static inline uint32_t fpo_sample_screen_frame_key(uint32_t seed_key, uint32_t frame) {
  return fpo_sample_mix(fpo_sample_mix(seed_key ^ FPO_SAMPLE_SALT_TILE) ^ (frame + 5u * FPO_SAMPLE_GOLDEN));
}

/* The word of pixel (px, py)'s key record in dimension dim: K + 1 + 3 r,
 * r = ly T + lx, (lx, ly) the pixel moved by the per-(seed, dimension)
 * offset look = dim_key(LK, dim) (its low byte for x, byte 2 for y), mod T. */
FPO_HOST_DEVICE static inline uint32_t fpo_sample_screen_record(fpo_sample_entry ent, uint32_t look_key, uint32_t px,
                                                                uint32_t py, uint32_t dim) {
  const uint32_t look = fpo_sample_dim_key(look_key, dim), m = ent.tile - 1u;
  const uint32_t lx = (px + (look & 0xffu)) & m, ly = (py + ((look >> 16) & 0xffu)) & m;
  return ent.bounds + 1u + FPO_SAMPLE_SCREEN_RECORD_WORDS * (ly * ent.tile + lx);
}

/* GH = dim_key(pixel_key_seeded(FK, px >> log2 T, py >> log2 T), dim): the
 * key of the move g of pixel (px, py)'s tile in dimension dim. */
FPO_HOST_DEVICE static inline uint32_t fpo_sample_screen_tile_key(fpo_sample_entry ent, uint32_t frame_key, uint32_t px,
                                                                  uint32_t py, uint32_t dim) {
  return fpo_sample_dim_key(fpo_sample_pixel_key_seeded(frame_key, px >> ent.tile_log, py >> ent.tile_log), dim);
}

/* The move of a 24-bit coordinate z by a 24-bit offset: z XOR o for a
 * SCREEN_XOR entry (digital), else z + o mod 2^24 (toroidal). Both are
 * bijections of [0, 2^24) for a fixed o, and moving by o then by g is
 * moving by move(o, g). */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline uint32_t fpo_sample_screen_move(fpo_sample_entry ent, uint32_t z,
                                                                                uint32_t o) {
  return (ent.flags & FPO_SAMPLE_FLAG_SCREEN_XOR) ? z ^ o : (z + o) & 0xffffffu;
}

/* The state of pixel (px, py)'s dimension dim in a screen entry: permute's
 * key and rotation from H = dim_key(P, dim) (today's), the key record's set
 * and the offsets moved by the tile's g (sx, sy). Fields of the toroidal and
 * strata shifts are not used (0). */
FPO_HOST_DEVICE static inline fpo_sample_dim_state fpo_sample_screen_state_of(const float* table, fpo_sample_entry ent,
                                                                              uint32_t dim_key, uint32_t look_key,
                                                                              uint32_t frame_key, uint32_t px,
                                                                              uint32_t py, uint32_t dim) {
  fpo_sample_dim_state d;
  const uint32_t r = fpo_sample_screen_record(ent, look_key, px, py, dim);
  const uint32_t g = fpo_sample_screen_tile_key(ent, frame_key, px, py, dim);
  d.key = fpo_sample_permute_key_of(dim_key);
  d.rotation = fpo_sample_permute_rotation(ent.spp, dim_key);
  d.a = fpo_sample_mix(g ^ FPO_SAMPLE_SALT_U);
  d.b = fpo_sample_mix(g ^ FPO_SAMPLE_SALT_V);
  d.points = ent.offset + 2u * (uint32_t)table[r] * ent.n;
  d.u = d.v = 0.0f;
  d.ucol = d.vcol = d.ul = d.vl = 0u;
  d.sx = fpo_sample_screen_move(ent, (uint32_t)table[r + 1u], d.a >> 8);
  d.sy = fpo_sample_screen_move(ent, (uint32_t)table[r + 2u], d.b >> 8);
  return d;
}

/* 2D sample `index` (< spp) of a screen state: point j = permute(index,
 * spp, H) of the key's set, each coordinate to 24 bits (truncated: the
 * product by 2^24 is exact), moved by (sx, sy), back to float32 (exact). */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline void fpo_sample_2d_screen_state(const float* table,
                                                                                fpo_sample_entry ent,
                                                                                const fpo_sample_dim_state* d,
                                                                                uint32_t index, float* out_xy) {
  const float* p = table + d->points + 2u * fpo_sample_dim_index(ent, d, index);
  const uint32_t x = fpo_sample_screen_move(ent, (uint32_t)(p[0] * 16777216.0f), d->sx);
  const uint32_t y = fpo_sample_screen_move(ent, (uint32_t)(p[1] * 16777216.0f), d->sy);
  out_xy[0] = (float)x * (1.0f / 16777216.0f);
  out_xy[1] = (float)y * (1.0f / 16777216.0f);
}

/* The screen-key path of fpo_sample_2d_seeded(); the entry by address, so
 * that the other entries' path need not keep a copy of it in memory. */
FPO_HOST_DEVICE static inline void fpo_sample_2d_screen_seeded(const float* table, const fpo_sample_entry* ent,
                                                               uint32_t seed_key, uint32_t px, uint32_t py,
                                                               uint32_t index, uint32_t dim, uint32_t frame,
                                                               float* out_xy) {
  const uint32_t h = fpo_sample_dim_key(fpo_sample_pixel_key_seeded(seed_key, px, py), dim);
  const fpo_sample_dim_state d = fpo_sample_screen_state_of(table, *ent, h, fpo_sample_screen_look_key(seed_key),
                                                            fpo_sample_screen_frame_key(seed_key, frame), px, py, dim);
  fpo_sample_2d_screen_state(table, *ent, &d, index, out_xy);
}

/* 2D sample `index` of pixel (px, py), dimension dim, frame `frame` under
 * the sampler seed whose seed_key(seed) is `seed_key`, from entry `ent`:
 * the one dispatch over every entry kind (screen keys, strata, toroidal).
 * Entries without FPO_SAMPLE_FLAG_SCREEN do not read the frame. Pure: the
 * result depends on the arguments and the table's words alone (no state,
 * no allocation), so any thread or GPU lane may call it on a shared table
 * that stays unchanged while it does.
 * (The screen path is a function of its own, left to the compiler to
 * inline, so that the other entries' path compiles as it would without it.) */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline void fpo_sample_2d_seeded(const float* table, fpo_sample_entry ent,
                                                                          uint32_t seed_key, uint32_t px, uint32_t py,
                                                                          uint32_t index, uint32_t dim, uint32_t frame,
                                                                          float* out_xy) {
  if (ent.flags & FPO_SAMPLE_FLAG_SCREEN) {
    fpo_sample_2d_screen_seeded(table, &ent, seed_key, px, py, index, dim, frame, out_xy);
    return;
  }
  fpo_sample_2d_dim_keyed(table, ent, fpo_sample_dim_key(fpo_sample_pixel_key_seeded(seed_key, px, py), dim), dim,
                          index, out_xy);
}

/* 1D sample: for a screen entry the x of the 2D sample (so it keeps the
 * keys' screen-space structure), else fpo_sample_1d_keyed. */
FPO_HOST_DEVICE FPO_SAMPLE_INLINE static inline float fpo_sample_1d_seeded(const float* table, fpo_sample_entry ent,
                                                                           uint32_t seed_key, uint32_t px, uint32_t py,
                                                                           uint32_t index, uint32_t dim,
                                                                           uint32_t frame) {
  float xy[2];
  if (ent.flags & FPO_SAMPLE_FLAG_SCREEN) {
    fpo_sample_2d_seeded(table, ent, seed_key, px, py, index, dim, frame, xy);
    return xy[0];
  }
  return fpo_sample_1d_keyed(ent, fpo_sample_dim_key(fpo_sample_pixel_key_seeded(seed_key, px, py), dim), index);
}

/* 2D sample `index` of pixel (px, py) in dimension `dim` of frame `frame`
 * (what varies from frame to frame of an animation or an accumulation: the
 * tiles' moves g of a screen entry; other entries ignore it), from entry e
 * of a valid table. fpo_sample_2d() is frame 0. */
FPO_HOST_DEVICE static inline void fpo_sample_2d_frame(const float* table, uint32_t e, uint32_t px, uint32_t py,
                                                       uint32_t index, uint32_t dim, uint32_t seed, uint32_t frame,
                                                       float* out_xy) {
  fpo_sample_2d_seeded(table, fpo_sample_entry_at(table, e), fpo_sample_seed_key(seed), px, py, index, dim, frame,
                       out_xy);
}

/* 1D sample of frame `frame`; fpo_sample_1d() is frame 0. */
FPO_HOST_DEVICE static inline float fpo_sample_1d_frame(const float* table, uint32_t e, uint32_t px, uint32_t py,
                                                        uint32_t index, uint32_t dim, uint32_t seed, uint32_t frame) {
  return fpo_sample_1d_seeded(table, fpo_sample_entry_at(table, e), fpo_sample_seed_key(seed), px, py, index, dim,
                              frame);
}

/* 2D sample `index` of pixel (px, py) in dimension `dim` under sampler seed
 * `seed`, from entry e of a valid table. index < spp; an index >= spp
 * returns too and reads inside the table (permute folds it into [0, spp):
 * the sample of another index), but is not a sample of its own. */
FPO_HOST_DEVICE static inline void fpo_sample_2d(const float* table, uint32_t e, uint32_t px, uint32_t py,
                                                 uint32_t index, uint32_t dim, uint32_t seed, float* out_xy) {
  fpo_sample_2d_frame(table, e, px, py, index, dim, seed, 0u, out_xy);
}

/* 1D sample `index` of pixel (px, py) in dimension `dim`. */
FPO_HOST_DEVICE static inline float fpo_sample_1d(const float* table, uint32_t e, uint32_t px, uint32_t py,
                                                  uint32_t index, uint32_t dim, uint32_t seed) {
  return fpo_sample_1d_frame(table, e, px, py, index, dim, seed, 0u);
}

/* Rule 11 of fpo_sample_table_check for an entry with a SCREEN flag whose
 * sets end at word `last` (= K): 0 if its flags, n and key tile are valid. */
FPO_HOST_DEVICE static inline int fpo_sample_screen_tile_check(const float* table, size_t words, fpo_sample_entry ent,
                                                               size_t last) {
  const uint32_t allowed = FPO_SAMPLE_FLAG_SCREEN | FPO_SAMPLE_FLAG_SCREEN_XOR;
  size_t r, records;
  uint32_t t;
  if ((ent.flags & FPO_SAMPLE_FLAG_SCREEN) == 0 || (ent.flags & ~allowed) != 0 || ent.n != ent.spp) return 1;
  if (last >= words) return 1;
  if (!(table[last] >= (float)FPO_SAMPLE_SCREEN_MIN_TILE && table[last] <= (float)FPO_SAMPLE_SCREEN_MAX_TILE)) return 1;
  t = (uint32_t)table[last];
  if (table[last] != (float)t || (t & (t - 1u)) != 0) return 1;
  records = (size_t)t * t;
  if (words - last - 1u < FPO_SAMPLE_SCREEN_RECORD_WORDS * records) return 1;
  for (r = 0; r < records; ++r) {
    const float* k = table + last + 1u + FPO_SAMPLE_SCREEN_RECORD_WORDS * r;
    if (!(k[0] >= 0.0f && k[0] < (float)ent.sets) || k[0] != (float)(uint32_t)k[0]) return 1;
    if (!(k[1] >= 0.0f && k[1] < 16777216.0f) || k[1] != (float)(uint32_t)k[1]) return 1;
    if (!(k[2] >= 0.0f && k[2] < 16777216.0f) || k[2] != (float)(uint32_t)k[2]) return 1;
  }
  return 0;
}

/* Checks a table of `words` floats before use (a file, a GPU upload):
 * 0 if valid, else the number of the first broken rule:
 *   1 NULL or fewer than 4 + 6 words     2 t[0] is not 1, 2, 3 or 4, is 1
 *                                          in a table with a STRATA flag,
 *                                          below 3 in one with STRATA_XOR,
 *                                          or below 4 in one with SCREEN
 *   3 t[1] != words or words >= 2^24     4 E < 1 or t[3] != 6, or the
 *                                          entries do not fit
 *   5 a field is not a non-negative integer below 2^24, spp, n or S is 0,
 *     or spp or S is above 65536
 *   6 spp values not strictly ascending, or n < spp
 *   7 t[b+4] is not 1.0f / spp
 *   8 a set's points reach outside the table or into the header/entries
 *   9 a point coordinate outside [0,1) (NaN included)
 *  10 a strata entry with both STRATA flags, n != spp, or its stratum
 *     bounds outside the table or not exact (lo[0] = 0, hi[spp-1] =
 *     0x1.fffffep-1, floor(z spp) = k for z = lo[k] and hi[k] in double
 *     arithmetic, hi[k] and lo[k+1] adjacent floats); or STRATA_XOR on an
 *     entry without a STRATA flag or whose spp is not a power of two
 *  11 an entry with SCREEN or SCREEN_XOR that has any other flag, lacks
 *     SCREEN, has n != spp, or whose key tile is outside the table, has a
 *     T that is not a power of two in [4, 256], or a record whose set is
 *     not an integer below S or whose offsets are not integers below 2^24
 * Reads every point once. The n-rooks and net properties of a strata
 * entry's sets are not checked here (they need memory): the library checks
 * them when it builds the table. */
FPO_HOST_DEVICE static inline int fpo_sample_table_check(const float* table, size_t words) {
  uint32_t e, count, prev = 0, dir_end;
  if (table == NULL || words < FPO_SAMPLE_HEADER_WORDS + FPO_SAMPLE_ENTRY_WORDS) return 1;
  if (!(table[0] == 1.0f || table[0] == 2.0f || table[0] == 3.0f || table[0] == 4.0f)) return 2;
  if (words >= FPO_SAMPLE_MAX_WORDS || !(table[1] == (float)words)) return 3;
  if (!(table[2] >= 1.0f && table[2] < (float)FPO_SAMPLE_MAX_WORDS) || table[2] != (float)(uint32_t)table[2] ||
      !(table[3] == (float)FPO_SAMPLE_ENTRY_WORDS))
    return 4;
  count = (uint32_t)table[2];
  dir_end = FPO_SAMPLE_HEADER_WORDS + FPO_SAMPLE_ENTRY_WORDS * count;
  if ((size_t)count > (words - FPO_SAMPLE_HEADER_WORDS) / FPO_SAMPLE_ENTRY_WORDS) return 4;
  for (e = 0; e < count; ++e) {
    const float* b = table + FPO_SAMPLE_HEADER_WORDS + FPO_SAMPLE_ENTRY_WORDS * e;
    int f;
    fpo_sample_entry ent;
    size_t first, last, w;
    for (f = 0; f < 6; ++f) {
      if (f == 4) continue;
      if (!(b[f] >= 0.0f && b[f] < (float)FPO_SAMPLE_MAX_WORDS) || b[f] != (float)(uint32_t)b[f]) return 5;
    }
    ent = fpo_sample_entry_fields_at(table, e);
    if (ent.spp == 0 || ent.n == 0 || ent.sets == 0 || ent.spp > FPO_SAMPLE_MAX_SPP || ent.sets > FPO_SAMPLE_MAX_SETS)
      return 5;
    if ((e > 0 && ent.spp <= prev) || ent.n < ent.spp) return 6;
    prev = ent.spp;
    if (!(ent.inv_spp == 1.0f / (float)ent.spp)) return 7;
    /* n * S <= words / 2 first, so that 2 n S cannot overflow. */
    if ((size_t)ent.n > words / 2u / ent.sets) return 8;
    first = ent.offset;
    last = first + (size_t)2 * ent.n * ent.sets;
    if (first < dir_end || last > words) return 8;
    for (w = first; w < last; ++w)
      if (!(table[w] >= 0.0f && table[w] < 1.0f)) return 9;
    if (ent.flags & FPO_SAMPLE_FLAG_STRATA_XOR) {
      if (table[0] != 3.0f) return 2;
      if ((ent.flags & FPO_SAMPLE_FLAG_STRATA) == 0 || (ent.spp & (ent.spp - 1u)) != 0) return 10;
    }
    if (ent.flags & FPO_SAMPLE_FLAG_STRATA) {
      uint32_t k;
      if (table[0] == 1.0f) return 2;
      if ((ent.flags & FPO_SAMPLE_FLAG_STRATA) == FPO_SAMPLE_FLAG_STRATA || ent.n != ent.spp) return 10;
      if (last + (size_t)2 * ent.spp > words) return 10;
      for (k = 0; k < ent.spp; ++k) {
        const float lo = table[last + 2u * k], hi = table[last + 2u * k + 1u];
        const double l = (double)ent.spp;
        if (!(lo >= 0.0f && lo <= hi && hi < 1.0f)) return 10;
        if (!((double)lo * l >= (double)k && (double)lo * l < (double)k + 1.0)) return 10;
        if (!((double)hi * l >= (double)k && (double)hi * l < (double)k + 1.0)) return 10;
        if (k + 1u < ent.spp) {
          const float next = table[last + 2u * k + 2u], mid = hi + (next - hi) * 0.5f;
          if (!(next > hi && (mid == hi || mid == next))) return 10;
        }
      }
      if (table[last] != 0.0f || table[last + 2u * ent.spp - 1u] != FPO_SAMPLE_BELOW_ONE) return 10;
    }
    if ((ent.flags & (FPO_SAMPLE_FLAG_SCREEN | FPO_SAMPLE_FLAG_SCREEN_XOR)) != 0) {
      if (table[0] != 4.0f) return 2;
      if (fpo_sample_screen_tile_check(table, words, ent, last) != 0) return 11;
    }
  }
  return 0;
}

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* FPO_SAMPLE_H */
