// config/grid_cache_dir: the default folder of the voxelised-grid cache
// (case_file.hpp, default_grid_cache_dir). An empty variable counts as
// unset, as the XDG base-directory specification says for XDG_CACHE_HOME.
#include <cstdlib>
#include <string>

#include "config/case_file.hpp"

namespace tumble::config {

std::string default_grid_cache_dir() {
  const auto env = [](const char* name) -> std::string {
    const char* v = std::getenv(name);
    return v ? std::string(v) : std::string();
  };
  if (const std::string own = env("TUMBLE_CACHE_DIR"); !own.empty()) return own;
  if (const std::string xdg = env("XDG_CACHE_HOME"); !xdg.empty()) return xdg + "/tumble";
  if (const std::string home = env("HOME"); !home.empty()) return home + "/.cache/tumble";
  return ".tumble-cache";
}

}  // namespace tumble::config
