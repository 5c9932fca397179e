#include "chatter/sweep/thread_caches.hpp"

#include <flint/flint.h>
#include <mpfr.h>

namespace chatter {

void release_thread_caches() {
  mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE);
  flint_cleanup();
}

}  // namespace chatter
