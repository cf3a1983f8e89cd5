// SPDX-License-Identifier: MIT
// The sampler's parts of fpotiles._core: sample.cpp (tables over numpy
// arrays) and sampler_api.cpp (the library's fpo_sampler).
#pragma once

#include <nanobind/nanobind.h>

void bind_sample(nanobind::module_& m);
void bind_sampler_api(nanobind::module_& m);  // sampler_api.cpp
