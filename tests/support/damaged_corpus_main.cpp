// SPDX-License-Identifier: MIT
// fpo_damaged_corpus OUTDIR [--count N] [--seed S]: writes the damaged-store
// corpus (support/damaged_corpus.h) for tests outside this binary (the
// Python package's): OUTDIR/case-NNNN.fpo and a one-line description
// OUTDIR/case-NNNN.txt per case, and the sound base store OUTDIR/base.fpo.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "support/damaged_corpus.h"

namespace {

int usage(const char* why) {
  std::fprintf(stderr, "fpo_damaged_corpus: %s\nusage: fpo_damaged_corpus OUTDIR [--count N] [--seed S]\n", why);
  return 2;
}

// A whole decimal number of at most `max`; false for anything else.
bool parse_number(const char* text, unsigned long long max, unsigned long long& out) {
  if (text == nullptr || *text < '0' || *text > '9') return false;
  char* end = nullptr;
  out = std::strtoull(text, &end, 10);
  return *end == '\0' && out <= max;
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir;
  unsigned long long count = 500, seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--count" || arg == "--seed") {
      unsigned long long value = 0;
      if (i + 1 >= argc || !parse_number(argv[i + 1], arg == "--count" ? 100000ULL : ~0ULL, value))
        return usage((arg + " needs a whole number" + (arg == "--count" ? " up to 100000" : "")).c_str());
      (arg == "--count" ? count : seed) = value;
      ++i;
    } else if (!arg.empty() && arg[0] == '-') {
      return usage(("unknown option " + arg).c_str());
    } else if (dir.empty()) {
      dir = arg;
    } else {
      return usage("one OUTDIR only");
    }
  }
  if (dir.empty()) return usage("OUTDIR is missing");
  try {
    fpo_corpus::write_corpus(dir, static_cast<uint32_t>(count), seed);
    std::printf("wrote %llu damaged stores to %s (seed %llu)\n", count, dir.c_str(), seed);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fpo_damaged_corpus: %s\n", e.what());
    return 1;
  }
}
