#include "build_info.hpp"

namespace chatter::cli {

std::string version_line() {
  std::string line = std::string("chatter ") + build_version;
  if (build_commit[0] != '\0') line += std::string(" (commit ") + build_commit + ")";
  return line;
}

namespace {
std::string& invocation_text() {
  static std::string text;
  return text;
}
}  // namespace

void set_invocation(int argc, const char* const* argv) { invocation_text() = command_line(argc, argv); }
const std::string& invocation() { return invocation_text(); }

std::string command_line(int argc, const char* const* argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    const bool plain = !a.empty() && a.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789-_=+.,:/@%") == std::string::npos;
    if (i > 0) out += ' ';
    if (plain) {
      out += a;
      continue;
    }
    out += '\'';
    for (char c : a) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    out += '\'';
  }
  return out;
}

}  // namespace chatter::cli
