// impact_map<double>'s steps for x86-64-v3 (CMakeLists.txt: -march=x86-64-v3, no contractions):
// the steps' and flights' code of impact_map.hpp, inlined whole into functions of this unit's own
// namespace, so that no function this unit emits under a shared name carries AVX instructions (the
// linker could pick it for the baseline's callers: tests/batch/isa_symbols_test.sh checks). The
// one function the flight calls out of line is the baseline's (instantiate_double.cpp).
#include "chatter/impact_map.hpp"

namespace chatter {

namespace detail {
extern template std::optional<landing<double>> landing_near_minimum<double>(const flight<double>&, const double&,
                                                                            const double&, const double&,
                                                                            const flight_point<double>&, const double&,
                                                                            const tolerance<double>&, int&);
}  // namespace detail

namespace detail::x86_64_v3 {

#if defined(__AVX2__)
const bool built = true;
#else
const bool built = false;
#endif

namespace {
// A closure type of this unit's own, so that the templates of the step instantiated on it are too.
auto flights(const impact_map<double>& m) {
  return [&m](const double& phi, phase_set set, const double& v, direction d) {
    return detail::fly(m.phases(), m.constants(), m.tol(), phi, set, v, d);
  };
}
}  // namespace

[[gnu::flatten]] step_result<double> forward_step(const impact_map<double>& m, const impact_state<double>& x) {
  return detail::forward_step(m, x, flights(m));
}

[[gnu::flatten]] step_result<double> backward_step(const impact_map<double>& m, const impact_state<double>& x) {
  return detail::backward_step(m, x, flights(m));
}

}  // namespace detail::x86_64_v3

}  // namespace chatter
