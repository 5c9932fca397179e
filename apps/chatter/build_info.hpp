#pragma once
// What built this program: the project version and the git commit of its sources (empty when
// not built from git; "-modified" appended when the sources differed from the commit). Every
// output that records provenance takes it from here.
#include <string>

namespace chatter::cli {

extern const char* const build_version;
extern const char* const build_commit;

// "chatter 0.1.0 (commit 1a2b...)" or "chatter 0.1.0" without git.
std::string version_line();

// The command line of this run, kept by main for the outputs that record it.
void set_invocation(int argc, const char* const* argv);
const std::string& invocation();

// The command line as typed, each argument quoted for a POSIX shell when it needs it.
std::string command_line(int argc, const char* const* argv);

}  // namespace chatter::cli
