// app/blender_run: a blender study on an Engine, phase by phase: settle the
// filled bed with the vessel at rest, colour it by the loading profile,
// rotate while sampling the mixing, writing snapshots, pictures and
// checkpoints at the events of app/event_schedule, then fit the rates and
// write the summary. --resume and --from-settled continue from a checkpoint
// in the phase it recorded. Host only: the backend is the engine's.
#pragma once
#include <string>
#include <vector>

#include "app/blender_setup.hpp"
#include "app/run_directory.hpp"
#include "app/run_options.hpp"
#include "config/case_file.hpp"
#include "integration/engine.hpp"

namespace tumble::app {

// The set-up lines of make_blender_world, printed before the engine is made.
void print_setup_log(const RunOptions& o, const std::vector<std::string>& log);

// Returns the exit code; throws RunAborted (naming the last checkpoint) when
// a particle is lost, the state turns non-finite or the run is interrupted.
int run_blender(Engine& engine, const RunOptions& o, const config::CaseConfig& c, const BlenderWorld& world,
                const RunPaths& paths);

}  // namespace tumble::app
