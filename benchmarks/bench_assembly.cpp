// Assembly (issue #8): time to assemble the residual R and the combined Jacobian
// cK K + cC C + cM M of the benchmark cantilever (bench_common.hpp) for n = 10 ... 1e5
// elements, on a bent, moving state. Variants: R only, static K + R, dynamic K, C, M + R for
// each mass model. Counter "ns_per_element" = real time / n.
//   bench_assembly --benchmark_repetitions=5 [--benchmark_filter=...]
#include <cmath>

#include "bench_common.hpp"
#include "gb_json_lines.hpp"

using namespace slidebeam_bench;

namespace {

struct Fixture {
  explicit Fixture(int n, BeamMassModel mass) : sys(make_model(n, mass)), J(sys.make_jacobian()) {
    const int nf = sys.size();
    u = Eigen::VectorXd::Zero(nf);
    v = Eigen::VectorXd::Zero(nf);
    a = Eigen::VectorXd::Zero(nf);
    R = Eigen::VectorXd::Zero(nf);
    // Bent into an arc of total angle 1.2 rad, moving.
    for (int node = 1; node <= n; ++node) {
      const double x = double(node) / n, th = 1.2 * x;
      const double ux = std::sin(th) / 1.2 - x, uy = (1 - std::cos(th)) / 1.2;
      const auto& d = sys.dofs();
      u[d.equation(d.index(node, 0))] = ux;
      u[d.equation(d.index(node, 1))] = uy;
      u[d.equation(d.index(node, 2))] = th;
      v[d.equation(d.index(node, 1))] = 0.5 * x;
      v[d.equation(d.index(node, 2))] = 0.7 * x;
      a[d.equation(d.index(node, 1))] = -0.3 * x;
    }
  }
  static Model2D make_model(int n, BeamMassModel mass) {
    CantileverSpec c;
    c.n = n;
    c.mass = mass;
    return make_cantilever(c);
  }
  BeamSystem2D sys;
  ResidualSystem::Matrix J;
  Eigen::VectorXd u, v, a, R;
};

enum class Kind { ResidualOnly, StaticKR, DynamicKCMR };

void run(benchmark::State& state, Kind kind, BeamMassModel mass) {
  const int n = static_cast<int>(state.range(0));
  Fixture f(n, mass);
  const bool dynamic = kind == Kind::DynamicKCMR;
  const JacobianCoefficients c = dynamic ? JacobianCoefficients{1.0, 400.0, 160000.0} : JacobianCoefficients{1.0, 0.0, 0.0};
  for (auto _ : state) {
    f.sys.evaluate(0.5, f.u, f.v, f.a, dynamic, c, &f.R, kind == Kind::ResidualOnly ? nullptr : &f.J);
    benchmark::DoNotOptimize(f.R.data());
    benchmark::DoNotOptimize(f.J.valuePtr());
    benchmark::ClobberMemory();
  }
  state.counters["n"] = n;
  state.counters["ns_per_element"] =
      benchmark::Counter(double(state.iterations()) * n * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_assemble_R(benchmark::State& st) { run(st, Kind::ResidualOnly, BeamMassModel::Lumped); }
void BM_assemble_static_KR(benchmark::State& st) { run(st, Kind::StaticKR, BeamMassModel::Lumped); }
void BM_assemble_dynamic_KCMR_lumped(benchmark::State& st) { run(st, Kind::DynamicKCMR, BeamMassModel::Lumped); }
void BM_assemble_dynamic_KCMR_conventional(benchmark::State& st) { run(st, Kind::DynamicKCMR, BeamMassModel::Conventional); }
void BM_assemble_dynamic_KCMR_corotational(benchmark::State& st) { run(st, Kind::DynamicKCMR, BeamMassModel::Corotational); }

}  // namespace

#define SIZES RangeMultiplier(10)->Range(10, 100000)->Unit(benchmark::kMicrosecond)
BENCHMARK(BM_assemble_R)->SIZES;
BENCHMARK(BM_assemble_static_KR)->SIZES;
BENCHMARK(BM_assemble_dynamic_KCMR_lumped)->SIZES;
BENCHMARK(BM_assemble_dynamic_KCMR_conventional)->SIZES;
BENCHMARK(BM_assemble_dynamic_KCMR_corotational)->SIZES;

SLIDEBEAM_BENCHMARK_MAIN()
