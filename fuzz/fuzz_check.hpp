#pragma once
// What every fuzz target shares: a failed invariant prints the input's story and aborts,
// which libFuzzer records as a crash (and the replay driver as a failed test).
#include <cstdio>
#include <cstdlib>
#include <string>

namespace chatter::fuzz {

[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz invariant violated: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

inline void check(bool ok, const std::string& what) {
  if (!ok) fail(what);
}

}  // namespace chatter::fuzz
