// 3D updated Lagrangian beam benchmark (issue #21): the element kernel and the 45-degree bend
// (dissertation section 2.1.1.7; examples/bend45.toml: arc of radius 100 in over 45 degrees,
// 1 x 1 in square, E = 1e7 psi, G = 5e6 psi, J = 0.140577 in^4, tip load 600 lb along +z,
// 60 increments, full Newton capped at 30 iterations, up to 8 halvings).
// JSON lines on stdout (ratios in one run; no timing is asserted anywhere):
//   "ul3d_kernel"  microseconds per element evaluation: R + K of the 3D element, its UL
//                  kernel alone (local_force with K), R only; the planar UL element's R + K
//                  in the same run, and the ratio
//   "ul3d_bend45"  one line per n: converged states, iterations, wall / CPU seconds,
//                  microseconds per element-iteration, the tip
// Usage: bench_ul3d [--n 8,64,256] [--kernel-seconds 0.5]
#include <cstdio>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "slidebeam/elements/ul_beam2d.hpp"
#include "slidebeam/elements/ul_beam3d.hpp"
#include "slidebeam/frame/beam_system3d.hpp"
#include "slidebeam/solvers/static_analysis.hpp"

using namespace slidebeam_bench;

namespace {

template <class T>
inline void keep(const T& x) {
  asm volatile("" : : "g"(&x) : "memory");
}

BeamSection3D bend_section() {
  BeamSection3D s;
  s.E = 1e7;
  s.G = 5e6;
  s.A = 1.0;
  s.Iy = s.Iz = 1.0 / 12;
  s.J = 0.140577;
  return s;
}

/// Microseconds per call of f, timed for about `seconds`.
template <class F>
double time_per_call_us(double seconds, F&& f) {
  long calls = 0;
  const double t0 = cpu_seconds();
  double t = t0;
  while (t - t0 < seconds) {
    for (int i = 0; i < 100; ++i) f();
    calls += 100;
    t = cpu_seconds();
  }
  return (t - t0) / static_cast<double>(calls) * 1e6;
}

void kernel_benchmark(double seconds) {
  using V12 = Eigen::Matrix<double, 12, 1>;
  // An element of the 64-element bend after one increment (l = 1.23 in), a further trial increment.
  UpdatedLagrangianBeam3D e({0, 0, 0}, {1.2266, 0.0075, 0}, bend_section(), {0, 0, 1});
  V12 q = V12::Zero();
  q << 0, 0, 0, 1e-4, -2e-4, 3e-4, 1e-3, 2e-4, 2e-2, 2e-4, -1e-2, 4e-4;
  e.commit(q);
  q *= 1.5;
  V12 f;
  Eigen::Matrix<double, 12, 12> K;
  const V12 ub = e.local_increment(q);
  const double rk = time_per_call_us(seconds, [&] { e.internal_force<double>(q, f, &K); keep(K); });
  const double lk = time_per_call_us(seconds, [&] { e.local_force<double>(ub, f, &K); keep(K); });
  const double r = time_per_call_us(seconds, [&] { e.internal_force<double>(q, f, nullptr); keep(f); });
  BeamSection2D s2;
  s2.E = 1e7;
  s2.A = 1.0;
  s2.I = 1.0 / 12;
  UpdatedLagrangianBeam2D p({0, 0}, {1.2266, 0.0075}, s2, 5e6 * 0.140577 / (1.0 / 6));
  Eigen::Matrix<double, 6, 1> q2, f2;
  q2 << 0, 0, 3e-4, 1e-3, 2e-2, 4e-4;
  p.commit(q2);
  q2 *= 1.5;
  Eigen::Matrix<double, 6, 6> K2;
  const double pk = time_per_call_us(seconds, [&] { p.internal_force<double>(q2, f2, &K2); keep(K2); });
  std::printf("{\"benchmark\":\"ul3d_kernel\",\"us_R_K\":%.3f,\"us_ul_kernel_K\":%.3f,\"us_transformation_K\":%.3f,"
              "\"us_R\":%.3f,\"us_planar_ul_R_K\":%.3f,\"ratio_3d_over_planar\":%.1f}\n",
              rk, lk, rk - lk, r, pk, rk / pk);
}

void bend45(int n) {
  Model3D m;
  std::vector<int> ids;
  for (int i = 0; i <= n; ++i) {
    const double ph = M_PI / 4 * i / n;
    ids.push_back(m.add_node(100 * std::sin(ph), 100 * (1 - std::cos(ph)), 0));
  }
  for (int i = 0; i < n; ++i) m.add_beam(ids[i], ids[i + 1], bend_section(), Eigen::Vector3d(0, 0, 1));
  m.clamp(ids[0]);
  m.add_load(ids.back(), UZ, 600.0);
  BeamSystem3D sys(m);
  StaticSettings st;
  st.increments = 60;
  st.newton.max_iterations = 30;
  st.max_cutbacks = 8;
  st.line_search_retry = false;  // as the case runner
  const double w0 = wall_seconds(), c0 = cpu_seconds();
  const StaticResult r = solve_static(sys, st, {}, [&](double l) { return std::abs(l) * 600; });
  const double wall = wall_seconds() - w0, cpu = cpu_seconds() - c0;
  const Eigen::Vector3d tip = sys.displacement(ids.back(), r.steps.back().u);
  std::printf("{\"benchmark\":\"ul3d_bend45\",\"n\":%d,\"completed\":%s,\"states\":%d,\"iterations\":%d,\"wall_s\":%.3f,"
              "\"cpu_s\":%.3f,\"us_per_element_iteration\":%.2f,\"tip\":[%.6f,%.6f,%.6f]}\n",
              n, r.completed ? "true" : "false", r.converged_states, r.iterations, wall, cpu,
              cpu / (static_cast<double>(r.iterations) * n) * 1e6, tip.x(), tip.y(), tip.z());
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<long> ns = arg_list(argc, argv, "--n", {8, 64, 256});
  kernel_benchmark(arg_double(argc, argv, "--kernel-seconds", 0.5));
  for (long n : ns) bend45(static_cast<int>(n));
  return 0;
}
