// Counts the instructions a program executes between its first two SIGTRAPs, by single-stepping
// it under ptrace: for code that callgrind cannot run (valgrind has no AVX-512). Each step is one
// instruction, except that a string instruction with a rep prefix steps once per repetition. Only
// the program's first thread is traced, so the work must run on it.
//
//   step_count PROGRAM [ARGUMENTS...]
//
// The program runs with CHATTER_STEP_MARKS=1 in its environment, which tells it to raise SIGTRAP
// before and after the work to count (impact_counts does); it runs at full speed up to the first
// mark. Prints the count on standard output; the program's exit status is step_count's.
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <sys/ptrace.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

int fail(const char* what) {
  std::fprintf(stderr, "error: %s: %s\n", what, std::strerror(errno));
  return 2;
}

// ptrace takes the signal to deliver as its data pointer.
void* signal_data(int signal) {
  return reinterpret_cast<void*>(static_cast<long>(signal));  // NOLINT(performance-no-int-to-ptr)
}

// Waits for the child; returns false once it has ended (status in *status).
bool stopped(pid_t child, int* status) {
  if (waitpid(child, status, 0) < 0) return false;
  return WIFSTOPPED(*status);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs("error: step_count needs a program to run (step_count PROGRAM [ARGUMENTS...])\n", stderr);
    return 2;
  }
  const pid_t child = fork();
  if (child < 0) return fail("fork");
  if (child == 0) {
    if (ptrace(PTRACE_TRACEME, 0, nullptr, nullptr) < 0) std::_Exit(127);
    setenv("CHATTER_STEP_MARKS", "1", 1);
    execvp(argv[1], argv + 1);
    std::fprintf(stderr, "error: cannot run '%s': %s\n", argv[1], std::strerror(errno));
    std::_Exit(127);
  }
  int status = 0;
  if (!stopped(child, &status)) return 2;  // not run: the child said why
  // Up to the first mark at full speed, passing on any other signal.
  int marks = 0;
  long long steps = 0;
  int pass_on = 0;
  for (;;) {
    const auto request = marks == 1 ? PTRACE_SINGLESTEP : PTRACE_CONT;
    if (ptrace(request, child, nullptr, signal_data(pass_on)) < 0) return fail("ptrace");
    pass_on = 0;
    if (!stopped(child, &status)) break;
    const int signal = WSTOPSIG(status);
    if (signal != SIGTRAP) {
      pass_on = signal;
      continue;
    }
    siginfo_t info{};
    if (ptrace(PTRACE_GETSIGINFO, child, nullptr, &info) < 0) return fail("ptrace");
    // A mark is a SIGTRAP sent by raise() (tgkill); any other is a step, the steps over a system
    // call included.
    if (info.si_code != SI_TKILL && info.si_code != SI_USER) {
      ++steps;
    } else if (++marks == 2) {
      // The steps out of the first raise() and into the second are counted too: a few dozen,
      // which a run with no work between the marks measures.
      break;
    }
  }
  // The rest at full speed, passing on other signals.
  while (WIFSTOPPED(status)) {
    const int signal = marks == 2 && WSTOPSIG(status) == SIGTRAP ? 0 : WSTOPSIG(status);
    marks = 3;  // the second mark's SIGTRAP is not passed on, later ones are
    if (ptrace(PTRACE_CONT, child, nullptr, signal_data(signal)) < 0) {
      return fail("ptrace");
    }
    if (waitpid(child, &status, 0) < 0) return fail("waitpid");
  }
  if (marks < 2) {
    std::fprintf(stderr, "error: the program raised %d of the 2 SIGTRAP marks\n", marks);
    return 2;
  }
  std::printf("%lld\n", steps);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 2;
}
