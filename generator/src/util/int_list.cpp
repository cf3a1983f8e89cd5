// SPDX-License-Identifier: GPL-3.0-or-later
#include "util/int_list.h"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_set>

namespace fpo::gen {

namespace {

constexpr std::size_t kMaxListLength = 1'000'000;

[[noreturn]] void fail(std::string_view text, const std::string& why) {
  throw std::invalid_argument("'" + std::string(text) + "': " + why);
}

}  // namespace

std::uint64_t parse_uint(std::string_view text) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec == std::errc::invalid_argument || ptr != end) fail(text, "not a non-negative integer");
  if (ec == std::errc::result_out_of_range) fail(text, "too large");
  return value;
}

double parse_double(std::string_view text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) fail(text, "not a finite number");
  return value;
}

std::vector<std::uint64_t> parse_int_list(std::string_view text) {
  if (text.empty()) fail(text, "empty list");
  std::vector<std::uint64_t> values;
  std::unordered_set<std::uint64_t> seen;
  auto add = [&](std::uint64_t v) {
    if (seen.insert(v).second) values.push_back(v);
    if (values.size() > kMaxListLength) fail(text, "more than a million values");
  };

  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string_view item = text.substr(start, comma - start);
    start = comma + 1;
    if (item.empty()) fail(text, "empty item in list");

    // A..B[:pow2|:STEP] or A-B, else a single value.
    std::string_view lo_text = item, hi_text, step_text;
    if (const auto dots = item.find(".."); dots != std::string_view::npos) {
      lo_text = item.substr(0, dots);
      hi_text = item.substr(dots + 2);
      if (const auto colon = hi_text.find(':'); colon != std::string_view::npos) {
        step_text = hi_text.substr(colon + 1);
        hi_text = hi_text.substr(0, colon);
        // "100..102:" is a typo, not step 1.
        if (step_text.empty()) fail(item, "empty step after ':' (give a step or 'pow2')");
      }
    } else if (const auto dash = item.find('-'); dash != std::string_view::npos && dash > 0) {
      lo_text = item.substr(0, dash);
      hi_text = item.substr(dash + 1);
    } else {
      add(parse_uint(item));
      continue;
    }

    const std::uint64_t lo = parse_uint(lo_text), hi = parse_uint(hi_text);
    if (lo > hi) fail(item, "range runs backwards");
    if (step_text == "pow2") {
      for (std::uint64_t v = 1; v <= hi && v != 0; v <<= 1)
        if (v >= lo) add(v);
      continue;
    }
    const std::uint64_t step = step_text.empty() ? 1 : parse_uint(step_text);
    if (step == 0) fail(item, "step must be positive (or 'pow2')");
    if ((hi - lo) / step >= kMaxListLength) fail(item, "more than a million values");
    for (std::uint64_t v = lo;; v += step) {
      add(v);
      if (hi - v < step) break;
    }
  }
  return values;
}

}  // namespace fpo::gen
