#pragma once
// An impact state: the absolute dimensionless impact time tau (not reduced
// mod 1; one excitation period is 1) and the post-impact relative velocity w >= 0.
#include "chatter/real.hpp"

namespace chatter {

template <real_number Real>
struct impact_state {
  Real tau;
  Real w;

  friend bool operator==(const impact_state&, const impact_state&) = default;
};

// Which way in time a map steps: P or P^-1.
enum class direction { forward, backward };

}  // namespace chatter
