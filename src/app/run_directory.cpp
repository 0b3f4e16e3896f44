#include "app/run_directory.hpp"

#include <filesystem>

#include "core/error.hpp"

namespace tumble::app {

namespace fs = std::filesystem;

bool file_exists(const std::string& path) { return fs::exists(path); }

void make_directories(const std::string& path) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw InputError("cannot create directory " + path + ": " + ec.message());
}

std::string default_run_directory(const std::string& case_path) {
  return "runs/" + fs::path(case_path).stem().string();
}

RunPaths prepare_run_directory(const std::string& dir, bool resume) {
  RunPaths paths{dir};
  if (resume) {
    if (!fs::exists(paths.checkpoint()))
      throw InputError("--resume: no checkpoint " + paths.checkpoint() + " (was the run started with this --out?)");
    return paths;
  }
  if (fs::exists(dir) && !(fs::is_directory(dir) && fs::is_empty(dir)))
    throw InputError("output directory " + dir +
                     " already exists and is not empty; nothing was written. Choose another --out, or continue it with --resume");
  make_directories(dir);
  return paths;
}

}  // namespace tumble::app
