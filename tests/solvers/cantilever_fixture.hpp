#pragma once
// A clamped cantilever of length 1 along +x with EI = 1 (so loads are the nondimensional
// k = PL^2/EI, a = ML/EI) and EA = 1e9 (axial strain <= 1e-8 for the loads used, far
// below the discretisation errors checked: the references are inextensible elastica).
#include <Eigen/Core>

#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/solvers/static_analysis.hpp"

namespace slidebeam::testing {

struct TipState {
  double x, y, theta;
  int iterations;
  bool completed;
};

inline BeamSection2D unit_section() {
  BeamSection2D s;
  s.E = 1.0;
  s.I = 1.0;
  s.A = 1e9;
  return s;
}

/// Static cantilever with tip loads (fx, fy, m) at load factor 1.
inline TipState solve_cantilever(int elements, StrainMeasure measure, double fx, double fy, double m,
                                 int increments, NewtonMethod method = NewtonMethod::Full, int max_iterations = 30,
                                 double EA = 1e9) {
  Model2D model;
  BeamSection2D section = unit_section();
  section.A = EA;
  const auto ids = model.add_straight_beam({0, 0}, {1, 0}, elements, section, measure);
  model.clamp(ids.front());
  const int tip = ids.back();
  if (fx != 0) model.add_load(tip, U1, fx);
  if (fy != 0) model.add_load(tip, U2, fy);
  if (m != 0) model.add_load(tip, THETA, m);
  BeamSystem2D system(model);
  StaticSettings settings;
  settings.increments = increments;
  settings.newton.method = method;
  settings.newton.max_iterations = max_iterations;
  settings.max_cutbacks = 10;
  const double scale = std::sqrt(fx * fx + fy * fy + m * m);
  const StaticResult res = solve_static(system, settings, {}, [&](double l) { return std::abs(l) * scale; });
  const Eigen::VectorXd u = system.expand(res.steps.back().u);
  const int i = system.dofs().index(tip, 0);
  return {1.0 + u[i], u[i + 1], u[i + 2], res.total_iterations(), res.completed};
}

}  // namespace slidebeam::testing
