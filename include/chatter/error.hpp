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

}  // namespace chatter
