// The precisions the library is compiled for; chatter.hpp declares them extern.
#include "chatter/chatter.hpp"

namespace chatter {

template class impact_map<double>;
template class impact_map<long double>;
template class impact_map<quad>;
template class impact_map<mpfr50>;
template class impact_map<mpfr_dynamic>;

}  // namespace chatter
