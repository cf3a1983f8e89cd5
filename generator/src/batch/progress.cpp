// SPDX-License-Identifier: GPL-3.0-or-later
#include "batch/progress.h"

#include <cmath>
#include <cstdio>

namespace fpo::gen {

namespace {

std::string clock_text(double seconds) {
  const long s = std::lround(seconds);
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

}  // namespace

BatchProgress::BatchProgress(bool quiet, bool terminal, std::size_t total_sets, double total_work, std::FILE* out)
    : out_(out), quiet_(quiet), terminal_(terminal), total_sets_(total_sets), total_work_(total_work) {}

double BatchProgress::work_of(std::uint32_t n) { return std::pow(static_cast<double>(n), 1.5); }

void BatchProgress::working_on(std::uint32_t n, std::uint32_t pass) {
  if (quiet_ || !terminal_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  current_n_ = n;
  current_pass_ = pass;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ >= std::chrono::milliseconds(250)) draw_locked(now);
}

void BatchProgress::finished(std::uint32_t n, const std::string& line, bool failure) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_sets_;
  done_work_ += work_of(n);
  if (quiet_ && !failure) return;
  if (terminal_ && !quiet_) {
    if (failure) std::fprintf(out_, "\r\033[K%s\n", line.c_str());
    draw_locked(std::chrono::steady_clock::now());
  } else {
    std::fprintf(out_, "%s\n", line.c_str());
  }
  std::fflush(out_);
}

void BatchProgress::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (bar_shown_) std::fputs("\r\033[K", out_);
  bar_shown_ = false;
  std::fflush(out_);
}

void BatchProgress::draw_locked(std::chrono::steady_clock::time_point now) {
  if (quiet_ || !terminal_ || total_sets_ == 0) return;
  last_draw_ = now;
  constexpr int kWidth = 30;
  const double fraction = total_work_ > 0 ? done_work_ / total_work_ : 1.0;
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '-');
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::string eta = done_work_ > 0 ? clock_text(elapsed * (total_work_ - done_work_) / done_work_) : "?";
  std::fprintf(out_, "\r\033[K[%s] %zu/%zu sets", bar.c_str(), done_sets_, total_sets_);
  if (current_n_ != 0 && done_sets_ < total_sets_) std::fprintf(out_, "  n=%u pass %u", current_n_, current_pass_);
  std::fprintf(out_, "  elapsed %s  ETA %s", clock_text(elapsed).c_str(), eta.c_str());
  std::fflush(out_);
  bar_shown_ = true;
}

}  // namespace fpo::gen
