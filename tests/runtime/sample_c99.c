// SPDX-License-Identifier: MIT
/* fpo/sample.h compiled as C99 (see test_sample_spec.cpp): the same bits as
 * the C++ build. */
#include "fpo/sample.h"

void fpo_test_sample_2d_c99(const float* table, uint32_t e, uint32_t px, uint32_t py, uint32_t index, uint32_t dim,
                            uint32_t seed, float* out);
float fpo_test_sample_1d_c99(const float* table, uint32_t e, uint32_t px, uint32_t py, uint32_t index, uint32_t dim,
                             uint32_t seed);
void fpo_test_sample_2d_frame_c99(const float* table, uint32_t e, uint32_t px, uint32_t py, uint32_t index,
                                  uint32_t dim, uint32_t seed, uint32_t frame, float* out);

void fpo_test_sample_2d_c99(const float* table, uint32_t e, uint32_t px, uint32_t py, uint32_t index, uint32_t dim,
                            uint32_t seed, float* out) {
  fpo_sample_2d(table, e, px, py, index, dim, seed, out);
}

float fpo_test_sample_1d_c99(const float* table, uint32_t e, uint32_t px, uint32_t py, uint32_t index, uint32_t dim,
                             uint32_t seed) {
  return fpo_sample_1d(table, e, px, py, index, dim, seed);
}

void fpo_test_sample_2d_frame_c99(const float* table, uint32_t e, uint32_t px, uint32_t py, uint32_t index,
                                  uint32_t dim, uint32_t seed, uint32_t frame, float* out) {
  fpo_sample_2d_frame(table, e, px, py, index, dim, seed, frame, out);
}
