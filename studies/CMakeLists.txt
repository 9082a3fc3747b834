# deckwake_studies: everything between the command line and the engine (synthetic inputs, point
# queries; later the trial, sweeps and the runner) and the `deckwake` executable.
add_library(deckwake_studies
  synth/synthetic_frigate.cpp
  wake/point_wake_history.cpp
  wake/grid_wake_history.cpp
  wake/wind_condition_input.cpp
  trial/trial_spec.cpp
  trial/air_sampler.cpp
  trial/flight_trial.cpp
  trial/trial_metrics.cpp
  trial/trial_history_csv.cpp
  study/study_spec.cpp
  study/sweep.cpp
  study/study_runner.cpp
  study/study_outputs.cpp
  study/run_directory.cpp
  study/run_report.cpp
  fit/measured_records.cpp
  fit/database_fit.cpp
  fit/database_import.cpp
  fit/probe_records.cpp
  fit/openfoam_probes.cpp
  cli/fit_command.cpp
  cli/import_command.cpp
  cli/export_command.cpp
  cli/fly_command.cpp
  cli/pilot_command.cpp
  cli/study_commands.cpp
  cli/replay_command.cpp
  cli/database_commands.cpp
  cli/wake_command.cpp
  cli/trim_command.cpp
  cli/point_argument.cpp
  cli/bench_command.cpp
)
target_link_libraries(deckwake_studies PUBLIC deckwake_engine deckwake_kernels deckwake_fits deckwake_reports CLI11::CLI11 TBB::tbb PRIVATE deckwake_version)

add_executable(deckwake cli/main.cpp)
target_link_libraries(deckwake PRIVATE deckwake_studies deckwake_version)
