#pragma once
// A counting global allocator for the test executables: a step must not allocate (DESIGN.md: no heap
// allocation inside a step). Read the count before and after the code under test.
namespace deckwake::testing {

/// Heap allocations (operator new) made by this process so far.
long AllocationCount();
/// False in a ThreadSanitizer build, whose run-time defines operator new itself (no replacement, no
/// count): the tests that count allocations skip there, saying so.
bool AllocationsCounted();

}  // namespace deckwake::testing
