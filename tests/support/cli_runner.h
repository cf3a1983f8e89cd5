// SPDX-License-Identifier: MIT
// Runs the fpo executable for end-to-end tests (exit code, stdout, stderr)
// and reads what it prints.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_helpers.h"

namespace fpo_test {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// `args` go through the shell; stderr is captured in a file of `dir`. With
// `timeout_seconds` > 0 the command is killed after that long (exit 124). A
// command killed by a signal exits 128 + the signal (the shell's report).
inline CliRun run_fpo(const std::string& args, const TempDir& dir, int timeout_seconds = 0) {
  const std::string err_path = dir.file("stderr.txt");
  const std::string bound = timeout_seconds > 0 ? "timeout " + std::to_string(timeout_seconds) + " " : "";
  const std::string command = bound + std::string(FPO_EXE_PATH) + " " + args + " 2>" + err_path;
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  char buffer[4096];
  for (std::size_t got; (got = fread(buffer, 1, sizeof buffer, pipe)) > 0;) run.out.append(buffer, got);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.err = read_file(err_path);
  return run;
}

// The numbers of `fpo export`'s txt output (x y per line), in order.
inline std::vector<double> parse_txt(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> xy;
  for (double v; in >> v;) xy.push_back(v);
  return xy;
}

}  // namespace fpo_test
