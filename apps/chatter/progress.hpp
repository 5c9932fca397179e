#pragma once
// A progress bar on standard error for long runs: shown only when standard error
// is a terminal and the run has lasted a second, so logs and quick runs stay clean.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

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
    if (!due(done < total)) return;
    draw(static_cast<double>(done) / static_cast<double>(total > 0 ? total : 1),
         std::to_string(done) + "/" + std::to_string(total));
  }

  // For work measured by a fraction (of a curve's parameter, say) rather than a count.
  void update_fraction(double fraction) {
    fraction = std::clamp(fraction, 0.0, 1.0);
    if (!due(fraction < 1)) return;
    draw(fraction, std::to_string(static_cast<int>(100 * fraction)) + "%");
  }

 private:
  // Whether to draw now: on a terminal, after a second, at most every 0.2 s until the end.
  bool due(bool unfinished) {
    if (!tty_) return false;
    now_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (now_ < 1.0 || (unfinished && now_ - last_ < 0.2)) return false;
    last_ = now_;
    return true;
  }

  void draw(double fraction, const std::string& count) {
    shown_ = true;
    const int width = 40;
    const int filled = static_cast<int>(width * fraction);
    const double eta = fraction > 0 ? now_ * (1 - fraction) / fraction : 0.0;
    std::fprintf(stderr, "\r%s [%.*s%*s] %s  %.0f s left ", what_, filled, "########################################",
                 width - filled, "", count.c_str(), eta);
    std::fflush(stderr);
  }

  const char* what_;
  std::chrono::steady_clock::time_point start_;
  bool tty_;
  bool shown_ = false;
  double last_ = 0;
  double now_ = 0;
};

}  // namespace chatter::cli
