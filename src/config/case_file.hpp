// config/case_file: the case schema. A case file (docs/case-format.md) is
// read into plain host structs; names are resolved into indices, ranges are
// checked and every unknown key is refused, each error naming the file, the
// line and the key (SPEC.md section 7). Host only, no Kokkos.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "model/accumulation.hpp"
#include "core/vec3.hpp"
#include "geometry/baffle.hpp"
#include "geometry/tote_blender.hpp"
#include "geometry/vessel.hpp"
#include "model/model.hpp"
#include "laws/pair_params.hpp"
#include "particles/particle_spec.hpp"

namespace tumble::config {

struct MaterialConfig {
  std::string name;
  laws::Material m;
};

// One [contact.*] table. Exactly one of restitution / damping is given;
// `resolved` holds the constants the contact law uses.
// The damping keys of a contact table: normal damping as restitution or
// as damping (never both), and the tangential damping. A base of both
// contact tables, which read it the same way.
struct DampingConfig {
  std::optional<double> restitution;        // e in [0.01, 1]
  std::optional<double> damping;            // c_n >= 0
  std::optional<double> tangential_damping; // c_t >= 0; absent -> c_n
};

struct InteractionConfig : DampingConfig {
  double friction = 0;                      // mu_s >= 0
  double rolling_friction = 0;              // mu_r >= 0, multiplies R
  laws::Interaction resolved{};             // c_n from e via laws::damping_from_restitution
};

// [[contact.pair]]: the contacts between two named materials (either may be
// a particle's or a wall's). Each value given replaces the class value
// (particle_particle or particle_wall) for that pair; the others stay.
struct PairContactConfig : DampingConfig {
  int a = -1, b = -1;  // material indices
  std::optional<double> friction, rolling_friction;
  std::string where;   // "file:line: [[contact.pair]] #i", for messages
  MaterialPairContact resolved;  // merged with both class values, c_n calibrated once
};

// Where each value came from, for errors raised after reading (the model
// builder's time-step and placement checks). Keys: "simulation.time_step",
// "particle.<i>", "wall.<i>", "fill.count" (count or fill_fraction),
// "grid.spacing" (when given);
// values: "file:line: [section] key".
struct SourceMap {
  std::string file;
  std::map<std::string, std::string> where;
  std::string operator()(const std::string& key) const {
    const auto it = where.find(key);
    return it == where.end() ? file : it->second;
  }
};

// [[body]] of a blender case: an extra body (baffle, blade, insert) from the
// user's mesh, which encloses the body's material.
struct MeshBodyConfig {
  std::string name;                   // `name`, or "body <i>"
  geometry::MeshVesselParams mesh;    // the file, its placement and content hash, the placed mesh (lab = body frame at t = 0)
  bool rotating = true;               // turns with the vessel; false: fixed in the lab frame
  int material_index = 0;             // `material`, default the blender's wall_material
  std::string where;                  // "file:line: [[body]] #i", for messages
};

struct BlenderConfig {
  // [vessel] type and its keys; a Gallay tote by default, whose four keys
  // may also stand in [blender] (bin_width, bin_height, hopper_height,
  // outlet_width), as before [vessel] existed.
  geometry::VesselParams vessel = geometry::ToteParams{};
  // Rotation axis turned about z from the x axis; the reader puts the
  // vessel's default here when the case gives none (30 for the totes, 0 for
  // the others: geometry::default_axis).
  double axis_offset_deg = 30;
  std::optional<double> axis_height;        // body-frame z of the axis; absent: the vessel's default (axis_z())
  double axis_z() const { return axis_height ? *axis_height : geometry::default_axis(vessel).height; }
  // The Gallay tote, or null for another vessel (the baffle and the face
  // planes exist only for it).
  const geometry::ToteParams* tote() const { return std::get_if<geometry::ToteParams>(&vessel); }
  double rpm = 10;
  double ramp_time = 0.5;                   // s, linear spin-up from rest
  double revolutions = 5;
  std::string wall_material;                // [[material]] name for the vessel and baffle
  int wall_material_index = 0;              // its index in CaseConfig::materials
  // How the vessel walls touch the particles: "grid" (one signed-distance
  // grid: one contact, with the nearest face) or "planes" (the cavity's 10
  // face planes, exact: a particle in an edge or a corner feels every face
  // it touches, each with its own normal and tangential history).
  std::string vessel_walls = "grid";

  bool baffle_enabled = true;               // [baffle] enabled
  // How the baffle touches the particles: "grid" (one signed-distance grid:
  // one contact, with the nearest surface) or "solids" (each blade a box
  // and the shaft a cylinder, exact: a particle in the junction of a blade
  // and the shaft, or between two blades, feels every surface it touches).
  std::string baffle_walls = "grid";
  std::vector<MeshBodyConfig> bodies;       // [[body]], in file order
  geometry::BaffleParams baffle;            // defaults: default_baffle_for(tote); validated with validate_fits (Gallay tote only)

