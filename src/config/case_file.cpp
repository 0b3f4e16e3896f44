// The order in which a case is read: materials first (everything else names
// them), then the kind-specific bodies, the contact tables (whose need
// depends on the walls) and the output; unknown keys last, so that every
// range and type error has already named its key.
#include "config/case_file.hpp"

#include <filesystem>

#include "config/case_reader.hpp"
#include "config/case_sections.hpp"
#include "core/error.hpp"

namespace tumble::config {

int CaseConfig::material_index(const std::string& name) const {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == name) return static_cast<int>(i);
  return -1;
}

CaseConfig read_case_text(const std::string& text, const std::string& name,
                          const std::vector<std::string>& overrides, const std::string& resource_dir) {
  CaseDocument doc(text, name);
  doc.apply_overrides(overrides);
  const Section root = doc.root();

  CaseConfig c;
  c.path = name;
  c.resource_dir = resource_dir;
  if (c.resource_dir.empty()) c.resource_dir = std::filesystem::path(name).parent_path().string();
  if (c.resource_dir.empty()) c.resource_dir = ".";  // a case file in the current directory
  c.sources.file = name;
  detail::read_materials(root, c);
  detail::read_simulation(root, c);
  if (root.has("blender")) {
    detail::read_blender(root, c);
    const std::string why = "belongs to an explicit case; a [blender] case is filled by [fill] and walled by [blender]";
    detail::refuse_table(root, "particle", why);
    detail::refuse_table(root, "wall", why);
  } else {
    const std::string why = "belongs to a blender case: add a [blender] table or remove it";
    for (const char* t : {"vessel", "baffle", "body", "grid", "fill", "analysis"}) detail::refuse_table(root, t, why);
    detail::read_particles(root, c);
    detail::read_walls(root, c);
    if (c.particles.empty()) {
      root.blame_near_miss("particle");
      root.blame_near_miss("blender");
      throw InputError(name + ": the case has neither [[particle]] entries nor a [blender]: "
                              "an explicit case lists its particles, a blender case fills a vessel");
    }
  }
  detail::read_contacts(root, c);
  detail::read_output(root, c);
  doc.check_all_consumed();
  c.text = doc.canonical_text();
  return c;
}

CaseConfig read_case(const std::string& path, const std::vector<std::string>& overrides,
                     const std::string& resource_dir) {
  return read_case_text(CaseDocument::read_text(path), path, overrides, resource_dir);
}

namespace detail {

void refuse_table(const Section& root, std::string_view key, const std::string& why) {
  if (!root.has(key)) return;
  root.touch(key);
  const toml::node* n = root.table().get(key);
  const bool many = n->is_array_of_tables();
  const std::string shown = many ? "[[" + std::string(key) + "]]" : "[" + std::string(key) + "]";
  throw InputError(root.location_of(key) + ": " + shown + " " + why);
}

}  // namespace detail
}  // namespace tumble::config
