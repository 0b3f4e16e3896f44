// config/case_sections: the readers of the case schema, one per group of
// sections, shared by case_file.cpp (which calls them in order) and the
// files that implement them. Internal to src/config.
#pragma once
#include <string_view>

#include "config/case_file.hpp"
#include "config/case_reader.hpp"

namespace tumble::config::detail {

// Index of the [[material]] named by `key` (a required string), or an error
// listing the known names.
int resolve_material(const Section& s, std::string_view key, const CaseConfig& c);
// The same for a particle's material, which may not be rigid (particles need
// a density and a modulus).
int resolve_particle_material(const Section& s, std::string_view key, const CaseConfig& c);

void read_materials(const Section& root, CaseConfig& c);     // [[material]]
void read_simulation(const Section& root, CaseConfig& c);    // [simulation], [neighbour]
void read_contacts(const Section& root, CaseConfig& c);      // [contact.*]
void read_particles(const Section& root, CaseConfig& c);     // [[particle]]
void read_walls(const Section& root, CaseConfig& c);         // [[wall]]
void read_blender(const Section& root, CaseConfig& c);       // [blender], [baffle], [grid], [fill], [analysis]
void read_output(const Section& root, CaseConfig& c);        // [output]

// A table or key that belongs to the other kind of case is refused with a
// message saying why, not as an unknown key.
void refuse_table(const Section& root, std::string_view key, const std::string& why);

}  // namespace tumble::config::detail
