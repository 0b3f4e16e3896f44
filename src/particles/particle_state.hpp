// particles/particle_state: the particle arrays in the memory space of one
// Kokkos execution space, and the one table of particle fields that drives
// their allocation, byte count, permutation, host copies and checkpoint
// names. Owned by the Simulation; the contact and integration kernels read
// and write them. Nothing here knows about contacts or walls.
//
// Why packed records: a contact evaluation reads its partner's position,
// radius, velocity, inverse mass, spin and material. Stored as separate
// arrays that is a dozen scattered loads (a dozen 32-byte memory sectors on
// a GPU) per list entry; as three 32-byte records (x|r, v|1/m, w|material),
// row-major, it is three. The particle's own-only data (inverse inertia,
// species, id, torque) stays in arrays of its own.
#pragma once
#include <Kokkos_Core.hpp>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "core/precision.hpp"
#include "core/vec3.hpp"
#include "particles/particle_spec.hpp"

namespace tumble {

// The arrays of the particle state, in the order of ParticleState's members.
enum class ParticleArray : int { pos, vel, spin, load, torque, inv_inertia, species, id };

// How a field travels to the host: as reals, or as 32- or 64-bit integers
// (material is stored as a real on the device and as an integer outside).
enum class FieldType : int { real, int32, int64 };

// One logical quantity: columns [first, first + count) of one array. `name`
// is also its dataset name in checkpoint files (kept from format 1).
struct ParticleField {
  const char* name;
  ParticleArray array;
  int first;
  int count;
  FieldType type;
};

// The particle fields. `material` is stored in the spin record as an exact
// small integer (a float holds every integer below 2^24 exactly, a double
// below 2^53; materials are few), so that a
// partner's material comes with its spin in the same memory sector.
inline constexpr ParticleField particle_fields[] = {
    {"x", ParticleArray::pos, 0, 3, FieldType::real},
    {"radius", ParticleArray::pos, 3, 1, FieldType::real},
    {"v", ParticleArray::vel, 0, 3, FieldType::real},
    {"inv_mass", ParticleArray::vel, 3, 1, FieldType::real},
    {"w", ParticleArray::spin, 0, 3, FieldType::real},
    {"material", ParticleArray::spin, 3, 1, FieldType::int32},
    {"force", ParticleArray::load, 0, 3, FieldType::real},
    {"rolling", ParticleArray::load, 3, 1, FieldType::real},
    {"torque", ParticleArray::torque, 0, 3, FieldType::real},
    {"inv_inertia", ParticleArray::inv_inertia, 0, 1, FieldType::real},
    {"species", ParticleArray::species, 0, 1, FieldType::int32},
    {"id", ParticleArray::id, 0, 1, FieldType::int64},
};

template <class Space>
struct ParticleState {
  // Positions, velocities and spins accumulate step by step and stay double
  // in every precision; what each step recomputes (forces, torques) and the
  // constant 1/I are stored in the state's precision (core/precision.hpp).
  using Records = Kokkos::View<double* [4], Kokkos::LayoutRight, Space>;
  using Loads = Kokkos::View<StateReal* [4], Kokkos::LayoutRight, Space>;
  using Vectors = Kokkos::View<StateReal* [3], Kokkos::LayoutRight, Space>;
  using Scalars = Kokkos::View<StateReal*, Space>;
  using Ints = Kokkos::View<int*, Space>;
  using Ids = Kokkos::View<std::int64_t*, Space>;

  Records pos;          // x, y, z (lab frame, m), radius (m)
  Records vel;          // velocity (m/s), inverse mass (1/kg)
  Records spin;         // angular velocity (rad/s), material index (exact integer)
  Loads load;           // contact force + gravity (N), summed rolling-resistance magnitude (N m)
  Vectors torque;       // from tangential contact forces (N m); rolling is applied by the integrator
  Scalars inv_inertia;  // 1 / I (1/(kg m^2))
  Ints species;         // colour for the mixing analysis
  Ids id;               // stable global id 0..n-1, survives re-ordering
  int n = 0;

  ParticleState() = default;
  explicit ParticleState(int count) { allocate(count); }

  // Calls f(array, view) for every array of the state.
  template <class F>
  void for_each_array(F&& f) const {
    f(ParticleArray::pos, pos);
    f(ParticleArray::vel, vel);
    f(ParticleArray::spin, spin);
    f(ParticleArray::load, load);
    f(ParticleArray::torque, torque);
    f(ParticleArray::inv_inertia, inv_inertia);
    f(ParticleArray::species, species);
    f(ParticleArray::id, id);
  }

  void allocate(int count) {
    n = count;
    pos = Records("tumble::particles::pos", n);
    vel = Records("tumble::particles::vel", n);
    spin = Records("tumble::particles::spin", n);
    load = Loads("tumble::particles::load", n);
    torque = Vectors("tumble::particles::torque", n);
    inv_inertia = Scalars("tumble::particles::inv_inertia", n);
    species = Ints("tumble::particles::species", n);
    id = Ids("tumble::particles::id", n);
  }

