// Standard benchmark functions and a driver for the optimizer tests.
//
// The optimizers maximise, so the driver tells fitness = -f and reports the smallest f seen.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "evogait/evolve/optimizer.h"
#include "evogait/evolve/search_space.h"

namespace evogait::evolve::testing {

// prefix followed by i, e.g. "x3" (built in place: GCC 12 reports a false -Wrestrict for
// Numbered("x", static_cast<std::size_t>(i))).
inline std::string Numbered(std::string prefix, int i) {
  prefix += std::to_string(i);
  return prefix;
}

// n continuous dimensions named x0.. on [lo, hi], each with `levels` grid values.
inline SearchSpace Box(int n, double lo, double hi, int levels = 11) {
  SearchSpace s;
  for (int i = 0; i < n; ++i) {
    s.dims.push_back({Numbered("x", i), lo, hi, levels, false, std::nullopt});
  }
  return s;
}

// sum x_i^2; minimum 0 at the origin.
inline double Sphere(const Point& x) {
  double f = 0.0;
  for (double v : x) f += v * v;
  return f;
}

// sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2; minimum 0 at (1, ..., 1).
inline double Rosenbrock(const Point& x) {
  double f = 0.0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i + 1] - x[i] * x[i];
    const double b = 1.0 - x[i];
    f += 100.0 * a * a + b * b;
  }
  return f;
}

// 10 n + sum x_i^2 - 10 cos(2 pi x_i); minimum 0 at the origin, a local minimum at every
// integer point.
inline double Rastrigin(const Point& x) {
  double f = 10.0 * static_cast<double>(x.size());
  for (double v : x) f += v * v - 10.0 * std::cos(2.0 * std::numbers::pi * v);
  return f;
}

using Objective = std::function<double(const Point&)>;

struct RunResult {
  double best_f = std::numeric_limits<double>::infinity();
  int evaluations = 0;
};

// Asks and tells until max_evaluations points were evaluated or best_f < target.
inline RunResult Minimise(Optimizer& opt, const Objective& f, int max_evaluations,
                          double target = -std::numeric_limits<double>::infinity()) {
  RunResult r;
  while (r.evaluations < max_evaluations && r.best_f >= target && !opt.Exhausted()) {
    const std::vector<Point> points = opt.Ask();
    std::vector<double> fitness;
    for (const Point& p : points) {
      const double v = f(p);
      r.best_f = std::min(r.best_f, v);
      fitness.push_back(-v);
    }
    r.evaluations += static_cast<int>(points.size());
    opt.Tell(points, fitness);
  }
  return r;
}

// The Ask() outputs of `generations` generations told fitness -f.
inline std::vector<std::vector<Point>> AskSequence(Optimizer& opt, const Objective& f,
                                                   int generations) {
  std::vector<std::vector<Point>> seq;
  for (int g = 0; g < generations; ++g) {
    seq.push_back(opt.Ask());
    std::vector<double> fitness;
    for (const Point& p : seq.back()) fitness.push_back(-f(p));
    opt.Tell(seq.back(), fitness);
  }
  return seq;
}

}  // namespace evogait::evolve::testing
