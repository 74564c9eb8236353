#include "evogait/evolve/search_space.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "evogait/common/error.h"

namespace evogait::evolve {
namespace {

constexpr std::uint64_t kMaxGridPoints = std::uint64_t{1} << 63;

// Grid steps between min and max: periodic grids exclude max, so they have one more.
double Divisions(const Dimension& dim) {
  return static_cast<double>(dim.periodic ? dim.levels : dim.levels - 1);
}

// Wraps v into [min, max), the half-open period of a periodic dimension.
double Wrap(const Dimension& dim, double v) {
  if (v >= dim.min && v < dim.max) return v;  // keep in-range values exact
  const double period = dim.max - dim.min;
  double w = dim.min + std::fmod(v - dim.min, period);
  if (w < dim.min) w += period;
  if (w >= dim.max) w = dim.min;  // rounding can land exactly on max, which is min again
  return w;
}

// Throws unless x has one finite value per dimension.
void CheckPoint(const SearchSpace& space, const std::vector<double>& x) {
  if (x.size() != space.size()) {
    ThrowInvalid("point: has " + std::to_string(x.size()) + " values, the search space has " +
                 std::to_string(space.size()) + " dimensions");
  }
  for (std::size_t d = 0; d < x.size(); ++d) {
    if (!std::isfinite(x[d])) ThrowInvalid(space.dims[d].name + ": value must be finite");
  }
}

}  // namespace

void SearchSpace::Validate() const {
  if (dims.empty()) ThrowInvalid("dims: the search space needs at least one dimension");
  std::set<std::string> names;
  for (std::size_t d = 0; d < dims.size(); ++d) {
    const Dimension& dim = dims[d];
    if (dim.name.empty()) ThrowInvalid("dims[" + std::to_string(d) + "].name: must not be empty");
    if (!names.insert(dim.name).second) ThrowInvalid(dim.name + ": duplicate dimension name");
    if (!std::isfinite(dim.min)) ThrowInvalid(dim.name + ".min: must be finite");
    if (!std::isfinite(dim.max)) ThrowInvalid(dim.name + ".max: must be finite");
    if (!(dim.max > dim.min)) ThrowInvalid(dim.name + ".max: must be greater than min");
    if (dim.levels < 2) {
      ThrowInvalid(dim.name + ".levels: must be at least 2 (got " + std::to_string(dim.levels) +
                   ")");
    }
    if (dim.fixed) {
      const double f = *dim.fixed;
      if (!std::isfinite(f)) ThrowInvalid(dim.name + ".fixed: must be finite");
      // A fixed phase is any angle: it is set as given, never searched.
      const bool inside = dim.periodic || (f >= dim.min && f <= dim.max);
      if (!inside) {
        ThrowInvalid(dim.name + ".fixed: " + FormatNumber(f) + " is outside [" +
                     FormatNumber(dim.min) + ", " + FormatNumber(dim.max) +
                     (dim.periodic ? ")" : "]"));
      }
    }
  }
}

std::vector<std::size_t> SearchSpace::FreeDims() const {
  std::vector<std::size_t> free;
  for (std::size_t d = 0; d < dims.size(); ++d) {
    if (!dims[d].fixed) free.push_back(d);
  }
  return free;
}

double SearchSpace::Level(std::size_t d, long long k) const {
  if (d >= dims.size()) ThrowInvalid("dimension index " + std::to_string(d) + " is out of range");
  const Dimension& dim = dims[d];
  if (k < 0 || k >= dim.levels) {
    ThrowInvalid(dim.name + ": level " + std::to_string(k) + " is outside [0, " +
                 std::to_string(dim.levels) + ")");
  }
  const double v = dim.min + (dim.max - dim.min) * static_cast<double>(k) / Divisions(dim);
  return std::min(v, dim.max);  // the last non-periodic level must not round past max
}

long long SearchSpace::NearestLevel(std::size_t d, double v) const {
  if (d >= dims.size()) ThrowInvalid("dimension index " + std::to_string(d) + " is out of range");
  const Dimension& dim = dims[d];
  if (!std::isfinite(v)) ThrowInvalid(dim.name + ": value must be finite");
  const double inside = dim.periodic ? Wrap(dim, v) : std::clamp(v, dim.min, dim.max);
  const double pos = (inside - dim.min) / (dim.max - dim.min) * Divisions(dim);
  long long k = std::llround(pos);
  if (dim.periodic && k >= dim.levels) k = 0;  // max is the same phase as min
  return std::clamp<long long>(k, 0, dim.levels - 1);
}

Point SearchSpace::Snap(const Point& x) const {
  CheckPoint(*this, x);
  Point out(x.size());
  for (std::size_t d = 0; d < x.size(); ++d) {
    out[d] = dims[d].fixed ? *dims[d].fixed : Level(d, NearestLevel(d, x[d]));
  }
  return out;
}

Point SearchSpace::Clamp(const Point& x) const {
  CheckPoint(*this, x);
  Point out(x.size());
  for (std::size_t d = 0; d < x.size(); ++d) {
    const Dimension& dim = dims[d];
    out[d] = dim.periodic ? Wrap(dim, x[d]) : std::clamp(x[d], dim.min, dim.max);
  }
  return out;
}

Point SearchSpace::Repair(const Point& x, bool snap) const {
  Point out = Clamp(x);
  for (std::size_t d = 0; d < out.size(); ++d) {
    if (dims[d].fixed) out[d] = *dims[d].fixed;
  }
  return snap ? Snap(out) : out;
}

std::vector<double> SearchSpace::ToUnit(const Point& x) const {
  CheckPoint(*this, x);
  std::vector<double> u(x.size());
  for (std::size_t d = 0; d < x.size(); ++d) {
    u[d] = (x[d] - dims[d].min) / (dims[d].max - dims[d].min);
  }
  return u;
}

Point SearchSpace::FromUnit(const std::vector<double>& u) const {
  CheckPoint(*this, u);
  Point x(u.size());
  for (std::size_t d = 0; d < u.size(); ++d) {
    x[d] = dims[d].min + u[d] * (dims[d].max - dims[d].min);
  }
  return x;
}

std::uint64_t SearchSpace::GridPointCount() const {
  std::uint64_t n = 1;
  for (const Dimension& dim : dims) {
    if (dim.fixed) continue;
    const auto levels = static_cast<std::uint64_t>(dim.levels);
    if (n > kMaxGridPoints / levels) {
      ThrowInvalid(dim.name + ".levels: the grid has more than 2^63 points");
    }
    n *= levels;
  }
  return n;
}

}  // namespace evogait::evolve
