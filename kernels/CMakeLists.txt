# deckwake_kernels: the batched inner loops (DESIGN.md: CPU SIMD, later CUDA), behind one interface.
add_library(deckwake_kernels
  fp64_peak.cpp
  rotorcraft_batch.cpp
)
target_link_libraries(deckwake_kernels PUBLIC deckwake_engine)
target_compile_options(deckwake_kernels PRIVATE ${DECKWAKE_SIMD_FLAGS})
