#pragma once
// MPFR and Arb keep caches per thread (the digits of pi, log 2 and the like, computed once at
// each precision) that nothing frees when a thread ends. A thread that computes in MPFR or on
// balls calls this before it returns, or each thread that ever ran leaks them.

namespace chatter {

void release_thread_caches();

}  // namespace chatter
