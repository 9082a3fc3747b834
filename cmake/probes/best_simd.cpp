// Prints the widest SIMD instruction set this machine runs (read by cmake/DeckwakeCompilerFlags.cmake).
#include <cstdio>
int main() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl")) {
    std::puts("avx512");
  } else if (__builtin_cpu_supports("avx2")) {
    std::puts("avx2");
  } else {
    std::puts("sse2");
  }
#else
  std::puts("portable");
#endif
  return 0;
}
