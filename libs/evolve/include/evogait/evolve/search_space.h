// The box an optimizer searches: one Dimension per gene, with its range and the paper's grid.
//
// Every optimizer works on plain vectors of doubles (Point), one entry per dimension, so the
// library knows nothing about gaits; the evolution service builds a SearchSpace from
// gait::GeneSpecs() and converts Points to Genomes.
//
// Grid. A dimension with L levels and range [a, b] has the grid values
//   non-periodic:  a + k (b - a) / (L - 1),  k = 0 .. L-1   (both ends are grid values)
//   periodic:      a + k (b - a) / L,        k = 0 .. L-1   (b is the same angle as a)
// which is the same formula, evaluated in the same order, as gait::GeneSpec::Level, so a snapped
// Point converts to a Genome that gait::SnapToLevels leaves unchanged.
//
// Unit space. Optimizers draw, mutate and adapt step sizes in u = (x - a) / (b - a), so one
// sigma means the same fraction of the range for every gene whatever its units (degrees,
// radians, hertz, percent).
//
// Periodic dimensions. A phase outside [a, b) is the same gait as the phase wrapped back into
// it, so Clamp wraps periodic genes (x -> a + ((x - a) mod (b - a))) instead of clipping them;
// clipping would pile phases up at the two ends of the range.
//
// Fixed dimensions. A gene with `fixed` set keeps that value in every emitted Point (the paper
// evolves nine genes at a fixed frequency). It still has a range, which must contain the value.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace evogait::evolve {

using Point = std::vector<double>;

struct Dimension {
  std::string name;  // e.g. "hip_pitch_amplitude_deg"; names the dimension in error messages
  double min = 0.0;
  double max = 1.0;
  int levels = 2;               // number of grid values (>= 2)
  bool periodic = false;        // a phase: max is the same as min, the grid excludes max
  std::optional<double> fixed;  // if set, the gene never changes (a periodic one: any angle)
};

struct SearchSpace {
  std::vector<Dimension> dims;

  // Throws Error(kInvalidArgument) naming the first bad dimension: empty or duplicate name,
  // non-finite or empty range, fewer than 2 levels, fixed value outside the range.
  void Validate() const;

  // Number of dimensions.
  std::size_t size() const { return dims.size(); }

  // Indices of the dimensions without a fixed value, in order.
  std::vector<std::size_t> FreeDims() const;

  // The k-th grid value of dimension d, k in [0, levels); throws on a bad d or k.
  double Level(std::size_t d, long long k) const;

  // Index of the grid value nearest to v: non-periodic v is clamped into [min, max] first,
  // periodic v is wrapped into [min, max) and the level past the last one is level 0.
  long long NearestLevel(std::size_t d, double v) const;

  // Every gene to its nearest grid value; fixed genes to their value.
  Point Snap(const Point& x) const;

  // Non-periodic genes clipped into [min, max], periodic genes wrapped into [min, max).
  // Fixed genes are clipped like the others, not set (see Repair).
  Point Clamp(const Point& x) const;

  // Clamp, then set fixed genes, then Snap if `snap`: the form every optimizer emits.
  Point Repair(const Point& x, bool snap) const;

  // x -> (x - min) / (max - min) per gene, and back. No clipping either way.
  std::vector<double> ToUnit(const Point& x) const;
  Point FromUnit(const std::vector<double>& u) const;

  // Number of grid points over the dimensions without a fixed value (1 if all are fixed).
  // Throws Error(kInvalidArgument) if it exceeds 2^63.
  std::uint64_t GridPointCount() const;
};

}  // namespace evogait::evolve
