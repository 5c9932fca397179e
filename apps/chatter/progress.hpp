#pragma once
// A progress bar on standard error for long runs: shown only when standard error
// is a terminal and the run has lasted a second, so logs and quick runs stay clean.
#include <chrono>
#include <cstdint>
#include <cstdio>

#include <unistd.h>

namespace chatter::cli {

class progress_bar {
 public:
  explicit progress_bar(const char* what) : what_(what), start_(std::chrono::steady_clock::now()), tty_(isatty(2)) {}
  ~progress_bar() { finish(); }

  // Ends the bar's line, so what the run writes next to the terminal starts on a line of its own.
  void finish() {
    if (shown_) std::fputc('\n', stderr);
    shown_ = false;
  }

  void update(std::int64_t done, std::int64_t total) {
    if (!tty_) return;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (seconds < 1.0 || (done < total && seconds - last_ < 0.2)) return;
    last_ = seconds;
    shown_ = true;
    const int width = 40;
    const int filled = static_cast<int>(width * done / (total > 0 ? total : 1));
    const double eta = done > 0 ? seconds * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
    std::fprintf(stderr, "\r%s [%.*s%*s] %lld/%lld  %.0f s left ", what_, filled,
                 "########################################", width - filled, "", static_cast<long long>(done),
                 static_cast<long long>(total), eta);
    std::fflush(stderr);
  }

 private:
  const char* what_;
  std::chrono::steady_clock::time_point start_;
  bool tty_;
  bool shown_ = false;
  double last_ = 0;
};

}  // namespace chatter::cli
