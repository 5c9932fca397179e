// impact_map<double>, declared extern in chatter.hpp. One precision per translation unit: GCC's
// inlining budget is per unit, and the multiprecision instantiations would use up the double one's.
#include "chatter/chatter.hpp"

namespace chatter {

template class impact_map<double>;

// The search near a gap's minimum, which both builds of the flight call out of line
// (instantiate_double_x86_64_v3.cpp): this baseline copy is the only one.
template std::optional<landing<double>> detail::landing_near_minimum<double>(const flight<double>&, const double&,
                                                                             const double&, const double&,
                                                                             const flight_point<double>&, const double&,
                                                                             const tolerance<double>&, int&);

}  // namespace chatter
