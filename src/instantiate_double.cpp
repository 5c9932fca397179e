// impact_map<double>, declared extern in chatter.hpp. One precision per translation unit: GCC's
// inlining budget is per unit, and the multiprecision instantiations would use up the double one's.
#include "chatter/chatter.hpp"

namespace chatter {

template class impact_map<double>;

}  // namespace chatter
