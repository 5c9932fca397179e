#include "interrupt_cleanup.hpp"

#include <array>
#include <atomic>
#include <csignal>

#include <signal.h>  // NOLINT(modernize-deprecated-headers): sigaction is POSIX, not in <csignal>
#include <unistd.h>

namespace chatter::cli {

namespace {

// A run writes a handful of files (data, crossings, figures); slots are reused.
std::array<std::atomic<const char*>, 64> temporaries{};

extern "C" void remove_temporaries_and_stop(int signal_number) {
  for (std::atomic<const char*>& slot : temporaries) {
    if (const char* path = slot.load()) unlink(path);
  }
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

}  // namespace

void install_interrupt_cleanup() {
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) {
    // A signal the caller ignores (nohup, a background job without job control) stays ignored.
    struct sigaction current {};
    if (sigaction(s, nullptr, &current) == 0 && current.sa_handler == SIG_IGN) continue;
    std::signal(s, remove_temporaries_and_stop);
  }
}

interrupt_cleanup::interrupt_cleanup(const char* path) {
  for (std::size_t i = 0; i < temporaries.size(); ++i) {
    const char* expected = nullptr;
    if (temporaries[i].compare_exchange_strong(expected, path)) {
      slot_ = static_cast<int>(i);
      return;
    }
  }
}

interrupt_cleanup::~interrupt_cleanup() {
  if (slot_ >= 0) temporaries[static_cast<std::size_t>(slot_)].store(nullptr);
}

}  // namespace chatter::cli
