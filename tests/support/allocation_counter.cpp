#include "tests/support/allocation_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}

#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define DECKWAKE_NO_ALLOCATION_COUNT 1
#endif
#endif

#ifndef DECKWAKE_NO_ALLOCATION_COUNT
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace deckwake::testing {
long AllocationCount() { return g_allocations.load(); }
#ifdef DECKWAKE_NO_ALLOCATION_COUNT
bool AllocationsCounted() { return false; }
#else
bool AllocationsCounted() { return true; }
#endif
}  // namespace deckwake::testing