  double grid_spacing = 0;                  // [grid] spacing, m; 0 -> half the smallest particle radius
  std::string grid_cache;                   // [grid] cache_dir; default: default_grid_cache_dir()

  // [fill]
  std::optional<long> count;                // exactly one of count / fill_fraction
  std::optional<double> fill_fraction;      // of the free vessel volume, as a loose bed of bed_solid_fraction
  double bed_solid_fraction = 0.6;          // assumed bulk solid fraction of the settled bed (count from fill_fraction)
  double diameter = 0.004;                  // m, mean
  double polydispersity = 0.0;              // uniform +- this fraction of the diameter, [0, 0.5)
  std::string particle_material;
  int particle_material_index = 0;
  std::string loading = "axial";            // axial | top-bottom | front-back | random
  unsigned seed = 1;
  double settle_time = 1.0;                 // s, longest settling with the vessel at rest
  double settle_energy = 1e-7;              // J per particle: settling ends below this mean kinetic energy

  // [analysis]
  double analysis_interval = 0.125;         // revolutions between mixing samples
  double cell_size = 0;                     // m; 0 -> 5 particle diameters
  int min_particles = 10;
  std::vector<double> pictures_at;          // revolutions; default {0, revolutions/2, revolutions}

  // [output], blender case only
  double snapshot_interval = 0.5;           // revolutions
  double checkpoint_interval = 1.0;         // revolutions
};

// Where voxelised grids are kept when a case names no [grid] cache_dir:
// $TUMBLE_CACHE_DIR, else $XDG_CACHE_HOME/tumble, else $HOME/.cache/tumble
// (the XDG base-directory convention), else .tumble-cache in the current
// directory. A user cache folder, so that runs started from different
// folders share one cache and none litters a project folder.
std::string default_grid_cache_dir();

struct CaseConfig {
  std::string path;  // file it came from
  // Where relative file names in the case (mesh files) resolve: the case
  // file's directory, unless the reader was given another (a run
  // directory's case.toml resolves them where the case it copies came from).
  std::string resource_dir;
  std::string text;  // canonical TOML of the case after overrides (for run directories)
  SourceMap sources;

  // [simulation]
  std::optional<double> time_step;          // s; "auto" or absent -> nullopt
  double duration = 0;                      // s, explicit cases
  Vec3 gravity{0, 0, -9.81};                // m/s2
  Accumulation accumulation = Accumulation::deterministic;
  int check_every = 50;                     // steps
  double characteristic_speed = 2.0;        // m/s, impact speed for the Hertz-time limit of the auto step

  // [neighbour]
  double skin = 0;                          // m; 0 -> 0.2 x largest diameter
  int reorder_every = 10;
  PairList pair_list = PairList::automatic;  // [neighbour] list

  std::vector<MaterialConfig> materials;    // [[material]]
  // [contact] law: "zhou2002" (the study's, SPEC.md section 1) or
  // "hertz_mindlin_no_slip"; carried into every resolved Interaction.
  std::string contact_law = "zhou2002";
  InteractionConfig particle_particle;      // [contact.particle_particle]
  InteractionConfig particle_wall;          // [contact.particle_wall]
  std::vector<PairContactConfig> pair_contacts;  // [[contact.pair]]

  std::vector<ParticleSpec> particles;      // [[particle]], material = index into materials
  std::vector<WallInput> walls;             // [[wall]], spec.material = index into materials

  // [output]
  std::vector<long long> trajectory_ids;    // particle ids (from 0) whose trajectory is written
  double trajectory_interval = 0;           // s; 0 -> every step
  bool write_final_state = true;
  bool write_contacts = false;              // contacts.csv: every contact at each trajectory time

  std::optional<BlenderConfig> blender;     // [blender] present -> blender case

  // What the reader accepted but the user should hear about ("file:line:
  // [table] key: ..."); `tumble run` prints them to stderr.
  std::vector<std::string> warnings;

  bool is_blender() const { return blender.has_value(); }
  int material_index(const std::string& name) const;  // -1 if unknown
};

// Reads, applies `overrides` ("dotted.key=value", see CaseDocument) and
// validates. Relative file names in the case resolve in `resource_dir`, or
// in the case file's directory when it is empty. Throws InputError.
CaseConfig read_case(const std::string& path, const std::vector<std::string>& overrides = {},
                     const std::string& resource_dir = "");
// The same from text; `name` stands for the file name in messages.
CaseConfig read_case_text(const std::string& text, const std::string& name,
                          const std::vector<std::string>& overrides = {}, const std::string& resource_dir = "");

}  // namespace tumble::config
