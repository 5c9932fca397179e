#pragma once
// Broken contracts (bad parameters, malformed input) throw this one type.
// Expected outcomes of the dynamics are never errors: they are events.
#include <stdexcept>
#include <string>

namespace chatter {

class error : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// A decision on enclosures (ball.hpp) that the balls do not settle: not an error of the caller
// but an outcome, which the impact map reports as event::undecided. The text says which decision.
class undecided : public std::runtime_error {
 public:
  // reason: a string literal (it outlives the exception, so a step result can keep it).
  explicit undecided(const char* reason) : std::runtime_error(reason), reason_(reason) {}
  const char* reason() const { return reason_; }

 private:
  const char* reason_;
};

}  // namespace chatter
