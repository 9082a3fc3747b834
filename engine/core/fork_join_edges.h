#pragma once
// The happens-before edges of a TBB fork-join, declared to ThreadSanitizer.
//
// Debian's libtbb is not instrumented: ThreadSanitizer does not see the synchronisation inside its
// scheduler, so it takes the caller's writes before a tbb::parallel_for and the tasks' writes before
// it returns for races (a std::function destroyed after the join "racing" with the tasks that called
// it). TBB guarantees both orders (a fork-join); this class states them, through the sanitizer's
// acquire/release annotations on one address, so that a TSan build reports only real races. Outside a
// TSan build every member is empty and inlines away.
//
//   const ForkJoinEdges edges;                              // the caller's writes, published
//   tbb::parallel_for(0, n, edges.Task([&](std::size_t k) { ... }));
//   edges.Joined();                                         // every task's writes, seen
#include <utility>

#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define DECKWAKE_TSAN_BUILD 1
#include <sanitizer/tsan_interface.h>
#endif
#endif

namespace deckwake {

class ForkJoinEdges {
 public:
  ForkJoinEdges() { Release(); }
  ForkJoinEdges(const ForkJoinEdges&) = delete;
  ForkJoinEdges& operator=(const ForkJoinEdges&) = delete;

  /// `body` as a task: it sees what the caller wrote before the fork and publishes what it wrote.
  /// The body is held by reference: the parallel_for that runs the task must not outlive it.
  template <class Body>
  auto Task(const Body& body) const {
    return [this, &body](auto&&... arguments) {
      Acquire();
      body(std::forward<decltype(arguments)>(arguments)...);
      Release();
    };
  }
  /// Called once the parallel_for has returned: what every task wrote is seen from here on.
  void Joined() const { Acquire(); }

 private:
#ifdef DECKWAKE_TSAN_BUILD
  void Acquire() const { __tsan_acquire(const_cast<ForkJoinEdges*>(this)); }
  void Release() const { __tsan_release(const_cast<ForkJoinEdges*>(this)); }
#else
  void Acquire() const {}
  void Release() const {}
#endif
};

}  // namespace deckwake
