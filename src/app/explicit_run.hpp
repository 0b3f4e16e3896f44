// app/explicit_run: an explicit case (particles and walls listed in the file)
// run for simulation.duration on an Engine, writing trajectory.csv and
// final_state.csv. Host only: the backend is the engine's.
#pragma once
#include "app/run_directory.hpp"
#include "app/run_options.hpp"
#include "config/case_file.hpp"
#include "integration/engine.hpp"

namespace tumble::app {

// Returns the exit code; throws RunAborted when interrupted (files written up to there).
int run_explicit(Engine& engine, const RunOptions& o, const config::CaseConfig& c, const RunPaths& paths);

}  // namespace tumble::app
