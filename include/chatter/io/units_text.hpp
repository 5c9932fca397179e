#pragma once
// The motion in SI units: gravity g [m/s^2], the excitation frequency Omega [rad/s] and the
// table's amplitude A [m] (kappa = A Omega^2 / g), as a front end takes them (the CLI's --g,
// --omega, --amplitude; the Python keywords g, omega, amplitude). One set of rules for both.
#include <string>

#include "chatter/io/argument_text.hpp"

namespace chatter {

// The values as given; an empty text was not given.
struct unit_text {
  std::string kappa;
  std::string amplitude;
  std::string g;
  std::string omega;
};

// Factors from the dimensionless motion (periods, 2 pi^2 g / Omega^2) to seconds, metres and m/s.
struct si_scales {
  bool dimensional = false;  // g and Omega were given
  double time = 1;
  double length = 1;
  double velocity = 1;
};

// g and Omega: both or neither, each > 0.
si_scales parse_si_scales(const unit_text& u, argument_style style);

// kappa as text: the one given, or A Omega^2 / g from the amplitude (>= 0, with g and Omega);
// exactly one of the two ways.
std::string kappa_text(const unit_text& u, argument_style style);

}  // namespace chatter
