// Downstream use of the installed header-only library: a cantilever under an end moment
// a = pi/2 with 32 CGSM elements must land within 1e-6 L of the exact arc tip
// (L sin a / a, L (1 - cos a) / a).
#include <cmath>
#include <cstdio>
#include <slidebeam/frame/beam_system.hpp>
#include <slidebeam/solvers/static_analysis.hpp>

int main() {
  using namespace slidebeam;
  Model2D model;
  BeamSection2D s;
  s.E = 1.0;
  s.A = 1e6;
  s.I = 1.0;
  const auto ids = model.add_straight_beam({0, 0}, {1, 0}, 32, s);
  model.clamp(ids.front());
  const double a = M_PI / 2;
  model.add_load(ids.back(), THETA, a);
  BeamSystem2D system(model);
  const StaticResult r = solve_static(system, StaticSettings{});
  const Eigen::VectorXd u = system.expand(r.steps.back().u);
  const double x = 1 + u[3 * ids.back()], y = u[3 * ids.back() + 1];
  const double err = std::hypot(x - std::sin(a) / a, y - (1 - std::cos(a)) / a);
  std::printf("consumer: tip error %.3e\n", err);
  return (r.completed && err < 1e-6) ? 0 : 1;
}
