// Element kernels (issue #8): internal force + tangent (+ inertia terms and their
// Jacobians C = dR/dv, M = dR/da) per second, one element evaluated on a deformed,
// moving state (large rotation, non-zero rates). Only the consistent co-rotational (CC)
// element exists today; the updated-Lagrangian (UL) and variable-domain (sliding) elements
// get their rows here when they land.
//   bench_kernels --benchmark_repetitions=5 [--benchmark_filter=...]
// Counter "elements_per_second" = kernel evaluations per second of real time.
#include <cmath>

#include "gb_json_lines.hpp"
#include "slidebeam/elements/corotational_beam2d.hpp"

using namespace slidebeam;

namespace {

ElementInput<double, 6> moving_state(bool static_only) {
  ElementInput<double, 6> in;
  // Element [0, 0.1] deformed: chord rotated by ~0.8 rad, nodal rotations 0.75 and 0.9.
  const double L = 0.1, phi = 0.8;
  in.u << 0.0, 0.0, 0.75, L * std::cos(phi) - L + 1e-5, L * std::sin(phi), 0.9;
  in.v << 0.01, -0.02, 0.3, 0.05, 0.08, 0.4;
  in.a << -0.1, 0.2, 1.5, 0.3, -0.2, 2.0;
  in.request.K = true;
  in.request.C = !static_only;
  in.request.M = !static_only;
  in.request.inertia = !static_only;
  return in;
}

CorotationalBeam2D make_element(StrainMeasure measure, BeamMassModel mass) {
  BeamSection2D s;
  s.E = 1.0;
  s.I = 1.0;
  s.A = 1e4;
  s.rho = 1e-4;
  return CorotationalBeam2D({0.0, 0.0}, {0.1, 0.0}, s, measure, mass, false);
}

void run(benchmark::State& state, const CorotationalBeam2D& e, ElementInput<double, 6> in) {
  ElementOutput<double, 6> out;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in.u.data());
    e.evaluate(in, out);
    benchmark::DoNotOptimize(out.residual.data());
    benchmark::DoNotOptimize(out.K.data());
    benchmark::DoNotOptimize(out.M.data());
    benchmark::ClobberMemory();
  }
  state.counters["elements_per_second"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

// Static: internal force + consistent tangent.
void BM_CC_static_CESM(benchmark::State& st) { run(st, make_element(StrainMeasure::Engineering, BeamMassModel::Lumped), moving_state(true)); }
void BM_CC_static_CGSM(benchmark::State& st) { run(st, make_element(StrainMeasure::GreenLagrange, BeamMassModel::Lumped), moving_state(true)); }
// Internal force only (residual evaluations between Newton iterations).
void BM_CC_force_only_CESM(benchmark::State& st) {
  auto in = moving_state(true);
  in.request.K = false;
  run(st, make_element(StrainMeasure::Engineering, BeamMassModel::Lumped), in);
}
// Dynamic: internal force + tangent + inertia force and K, C, M of each mass model.
void BM_CC_dynamic_CESM_lumped(benchmark::State& st) { run(st, make_element(StrainMeasure::Engineering, BeamMassModel::Lumped), moving_state(false)); }
void BM_CC_dynamic_CESM_conventional(benchmark::State& st) { run(st, make_element(StrainMeasure::Engineering, BeamMassModel::Conventional), moving_state(false)); }
void BM_CC_dynamic_CESM_corotational(benchmark::State& st) { run(st, make_element(StrainMeasure::Engineering, BeamMassModel::Corotational), moving_state(false)); }
void BM_CC_dynamic_CGSM_corotational(benchmark::State& st) { run(st, make_element(StrainMeasure::GreenLagrange, BeamMassModel::Corotational), moving_state(false)); }

}  // namespace

BENCHMARK(BM_CC_force_only_CESM);
BENCHMARK(BM_CC_static_CESM);
BENCHMARK(BM_CC_static_CGSM);
BENCHMARK(BM_CC_dynamic_CESM_lumped);
BENCHMARK(BM_CC_dynamic_CESM_conventional);
BENCHMARK(BM_CC_dynamic_CESM_corotational);
BENCHMARK(BM_CC_dynamic_CGSM_corotational);

SLIDEBEAM_BENCHMARK_MAIN()
