#include "tumble/build_config.hpp"
#include "analysis/gnuplot_runner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "io/atomic_file.hpp"

extern char** environ;

namespace tumble::analysis::detail {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// posix_spawn rather than system(): no shell, so paths need no shell quoting.
// gnuplot runs in the script's folder (the script names its data by file
// name alone); the output and the script are given as absolute paths.
void run(const std::string& binary, const std::string& outfile, const std::string& script,
         const std::string& log_path) {
  const std::filesystem::path script_abs = std::filesystem::absolute(script);
  const std::string folder = script_abs.parent_path().string();
  const std::string set_output = "outfile=" + gnuplot_quote(std::filesystem::absolute(outfile).string());
  std::vector<std::string> args{binary, "-e", set_output, script_abs.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addchdir_np(&actions, folder.c_str());  // glibc >= 2.29
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + binary + ": " + std::strerror(rc));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid on gnuplot: ") + std::strerror(errno));
  }
  const std::string log = read_text(log_path);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("gnuplot failed on " + script + (log.empty() ? "" : ":\n" + log));
  struct stat st {};
  if (::stat(outfile.c_str(), &st) != 0 || st.st_size == 0)
    throw std::runtime_error("gnuplot wrote no image for " + script + (log.empty() ? "" : ":\n" + log));
}

}  // namespace

std::string gnuplot_binary() {
  const std::string path = TUMBLE_GNUPLOT;
  if (path.empty() || ::access(path.c_str(), X_OK) != 0) return "";
  return path;
}

std::string gnuplot_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += '\'';
    if (c == '\n' || c == '\r') c = ' ';
    out += c;
  }
  return out + "'";
}

std::string gnuplot_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string gnuplot_png_preamble(const std::string& png_path, int width_px, int height_px) {
  const std::string size = std::to_string(width_px) + "," + std::to_string(height_px);
  return "if (!exists(\"outfile\")) outfile = " + gnuplot_quote(png_path) + "\n" +
         "if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n"
         "  set terminal pngcairo size " + size + " font \"Sans,11\"\n"
         "} else {\n"
         "  set terminal png size " + size + "\n"
         "}\n"
         "set output outfile\n";
}

bool render_with_gnuplot(const std::string& script_path, const std::string& png_path, std::string* message) {
  const std::string binary = gnuplot_binary();
  if (binary.empty()) {
    if (message)
      *message = "gnuplot not found (install gnuplot-nox and reconfigure); " + png_path +
                 " not drawn, its data and script are in " + script_path;
    return false;
  }
  const std::string log_path = png_path + ".gnuplot-log";
  try {
    io::write_via_temporary(png_path, [&](const std::string& tmp) { run(binary, tmp, script_path, log_path); });
  } catch (const std::exception& e) {
    std::remove(log_path.c_str());
    if (message) *message = e.what();
    return false;
  }
  std::remove(log_path.c_str());
  if (message) message->clear();
  return true;
}

}  // namespace tumble::analysis::detail
