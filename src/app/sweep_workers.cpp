// app/sweep_workers: see the header. POSIX processes: posix_spawn of this
// same executable (/proc/self/exe), stdout and stderr into the point's log,
// waitpid without blocking so that an interrupt is seen within 0.1 s.
#include "app/sweep_workers.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <thread>

#include "app/interrupt.hpp"
#include "core/error.hpp"
#include "integration/device_info.hpp"

extern char** environ;

namespace tumble::app {

std::string this_executable() {
  char path[4096];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) throw InputError("tumble sweep: cannot find this executable (/proc/self/exe)");
  path[n] = '\0';
  return path;
}

namespace {

// The last non-empty line of a worker's log (its error message), shortened.
std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  if (last.size() > 300) last = last.substr(0, 300) + "...";
  return last;
}

std::string signal_text(int sig) {
  const char* name = sig == SIGKILL ? "SIGKILL" : sig == SIGTERM ? "SIGTERM" : sig == SIGINT ? "SIGINT"
                     : sig == SIGSEGV ? "SIGSEGV" : sig == SIGABRT ? "SIGABRT" : sig == SIGBUS ? "SIGBUS" : nullptr;
  return "killed by signal " + std::to_string(sig) + (name ? std::string(" (") + name + ")" : "");
}

// The environment of a worker: this process's, with the slot's variables set.
std::vector<std::string> worker_environment(const WorkerSlot& slot) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    const bool replaced = std::any_of(slot.env.begin(), slot.env.end(),
                                      [&](const auto& kv) { return entry.rfind(kv.first + "=", 0) == 0; });
    if (!replaced) env.push_back(entry);
  }
  for (const auto& [key, value] : slot.env) env.push_back(key + "=" + value);
  return env;
}

pid_t spawn(const std::string& exe, const WorkerJob& job, const WorkerSlot& slot) {
  std::vector<std::string> argv = {exe};
  argv.insert(argv.end(), slot.global_args.begin(), slot.global_args.end());
  argv.insert(argv.end(), job.args.begin(), job.args.end());
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  std::vector<std::string> env = worker_environment(slot);
  std::vector<char*> envp;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, job.log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &files, nullptr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&files);
  if (rc != 0) throw InputError("tumble sweep: cannot start a worker for " + job.name + ": " + std::strerror(rc));
  return pid;
}

}  // namespace

std::vector<WorkerSlot> make_worker_slots(const std::string& backend, int jobs, int cores, const std::vector<int>& devices) {
  if (jobs < 1) throw InputError("tumble sweep: --jobs must be at least 1");
  cores = std::max(1, cores);
  std::vector<WorkerSlot> slots;
  if (backend == "cuda") {
    std::vector<int> use = devices;
    if (use.empty())
      for (int d = 0; d < gpu_count(); ++d) use.push_back(d);
    if (use.empty()) throw InputError("tumble sweep --jobs with --backend cuda: no GPU is visible");
    const int visible = gpu_count();
    for (int d : use)
      if (d < 0 || d >= visible)
        throw InputError("tumble sweep --devices: GPU " + std::to_string(d) + " is not one of the " +
                         std::to_string(visible) + " visible");
    const int n = std::min<int>(jobs, static_cast<int>(use.size()));
    const int threads = std::max(1, cores / n);
    for (int k = 0; k < n; ++k)
      slots.push_back({{"--backend", "cuda", "--threads", std::to_string(threads)},
                       {{"CUDA_VISIBLE_DEVICES", std::to_string(use[k])}},
                       "GPU " + std::to_string(use[k])});
    return slots;
  }
  if (!devices.empty()) throw InputError("tumble sweep --devices: only with --backend cuda");
  // The cores divided evenly: never more threads in all than cores (an
  // oversubscribed OpenMP barrier spins against its own workers).
  const int n = std::min(jobs, cores);
  const int threads = cores / n;
  for (int k = 0; k < n; ++k)
    slots.push_back({{"--backend", backend, "--threads", std::to_string(threads)},
                     {},
                     std::to_string(threads) + (threads == 1 ? " thread" : " threads")});
  return slots;
}

std::vector<WorkerResult> run_workers(const std::vector<WorkerJob>& jobs, const std::vector<WorkerSlot>& slots,
                                      bool quiet) {
  const std::string exe = this_executable();
  std::vector<WorkerResult> results(jobs.size());
  std::map<pid_t, std::pair<std::size_t, std::size_t>> running;  // pid -> (job, slot)
  std::vector<bool> slot_busy(slots.size(), false);
  std::size_t next = 0;
  bool stopping = false;
  while (next < jobs.size() || !running.empty()) {
    if (interrupted() && !stopping) {
      stopping = true;
      for (const auto& [pid, js] : running) kill(pid, SIGTERM);  // each checkpoints and stops
      std::fprintf(stderr, "tumble sweep: interrupted; waiting for %zu running point(s) to checkpoint\n", running.size());
    }
    for (std::size_t s = 0; s < slots.size() && next < jobs.size() && !stopping; ++s) {
      if (slot_busy[s]) continue;
      const pid_t pid = spawn(exe, jobs[next], slots[s]);
      running[pid] = {next, s};
      slot_busy[s] = true;
      if (!quiet)
        std::fprintf(stderr, "tumble sweep: run %s (worker on %s, pid %d, log %s)\n", jobs[next].name.c_str(),
                     slots[s].label.c_str(), static_cast<int>(pid), jobs[next].log_path.c_str());
      ++next;
    }
    int status = 0;
    const pid_t done = waitpid(-1, &status, WNOHANG);
    if (done == 0 || (done < 0 && errno == EINTR)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    if (done < 0) break;  // no children left (ECHILD)
    const auto it = running.find(done);
    if (it == running.end()) continue;
    const auto [j, s] = it->second;
    running.erase(it);
    slot_busy[s] = false;
    WorkerResult& r = results[j];
    r.name = jobs[j].name;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      r.ok = true;
      if (!quiet) std::fprintf(stderr, "tumble sweep: %s finished\n", r.name.c_str());
    } else {
      r.reason = WIFSIGNALED(status) ? signal_text(WTERMSIG(status))
                                     : "exit code " + std::to_string(WEXITSTATUS(status)) + ": " +
                                           last_line(jobs[j].log_path);
      if (stopping) r.reason = "stopped by the interrupt, " + r.reason;
      std::fprintf(stderr, "tumble sweep: %s %s: %s (log %s)\n", r.name.c_str(), stopping ? "stopped" : "failed",
                   r.reason.c_str(), jobs[j].log_path.c_str());
    }
  }
  for (std::size_t j = next; j < jobs.size(); ++j) results[j] = {jobs[j].name, false, "not started (interrupted)"};
  return results;
}

}  // namespace tumble::app
