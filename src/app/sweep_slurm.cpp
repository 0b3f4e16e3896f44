// app/sweep_slurm: see the header.
#include "app/sweep_slurm.hpp"

#include <sstream>

#include "io/provenance.hpp"

namespace tumble::app {

std::string shell_word(const std::string& w) {
  const char* argv[] = {w.c_str()};
  return io::shell_quoted(1, argv);  // its rules: plain words stay bare
}

namespace {

std::string word(const std::string& w) { return shell_word(w); }

std::string words(const std::vector<std::string>& ws) {
  std::string line;
  for (const auto& w : ws) line += (line.empty() ? "" : " ") + word(w);
  return line;
}

}  // namespace

std::string slurm_script(const std::string& tumble, const std::string& backend, const std::string& root,
                         const std::string& workdir, const std::vector<SlurmPoint>& points, const SlurmOptions& o) {
  const bool gpu = backend == "cuda";
  const int cpus = o.cpus_per_task > 0 ? o.cpus_per_task : gpu ? 1 : 4;
  const int gpus = o.gpus_per_task >= 0 ? o.gpus_per_task : gpu ? 1 : 0;
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by `tumble sweep --slurm`: one job-array task per point of the sweep in\n"
    << "# " << root << ". Each task runs the point's `tumble run`, resuming from its\n"
    << "# checkpoint when there is one and skipping it when it finished (DONE), so the\n"
    << "# script can be submitted again after a time limit or a failure.\n"
    << "#   submit:  sbatch " << word(root + "/sweep.slurm") << "\n"
    << "#   collect: " << word(tumble) << " sweep --collect " << word(root) << "\n"
    << "#SBATCH --job-name=tumble-sweep\n"
    << "#SBATCH --array=0-" << points.size() - 1;
  if (o.max_parallel > 0) s << "%" << o.max_parallel;
  s << "\n#SBATCH --time=" << o.time_limit << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << cpus << "\n";
  if (gpus > 0) s << "#SBATCH --gres=gpu:" << gpus << "\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  if (!o.account.empty()) s << "#SBATCH --account=" << o.account << "\n";
  s << "#SBATCH --output=" << root << "/slurm-%A_%a.out\n"
    << "set -uo pipefail\n"
    << "cd " << word(workdir) << " || exit 1\n"
    << "point=${SLURM_ARRAY_TASK_ID:?submit this script with sbatch: it is a job array}\n"
    << "names=(";
  for (const auto& p : points) s << " " << word(p.name);
  s << " )\n"
    << "name=${names[$point]}\n"
    << "dir=" << word(root) << "/$name\n"
    << "if [ -f \"$dir/DONE\" ]; then echo \"tumble sweep: $name finished earlier, skipped\"; exit 0; fi\n"
    << "resume=()\n"
    << "if [ -f \"$dir/checkpoint.h5\" ]; then resume=(--resume)\n"
    << "elif [ -e \"$dir\" ]; then mv \"$dir\" \"$dir.incomplete-$(date +%s)\"; echo \"tumble sweep: $name had no "
       "checkpoint; moved aside\"; fi\n"
    << "case $point in\n";
  for (std::size_t k = 0; k < points.size(); ++k) s << "  " << k << ") args=(" << words(points[k].args) << ") ;;\n";
  s << "esac\n"
    << "exec " << word(tumble) << " --backend " << word(backend) << " --threads \"${SLURM_CPUS_PER_TASK:-" << cpus
    << "}\" \"${args[@]}\" \"${resume[@]}\"\n";
  return s.str();
}

}  // namespace tumble::app
