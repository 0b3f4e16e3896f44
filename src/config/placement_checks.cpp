#include "config/placement_checks.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "config/case_reader.hpp"
#include "core/error.hpp"

namespace tumble::config {
namespace {

std::string particle_name(const CaseConfig& c, std::size_t i) {
  return c.sources("particle." + std::to_string(i));
}

void check_walls(const CaseConfig& c) {
  for (std::size_t w = 0; w < c.walls.size(); ++w) {
    const WallSpec& s = c.walls[w].spec;
    for (std::size_t i = 0; i < c.particles.size(); ++i) {
      const double d = dot(c.particles[i].x - s.point, s.normal);
      const double r = c.particles[i].radius;
      if (d < 0.0)
        throw InputError(particle_name(c, i) + ": the centre is " + format_number(-d) + " m behind " +
                         c.sources("wall." + std::to_string(w)) +
                         " (the normal points into the free side)");
      // As for two particles: an overlap beyond 1 % of the radius is a
      // placement mistake, and the contact would fire the particle off (a
      // sphere half inside a wall left it at 882 m/s).
      if (r - d > 0.01 * r)
        throw InputError(particle_name(c, i) + " overlaps " + c.sources("wall." + std::to_string(w)) + " by " +
                         format_number(r - d) + " m, more than 1 % of its radius (" + format_number(r) + " m)");
    }
  }
}

// Sort and sweep along x: pairs closer in x than the sum of the radii are
// checked in full; y and z are compared before squaring, so no overflow.
void check_overlaps(const CaseConfig& c) {
  const auto& p = c.particles;
  if (p.empty()) return;
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a].x.x < p[b].x.x; });
  double r_max = 0.0;
  for (const auto& q : p) r_max = std::max(r_max, q.radius);
  for (std::size_t a = 0; a < order.size(); ++a) {
    const ParticleSpec& pi = p[order[a]];
    for (std::size_t b = a + 1; b < order.size(); ++b) {
      const ParticleSpec& pj = p[order[b]];
      if (pj.x.x - pi.x.x >= pi.radius + r_max) break;
      const double sum = pi.radius + pj.radius;
      const Vec3 d = pj.x - pi.x;
      if (std::abs(d.x) >= sum || std::abs(d.y) >= sum || std::abs(d.z) >= sum) continue;
      const double overlap = sum - norm(d);
      const double r_min = std::min(pi.radius, pj.radius);
      if (overlap > 0.01 * r_min) {
        const std::size_t i = std::min(order[a], order[b]), j = std::max(order[a], order[b]);
        throw InputError(particle_name(c, i) + " and " + particle_name(c, j) + " overlap by " +
                         format_number(overlap) + " m, more than 1 % of the smaller radius (" +
                         format_number(r_min) + " m)");
      }
    }
  }
}

}  // namespace

void check_placement(const CaseConfig& c) {
  check_walls(c);
  check_overlaps(c);
}

}  // namespace tumble::config