  std::size_t bytes() const {
    std::size_t total = 0;
    for_each_array([&](ParticleArray, const auto& view) {
      total += view.span() * sizeof(typename std::decay_t<decltype(view)>::value_type);
    });
    return total;
  }
};

// A 3-vector stored in the first three columns of row i (loaded as a
// vector of R: double unless asked, float for a law built in float).
template <class R = double, class View>
KOKKOS_INLINE_FUNCTION Vec3T<R> load3(const View& a, int i) {
  return Vec3T<R>{static_cast<R>(a(i, 0)), static_cast<R>(a(i, 1)), static_cast<R>(a(i, 2))};
}
template <class View, class R>
KOKKOS_INLINE_FUNCTION void store3(const View& a, int i, Vec3T<R> value) {
  a(i, 0) = value.x;
  a(i, 1) = value.y;
  a(i, 2) = value.z;
}

// A particle as a contact partner: its three records, loaded once per list
// entry, the position record first: most entries of a list with a skin do
// not touch, and for those the other two records are never read.
struct PartnerRecord {
  Vec3 x;
  double radius;
  Vec3 v;
  double inv_mass;
  Vec3 w;
  int material;
};

// Row j of a record array (4 doubles, 32 bytes). On a GPU as two 16-byte
// loads through the read-only data path (the kernels that call this never
// write the records they read); elsewhere four plain loads. Kokkos aligns a
// View's data to 128 bytes and each row is 32, so the 16-byte loads are
// aligned. Why: the contact kernel waits on its partner loads (Nsight
// Compute, 2026-12-22: 4.3 of 10.5 stall cycles an instruction on L1TEX
// data), and four 8-byte loads a record were four requests each.
struct Record4 {
  double a, b, c, d;
};
template <class View>
KOKKOS_INLINE_FUNCTION Record4 load_record(const View& r, int j) {
#if defined(__CUDA_ARCH__)
  const double2* q = reinterpret_cast<const double2*>(&r(j, 0));
  const double2 lo = __ldg(q), hi = __ldg(q + 1);
  return Record4{lo.x, lo.y, hi.x, hi.y};
#else
  return Record4{r(j, 0), r(j, 1), r(j, 2), r(j, 3)};
#endif
}

template <class Space>
KOKKOS_INLINE_FUNCTION void load_position(const ParticleState<Space>& p, int j, PartnerRecord& r) {
  const Record4 x = load_record(p.pos, j);
  r.x = Vec3{x.a, x.b, x.c};
  r.radius = x.d;
}

template <class Space>
KOKKOS_INLINE_FUNCTION void load_motion(const ParticleState<Space>& p, int j, PartnerRecord& r) {
  const Record4 v = load_record(p.vel, j), w = load_record(p.spin, j);
  r.v = Vec3{v.a, v.b, v.c};
  r.inv_mass = v.d;
  r.w = Vec3{w.a, w.b, w.c};
  r.material = static_cast<int>(w.d);
}

template <class Space>
KOKKOS_INLINE_FUNCTION PartnerRecord load_partner(const ParticleState<Space>& p, int j) {
  PartnerRecord r;
  load_position(p, j, r);
  load_motion(p, j, r);
  return r;
}

// Scratch for re-ordering in place: 32 bytes a particle (the widest
// particle array's row), kept from one re-ordering to the next.
template <class Space>
using PermuteScratch = Kokkos::View<double* [4], Kokkos::LayoutRight, Space>;

// Element k of row i of a rank-1 (k ignored) or rank-2 view.
template <class View>
KOKKOS_INLINE_FUNCTION auto& row_element(const View& v, int i, int k) {
  if constexpr (View::rank == 1) {
    (void)k;
    return v(i);
  } else {
    return v(i, k);
  }
}

// Rows `first + stride * a` (a = 0 .. n-1) of v, columns 0 .. cols-1,
// permuted in place: row a takes old row order(a), through `scratch` (at
// least n * cols elements of v's type fit in it). Two passes, gather into
// the scratch and copy back; no allocation.
template <class View, class Space>
void permute_rows_in_place(const View& v, const Kokkos::View<int*, Space>& order, int n, int cols, int first,
                           int stride, const PermuteScratch<Space>& scratch) {
  using T = typename View::non_const_value_type;
  if (cols < 1 || cols * sizeof(T) > sizeof(double) * 4) throw std::logic_error("permute_rows_in_place: rows wider than the scratch");
  const Kokkos::View<T**, Kokkos::LayoutRight, Space, Kokkos::MemoryTraits<Kokkos::Unmanaged>> tmp(
      reinterpret_cast<T*>(scratch.data()), n, cols);
  Kokkos::parallel_for(
      "tumble::particles::permute_gather", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int a) {
        const int i = first + stride * order(a);
        for (int k = 0; k < cols; ++k) tmp(a, k) = row_element(v, i, k);
      });
  Kokkos::parallel_for(
      "tumble::particles::permute_store", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int a) {
        const int i = first + stride * a;
        for (int k = 0; k < cols; ++k) row_element(v, i, k) = tmp(a, k);
      });
}

// Grows `scratch` to n rows when it is smaller (contents not kept).
template <class Space>
void reserve_permute_scratch(PermuteScratch<Space>& scratch, int n) {
  if (static_cast<int>(scratch.extent(0)) < n) scratch = PermuteScratch<Space>("tumble::particles::permute_scratch", n);
}

// Permutes every particle array in place: new index a holds old particle
// order(a). Why in place, through a kept scratch of 32 bytes a particle:
// a new state allocated and the old one freed at each re-ordering (as
// before 2026-12-22) cost eight device allocations and frees, each a wait
// for the device, and for a moment twice the state's memory.
template <class Space>
void permute_particles(const ParticleState<Space>& p, const Kokkos::View<int*, Space>& order,
                       PermuteScratch<Space>& scratch) {
  reserve_permute_scratch(scratch, p.n);
  p.for_each_array([&](ParticleArray, const auto& view) {
    using View = std::decay_t<decltype(view)>;
    const int cols = View::rank == 1 ? 1 : static_cast<int>(view.extent(1));
    permute_rows_in_place(view, order, p.n, cols, 0, 1, scratch);
  });
}

}  // namespace tumble
