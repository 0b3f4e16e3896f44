// Boolean compositions of solids. Where each result is an exact distance and
// where only a bound is tabulated in solid.hpp.
#include <algorithm>
#include <limits>

#include "core/error.hpp"
#include "geometry/solid.hpp"

namespace tumble::geometry {
namespace {

class Union final : public Solid {
 public:
  explicit Union(std::vector<SolidPtr> parts) : parts_(std::move(parts)) {}
  double distance(const Eigen::Vector3d& p) const override {
    double d = std::numeric_limits<double>::max();
    for (const auto& s : parts_) d = std::min(d, s->distance(p));
    return d;
  }

 private:
  std::vector<SolidPtr> parts_;
};

class Intersection final : public Solid {
 public:
  explicit Intersection(std::vector<SolidPtr> parts) : parts_(std::move(parts)) {}
  double distance(const Eigen::Vector3d& p) const override {
    double d = -std::numeric_limits<double>::max();
    for (const auto& s : parts_) d = std::max(d, s->distance(p));
    return d;
  }

 private:
  std::vector<SolidPtr> parts_;
};

class Complement final : public Solid {
 public:
  explicit Complement(SolidPtr s) : s_(std::move(s)) {}
  double distance(const Eigen::Vector3d& p) const override { return -s_->distance(p); }

 private:
  SolidPtr s_;
};

std::vector<SolidPtr> checked(std::vector<SolidPtr> parts, const char* what) {
  if (parts.empty()) throw InputError(std::string("geometry: ") + what + " of no solids");
  for (const auto& s : parts)
    if (!s) throw InputError(std::string("geometry: ") + what + " of a null solid");
  return parts;
}

}  // namespace

SolidPtr make_union(std::vector<SolidPtr> parts) {
  parts = checked(std::move(parts), "union");
  if (parts.size() == 1) return parts.front();
  return std::make_shared<Union>(std::move(parts));
}

SolidPtr make_union(SolidPtr a, SolidPtr b) { return make_union(std::vector<SolidPtr>{a, b}); }

SolidPtr make_intersection(std::vector<SolidPtr> parts) {
  parts = checked(std::move(parts), "intersection");
  if (parts.size() == 1) return parts.front();
  return std::make_shared<Intersection>(std::move(parts));
}

SolidPtr make_intersection(SolidPtr a, SolidPtr b) {
  return make_intersection(std::vector<SolidPtr>{a, b});
}

SolidPtr make_complement(SolidPtr a) {
  auto parts = checked({std::move(a)}, "complement");
  return std::make_shared<Complement>(std::move(parts.front()));
}

SolidPtr make_difference(SolidPtr a, SolidPtr b) {
  return make_intersection(std::move(a), make_complement(std::move(b)));
}

}  // namespace tumble::geometry
