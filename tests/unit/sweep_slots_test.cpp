// The slots of `tumble sweep --jobs` (app/sweep_workers) and the Slurm
// script (app/sweep_slurm): how the CPU threads are divided between the
// workers (evenly, never more in all than the cores), what is refused, and
// that the job-array script runs each point's own command line with the
// resume and skip logic. The processes themselves: cli_sweep_jobs,
// cli_sweep_slurm.
#include <catch2/catch.hpp>

#include <string>

#include "app/sweep_slurm.hpp"
#include "app/sweep_workers.hpp"
#include "core/error.hpp"

using namespace tumble::app;

TEST_CASE("sweep workers divide the CPU threads evenly and never oversubscribe", "[unit]") {
  for (const auto& [jobs, cores, workers, threads] :
       {std::tuple{2, 2, 2, 1}, {3, 7, 3, 2}, {10, 4, 4, 1}, {1, 16, 1, 16}, {4, 16, 4, 4}, {3, 2, 2, 1}}) {
    INFO(jobs << " jobs on " << cores << " cores");
    const auto slots = make_worker_slots("openmp", jobs, cores, {});
    REQUIRE(static_cast<int>(slots.size()) == workers);
    for (const auto& s : slots) {
      CHECK(s.global_args == std::vector<std::string>{"--backend", "openmp", "--threads", std::to_string(threads)});
      CHECK(s.env.empty());
    }
    CHECK(workers * threads <= cores);
  }
  CHECK_THROWS_AS(make_worker_slots("openmp", 0, 2, {}), tumble::InputError);
  CHECK_THROWS_WITH(make_worker_slots("openmp", 2, 2, {0}), Catch::Contains("only with --backend cuda"));
}

TEST_CASE("the Slurm script is a job array of the points' own command lines", "[unit]") {
  SlurmOptions o;
  o.partition = "gpu";
  o.max_parallel = 2;
  const std::string s = slurm_script("/opt/tumble dir/tumble", "cuda", "/scratch/sweep", "/home/me",
                                     {{"p_1", {"run", "/c/case.toml", "--out", "/scratch/sweep/p_1", "--set", "a=1"}},
                                      {"p_2", {"run", "/c/case.toml", "--out", "/scratch/sweep/p_2", "--set", "a=it's"}}},
                                     o);
  CHECK(s.rfind("#!/bin/bash\n", 0) == 0);
  for (const char* line : {"#SBATCH --array=0-1%2\n", "#SBATCH --time=24:00:00\n", "#SBATCH --cpus-per-task=1\n",
                           "#SBATCH --gres=gpu:1\n", "#SBATCH --partition=gpu\n", "#SBATCH --output=/scratch/sweep/slurm-%A_%a.out\n",
                           "cd /home/me || exit 1\n", "names=( p_1 p_2 )\n",
                           "  0) args=(run /c/case.toml --out /scratch/sweep/p_1 --set a=1) ;;\n",
                           "  1) args=(run /c/case.toml --out /scratch/sweep/p_2 --set 'a=it'\\''s') ;;\n",
                           "if [ -f \"$dir/DONE\" ]; then", "if [ -f \"$dir/checkpoint.h5\" ]; then resume=(--resume)",
                           "exec '/opt/tumble dir/tumble' --backend cuda --threads \"${SLURM_CPUS_PER_TASK:-1}\""})
    CHECK_THAT(s, Catch::Contains(line));
  CHECK_THAT(s, !Catch::Contains("--account"));
  SlurmOptions cpu;
  const std::string c = slurm_script("/t", "openmp", "/r", "/w", {{"p", {"run"}}}, cpu);
  CHECK_THAT(c, Catch::Contains("#SBATCH --array=0-0\n") && Catch::Contains("#SBATCH --cpus-per-task=4\n") &&
                    !Catch::Contains("--gres"));
}
