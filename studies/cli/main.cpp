// deckwake: batched Monte Carlo study engine for helicopter operations in a ship's air-wake.
#include <cstdio>
#include <exception>
#include <filesystem>

#include "deckwake/version.h"
#include "engine/core/input_error.h"
#include "kernels/rotorcraft_batch.h"
#include "studies/cli/commands.h"

int main(int argc, char** argv) {
  if (const char* missing = deckwake::kernels::MissingCpuFeature()) {
    std::fprintf(stderr, "deckwake: the batch kernels were built for %s (DECKWAKE_SIMD) and this CPU lacks %s; "
                 "rebuild with -DDECKWAKE_SIMD=auto on this machine\n", deckwake::kernels::KernelInstructionSet(), missing);
    return 1;
  }
  CLI::App app{"deckwake: helicopter operations in a ship's air-wake (Monte Carlo study engine)"};
  app.require_subcommand(0, 1);
  bool version = false;
  app.add_flag("--version", version, "Print the version and git revision");
  deckwake::cli::RunStep run;
  deckwake::cli::AddDatabaseCommands(app, run);
  deckwake::cli::AddWakeCommand(app, run);
  deckwake::cli::AddTrimCommand(app, run);
  deckwake::cli::AddFlyCommand(app, run);
  deckwake::cli::AddPilotCommand(app, run);
  deckwake::cli::AddStudyCommands(app, run);
  deckwake::cli::AddReplayCommand(app, run);
  deckwake::cli::AddFitCommands(app, run);
  deckwake::cli::AddImportCommands(app, run);
  deckwake::cli::AddExportCommands(app, run);
  deckwake::cli::AddBenchCommand(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (version) {
    std::printf("deckwake %s (git %s, %s build, SIMD %s: %d lanes)\n", deckwake::kVersion, deckwake::kGitRevision, deckwake::kBuildType,
                deckwake::kernels::KernelInstructionSet(), deckwake::kernels::RotorcraftBatchWidth());
    return 0;
  }
  if (!run) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  }
  try {
    return run();
  } catch (const deckwake::InputError& e) {
    std::fprintf(stderr, "deckwake: error: %s\n", e.what());
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user named could not be read or written (permissions, a missing folder).
    std::fprintf(stderr, "deckwake: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "deckwake: internal error: %s\n", e.what());
    return 3;
  }
}
