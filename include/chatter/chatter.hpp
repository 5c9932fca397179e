#pragma once
// Everything of the library, with the precisions it is compiled for.
#include "chatter/accumulation.hpp"
#include "chatter/ball.hpp"
#include "chatter/counted_map.hpp"
#include "chatter/error.hpp"
#include "chatter/impact_map.hpp"
#include "chatter/io/grid_text.hpp"
#include "chatter/io/real_text.hpp"
#include "chatter/io/state_text.hpp"
#include "chatter/iterate.hpp"
#include "chatter/model/departure.hpp"
#include "chatter/model/flight.hpp"
#include "chatter/model/parameters.hpp"
#include "chatter/model/phase.hpp"
#include "chatter/model/state.hpp"
#include "chatter/real.hpp"
#include "chatter/real_types.hpp"
#include "chatter/time/moreau.hpp"
#include "chatter/time/motion.hpp"

namespace chatter {

// Compiled once, one precision per file: src/instantiate_*.cpp.
extern template class impact_map<double>;
extern template class impact_map<long double>;
extern template class impact_map<quad>;
extern template class impact_map<mpfr50>;
extern template class impact_map<mpfr_dynamic>;
extern template class impact_map<ball>;

}  // namespace chatter
