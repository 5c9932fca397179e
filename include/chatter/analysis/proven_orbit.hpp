#pragma once
// An orbit of P (or P^-1) computed on balls until every step is decided and every value keeps a
// stated number of correct digits: the precision ladder of proven_return_number.hpp applied to
// n impacts from a state given in decimals.
#include <cstdint>
#include <string>
#include <vector>

#include "chatter/accumulation.hpp"
#include "chatter/analysis/proven_return_number.hpp"
#include "chatter/ball.hpp"
#include "chatter/iterate.hpp"

namespace chatter {

struct proven_orbit_request {
  decimal_parameter kappa;
  decimal_parameter r;
  decimal_parameter tau;
  decimal_parameter w;
  std::int64_t impacts = 0;
  zeno_policy policy = zeno_policy::resolve;  // forward only; underflow is a floating-point artefact
  bool inverse = false;
  int correct_digits = 17;  // each tau, w and flight time keeps at least this many significant digits
  int max_digits = 20000;
};

struct proven_orbit {
  std::vector<step_result<ball>> steps;  // the steps taken, each decided on balls
  orbit_end<ball> end;                   // as iterate_periodic reports it
  bool proven = false;                   // all steps asked for (or up to a final rest, escape or stuck) decided
                                         // with correct_digits kept
  int digits = 0;                        // working digits of the last run
  std::string reason;                    // not proven: why
};

proven_orbit compute_proven_orbit(const proven_orbit_request& request);

}  // namespace chatter
