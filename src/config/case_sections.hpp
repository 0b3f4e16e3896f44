// config/case_sections: the readers of the case schema, one per group of
// sections, shared by case_file.cpp (which calls them in order) and the
// files that implement them. Internal to src/config.
#pragma once
#include <string_view>

#include "config/case_file.hpp"
#include "config/case_reader.hpp"
#include "core/error.hpp"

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

// [vessel] (or the Gallay tote's keys in [blender]) into bc.vessel, with the
// vessel's default rotation axis; a mesh is read, placed and checked
// (check_vessel_mesh, once the grid spacing is known).
void read_vessel(const Section& root, const Section& blender, BlenderConfig& bc, CaseConfig& c);
// The mesh vessel's checks against the grid spacing h (require_usable),
// its warnings into c.warnings; nothing for a built-in vessel.
void check_vessel_mesh(const Section& root, const BlenderConfig& bc, double h, CaseConfig& c);

// The mesh keys [vessel] type = "mesh" and [[body]] share: mesh (the file,
// relative to the case file), scale, rotation_deg, translation; the file
// read, placed and checked (geometry::load_mesh_vessel), its errors on the
// `mesh` key.
geometry::MeshVesselParams read_placed_mesh(const Section& s, const CaseConfig& c);
// [[body]] of a blender case: the user's meshes as extra bodies, each
// checked against the grid spacing h and to lie inside the vessel's box.
void read_mesh_bodies(const Section& root, BlenderConfig& bc, double h, CaseConfig& c);

// Runs a geometry validator and re-words its error with the case location
// of `s` (the "geometry: " prefix dropped).
template <class F>
void checked_by_geometry(const Section& s, F&& check) {
  try {
    check();
  } catch (const InputError& e) {
    std::string msg = e.what();
    const std::string prefix = "geometry: ";
    if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
    s.fail(msg);
  }
}

// A table or key that belongs to the other kind of case is refused with a
// message saying why, not as an unknown key.
void refuse_table(const Section& root, std::string_view key, const std::string& why);

}  // namespace tumble::config::detail
