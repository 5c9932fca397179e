// impact_map<ball>, declared extern in chatter.hpp (one precision per translation unit).
#include "chatter/chatter.hpp"

namespace chatter {

template class impact_map<ball>;

}  // namespace chatter
