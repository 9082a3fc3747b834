# deckwake_engine: the physics library. Depends on no other deckwake folder.
add_library(deckwake_engine
  airwake/airwake_model.cpp
  airwake/boundary_layer.cpp
  airwake/database_io.cpp
  airwake/correlation_table_io.cpp
  airwake/filter_table_io.cpp
  airwake/filter_turbulence.cpp
  airwake/grid_mapping.cpp
  airwake/rectilinear_grid.cpp
  airwake/spectrum_refresh.cpp
  airwake/validity_domain.cpp
  airwake/wind_over_deck.cpp
  frames/data_axes.cpp
  io/atomic_file.cpp
  io/csv_table.cpp
  io/json_file.cpp
  io/output_path.cpp
  pilot/reference_trajectory.cpp
  rotorcraft/aircraft_io.cpp
  rotorcraft/rotor_quadrature.cpp
  ship/ship_motion.cpp
  ship/ship_pose.cpp
  turbulence/spectral_filter.cpp
  turbulence/sum_of_cosines.cpp
  turbulence/zone_psd_table.cpp
)
target_link_libraries(deckwake_engine PUBLIC deckwake_flags nlohmann_json::nlohmann_json Random123 Eigen3::Eigen)
