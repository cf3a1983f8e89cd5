/* SPDX-License-Identifier: MIT */
/* fpo/sample_format.h: the sample table's format, the part of the sampler's
 * specification (fpo/sample.h) that fpo.h needs too: the format version,
 * the header and entry sizes, the limits, the entry flags and the pixel
 * dimension. Macros only (no code), so including fpo.h brings in none of
 * sample.h's functions; sample.h includes this file (keep the two side by
 * side when copying them into a GPU project). The layout itself is
 * documented in sample.h ("Table layout"). */
#ifndef FPO_SAMPLE_FORMAT_H
#define FPO_SAMPLE_FORMAT_H

/* The newest table format version sample.h reads (it reads 1 to 4; 3 only
 * in that a table with an XOR entry says so, 4 in that one with a screen
 * entry does). */
#define FPO_SAMPLE_TABLE_VERSION 4
#define FPO_SAMPLE_HEADER_WORDS 4
#define FPO_SAMPLE_ENTRY_WORDS 6
/* Table words (and so every integer field) stay below this. */
#define FPO_SAMPLE_MAX_WORDS 16777216u /* 2^24 */
/* The most samples per pixel, and the most sets, of an entry. */
#define FPO_SAMPLE_MAX_SPP 65536u
#define FPO_SAMPLE_MAX_SETS 65536u

#define FPO_SAMPLE_FLAG_PREFIX 1u
#define FPO_SAMPLE_FLAG_SUBSETS 2u
#define FPO_SAMPLE_FLAG_NESTED 4u
#define FPO_SAMPLE_FLAG_STRATA_PIXEL 8u
#define FPO_SAMPLE_FLAG_STRATA_ALL 16u
#define FPO_SAMPLE_FLAG_STRATA (FPO_SAMPLE_FLAG_STRATA_PIXEL | FPO_SAMPLE_FLAG_STRATA_ALL)
/* With _PIXEL or _ALL: the strata shift uses XOR of the stratum indices
 * instead of addition mod spp (spp a power of two, net sets). */
#define FPO_SAMPLE_FLAG_STRATA_XOR 32u
/* Screen-space keys: the entry's sets are followed by a key tile (sample.h,
 * "Screen-space keys"); no other flag but SCREEN_XOR with it. */
#define FPO_SAMPLE_FLAG_SCREEN 64u
/* With SCREEN: the keys' offsets and the tile's move are digital (XOR of the
 * 24 leading binary digits) instead of toroidal (addition mod 2^24). */
#define FPO_SAMPLE_FLAG_SCREEN_XOR 128u
/* A key tile's side T: a power of two in [MIN, MAX]; 3 words per pixel. */
#define FPO_SAMPLE_SCREEN_MIN_TILE 4u
#define FPO_SAMPLE_SCREEN_MAX_TILE 256u
#define FPO_SAMPLE_SCREEN_RECORD_WORDS 3u

/* The pixel (film position) dimension: fpo::PixelSampler::get_pixel_2d(). */
#define FPO_SAMPLE_PIXEL_DIM 0xffffffffu

#endif /* FPO_SAMPLE_FORMAT_H */
