// [[material]] and [contact.*]: the constants of the contact law (SPEC.md
// sections 1 and 3). Values are never defaulted here: the study's numbers
// live in case files.
#include "config/case_sections.hpp"
#include "core/error.hpp"
#include "laws/contact_law_names.hpp"
#include "laws/restitution.hpp"

namespace tumble::config::detail {
namespace {

std::string known_names(const CaseConfig& c) {
  std::string list;
  for (const auto& m : c.materials) list += (list.empty() ? "'" : ", '") + m.name + "'";
  return list;
}

// The damping keys of [contact.*] or [[contact.pair]].
DampingConfig read_damping(const Section& s) {
  DampingConfig d;
  d.restitution = s.optional_number("restitution", Range::closed(0.01, 1));
  d.damping = s.optional_number("damping", Range::at_least(0));
  d.tangential_damping = s.optional_number("tangential_damping", Range::at_least(0));
  if (d.restitution && d.damping)
    s.fail("damping", "give either restitution or damping, not both (restitution = " + format_number(*d.restitution) +
                          " is set too)");
  return d;
}

InteractionConfig read_interaction(const Section& s, laws::ContactLaw law) {
  InteractionConfig in;
  in.friction = s.required_number("friction", Range::at_least(0));
  in.rolling_friction = s.required_number("rolling_friction", Range::at_least(0));
  DampingConfig& d = in;
  d = read_damping(s);
  if (!d.restitution && !d.damping) {
    s.blame_near_miss("restitution");
    s.blame_near_miss("damping");
    s.fail("missing key 'restitution' (in [0.01, 1]) or 'damping' (normal damping coefficient c_n >= 0)");
  }
  // The calibration integrates the contact ODE, so e -> c_n holds for the
  // force law exactly as the kernels apply it (laws/restitution.hpp).
  const double c_n = d.damping ? *d.damping : laws::damping_from_restitution(*d.restitution, laws::normal_law_of(law));
  in.resolved = {in.friction, in.rolling_friction, c_n, d.tangential_damping.value_or(c_n), law};
  return in;
}

}  // namespace

// The index of material `name`, named by `key` of `s`; an unknown name is
// refused with the nearest spelling and the known names.
int material_named(const Section& s, std::string_view key, const std::string& name, const CaseConfig& c) {
  const int i = c.material_index(name);
  if (i >= 0) return i;
  std::set<std::string> names;
  for (const auto& m : c.materials) names.insert(m.name);
  const std::string near = closest_spelling(name, names);
  s.fail(key, "no [[material]] is named '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                  "; known: " + known_names(c));
}

int resolve_material(const Section& s, std::string_view key, const CaseConfig& c) {
  return material_named(s, key, s.required_string(key), c);
}

int resolve_particle_material(const Section& s, std::string_view key, const CaseConfig& c) {
  const int i = resolve_material(s, key, c);
  if (c.materials[static_cast<std::size_t>(i)].m.rigid)
    s.fail(key, "material '" + c.materials[static_cast<std::size_t>(i)].name +
                    "' is rigid (rigid = true) and has no density or modulus; particles need both");
  return i;
}

void read_materials(const Section& root, CaseConfig& c) {
  const std::vector<Section> entries = root.tables("material");
  if (entries.empty()) {
    root.blame_near_miss("material");
    throw InputError(root.location_of("material") +
                     ": no [[material]] table: at least one is required (name, density, youngs_modulus, "
                     "poisson_ratio)");
  }
  for (const Section& s : entries) {
    MaterialConfig m;
    m.name = s.required_string("name");
    // A rigid wall does not deform: the contact's compliance is the other
    // body's alone (laws/pair_params.hpp, mix), so it has no constants, and
    // giving one would suggest that it matters.
    m.m.rigid = s.boolean("rigid", false);
    if (m.m.rigid) {
      for (const char* key : {"density", "youngs_modulus", "poisson_ratio"})
        if (s.has(key))
          s.fail(key, std::string("a rigid material (rigid = true) has no ") + key +
                          ": the contact uses the other body's elasticity alone; remove the key or set rigid = false");
      m.m.density = m.m.youngs_modulus = m.m.poisson_ratio = 0.0;
    } else {
      m.m.density = s.required_number("density", Range::above(0));
      m.m.youngs_modulus = s.required_number("youngs_modulus", Range::above(0));
      m.m.poisson_ratio = s.required_number("poisson_ratio", Range::half_open(0, 0.5));
    }
    if (c.material_index(m.name) >= 0)
      s.fail("name", "a [[material]] of this name is already defined; names must be unique");
    c.materials.push_back(m);
  }
}

namespace {

// The class values `cls` with those a [[contact.pair]] gives in their
// place; c_t follows a new c_n unless given, as in a class table.
laws::Interaction merged(const InteractionConfig& cls, const PairContactConfig& pc) {
  laws::Interaction in = cls.resolved;
  const laws::NormalLaw law = laws::normal_law_of(in.law);
  if (pc.friction) in.mu_s = *pc.friction;
  if (pc.rolling_friction) in.mu_r = *pc.rolling_friction;
  const DampingConfig& d = pc;
  if (d.restitution || d.damping) {
    in.c_n = d.damping ? *d.damping : laws::damping_from_restitution(*d.restitution, law);
    in.c_t = d.tangential_damping.value_or(in.c_n);
  } else if (d.tangential_damping) {
    in.c_t = *d.tangential_damping;
  }
  return in;
}

// [[contact.pair]]: values for one pair of materials; at least one given.
// Read after both class tables, which the pair's missing values come from.
void read_pair_contacts(const Section& contact, CaseConfig& c) {
  for (const Section& s : contact.tables("pair")) {
    PairContactConfig pc;
    const auto names = s.strings("between");
    if (!names) {
      s.blame_near_miss("between");
      s.fail("missing key 'between' (the two materials, e.g. between = [\"glass\", \"steel\"])");
    }
    if (names->size() != 2) s.fail("between", "expected the names of two materials");
    pc.a = material_named(s, "between", (*names)[0], c);
    pc.b = material_named(s, "between", (*names)[1], c);
    pc.friction = s.optional_number("friction", Range::at_least(0));
    pc.rolling_friction = s.optional_number("rolling_friction", Range::at_least(0));
    DampingConfig& d = pc;
    d = read_damping(s);
    if (!pc.friction && !pc.rolling_friction && !d.restitution && !d.damping && !d.tangential_damping)
      s.fail("gives no value: set at least one of friction, rolling_friction, restitution, damping, "
             "tangential_damping (the others come from [contact.particle_particle] or [contact.particle_wall])");
    for (const PairContactConfig& other : c.pair_contacts)
      if ((other.a == pc.a && other.b == pc.b) || (other.a == pc.b && other.b == pc.a))
        s.fail("between", "this pair of materials is already given at " + other.where);
    pc.where = s.where("between");
    pc.resolved = {pc.a, pc.b, merged(c.particle_particle, pc), merged(c.particle_wall, pc)};
    c.pair_contacts.push_back(pc);
  }
}

}  // namespace

void read_contacts(const Section& root, CaseConfig& c) {
  const std::optional<Section> contact = root.table("contact");
  const auto missing = [&](const char* which, const std::string& why) {
    if (contact) contact->blame_near_miss(which);
    root.blame_near_miss("contact");
    throw InputError((contact ? contact->location_of(which) : root.location_of("contact")) + ": missing table [contact." +
                     which + "] (friction, rolling_friction, restitution or damping)" + why);
  };
  // [contact] law: the law of every contact (laws/pair_params.hpp), read
  // first: the restitution of the tables below is calibrated for it.
  if (contact) c.contact_law = contact->choice("law", c.contact_law, laws::contact_law_names());
  const laws::ContactLaw law = laws::contact_law_named(c.contact_law);
  // The linear law's stiffnesses; the Hertz laws take theirs from the
  // materials, and a stiffness given for them would suggest it mattered.
  double k_n = 0.0, k_t = 0.0;
  if (law == laws::ContactLaw::linear_spring_dashpot) {
    k_n = contact->required_number("normal_stiffness", Range::above(0));
    k_t = contact->number("tangential_stiffness", 2.0 / 7.0 * k_n, Range::at_least(0));
  } else if (contact) {
    for (const char* key : {"normal_stiffness", "tangential_stiffness"})
      if (contact->has(key))
        contact->fail(key, "only the law \"linear_spring_dashpot\" has a stiffness; the law \"" + c.contact_law +
                               "\" takes its stiffness from the materials");
  }
  const auto with_stiffness = [&](InteractionConfig& in) {
    in.resolved.k_n = k_n;
    in.resolved.k_t = k_t;
  };
  const std::optional<Section> pp = contact ? contact->table("particle_particle") : std::nullopt;
  if (!pp) missing("particle_particle", "");
  c.particle_particle = read_interaction(*pp, law);
  with_stiffness(c.particle_particle);

  const std::optional<Section> pw = contact ? contact->table("particle_wall") : std::nullopt;
  if (pw) {
    c.particle_wall = read_interaction(*pw, law);
    with_stiffness(c.particle_wall);
  } else if (c.is_blender() || !c.walls.empty()) {
    missing("particle_wall", c.is_blender() ? ": the case has a [blender]" : ": the case has [[wall]] entries");
  } else {
    // No walls: no particle-wall contact can occur; the copy keeps the model
    // complete without inventing numbers.
    c.particle_wall = c.particle_particle;
  }
  if (contact) read_pair_contacts(*contact, c);
}

}  // namespace tumble::config::detail
