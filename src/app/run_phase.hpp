// app/run_phase: the phases of a blender run and their names in checkpoint
// files ("settling", "settled", "rotating": the strings checkpoints have
// always stored, so old checkpoints resume). Host only.
#pragma once
#include <string>

namespace tumble::app {

enum class Phase { settling, settled, rotating };

std::string phase_name(Phase p);
// Throws InputError naming `where` (the checkpoint file) for an unknown name.
Phase parse_phase(const std::string& name, const std::string& where);

}  // namespace tumble::app
