// End-to-end benchmark (issue #8): a large-rotation co-rotational cantilever under a
// suddenly applied tip load, Newmark average acceleration, full Newton to a residual-energy
// tolerance. One JSON line per repetition and one summary line (medians and spread) on
// stdout. Usage:
//   bench_end_to_end --n 1000 [--steps 1000] [--dt 0.005] [--reps 5] [--k 3]
//                    [--mass lumped|conventional|corotational] [--measure cesm|cgsm]
//                    [--abs-energy 1e-12] [--rel-energy 0] [--cutbacks 0] [--tip tip.csv]
//                    [--predictor last|acceleration|velocity] [--line-search 0|1] [--rho-inf r] [--res-tol 1e-6]
//                    [--energy-residual current|updated] [--band-assembly 1|0] [--scheme energy-conserving]
// --band-assembly 0: the Jacobian goes through the sparse matrix and its copy into the band
// storage (TimeIntegrationSettings::band_assembly = false): the same numbers, for timing.
// --energy-residual updated: the energy test multiplies dx_k with R(x_k + dx_k), as OpenSees'
// EnergyIncr (NewtonSettings::energy_residual); current (default): with R(x_k).
// --tip writes the tip history (t, u1, u2, theta, iterations) of the last repetition.
// Peak memory (ru_maxrss) is per process: run one n per process to read it (run_end_to_end.py does).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>

#include "bench_common.hpp"
#include "slidebeam/solvers/energy_conserving.hpp"

using namespace slidebeam_bench;

int main(int argc, char** argv) {
  slidebeam_bench::print_machine_context("end_to_end");
  CantileverSpec spec;
  spec.n = static_cast<int>(arg_long(argc, argv, "--n", 100));
  spec.k = arg_double(argc, argv, "--k", 3.0);
  if (!parse_mass(arg_string(argc, argv, "--mass", "lumped"), spec.mass)) {
    std::cerr << "--mass must be lumped, conventional or corotational\n";
    return 2;
  }
  const std::string measure = arg_string(argc, argv, "--measure", "cesm");
  spec.measure = measure == "cgsm" ? StrainMeasure::GreenLagrange : StrainMeasure::Engineering;
  const long steps = arg_long(argc, argv, "--steps", 1000);
  const double dt = arg_double(argc, argv, "--dt", 0.005);
  const int reps = static_cast<int>(arg_long(argc, argv, "--reps", 5));
  const double abs_energy = arg_double(argc, argv, "--abs-energy", 1e-12);
  const double rel_energy = arg_double(argc, argv, "--rel-energy", 0.0);
  const std::string tip_file = arg_string(argc, argv, "--tip", "");
  const int cutbacks = static_cast<int>(arg_long(argc, argv, "--cutbacks", 0));
  const std::string predictor = arg_string(argc, argv, "--predictor", "last");
  const bool line_search = arg_long(argc, argv, "--line-search", 0) != 0;
  const double rho_inf = arg_double(argc, argv, "--rho-inf", -1.0);  // given: generalized-alpha instead of Newmark
  const std::string scheme = arg_string(argc, argv, "--scheme", "");  // "energy-conserving": the discrete-gradient scheme (needs --mass lumped)
  const std::string energy_residual = arg_string(argc, argv, "--energy-residual", "current");
  if (energy_residual != "current" && energy_residual != "updated") {
    std::cerr << "--energy-residual must be current or updated, got '" << energy_residual << "'\n";
    return 2;
  }
  // Residual-norm guard ||R|| <= res_tol x scale (NewtonSettings::residual_tolerance); 0 switches it
  // off, leaving the energy test alone (OpenSees EnergyIncr has no such guard).
  const double res_tol = arg_double(argc, argv, "--res-tol", 1e-6);
  const bool band_assembly = arg_long(argc, argv, "--band-assembly", 1) != 0;

  std::vector<double> walls, cpus, per_iter;
  long iterations = 0;
  double setup_wall = 0.0;
  bool ok = true;
  for (int r = 0; r < reps; ++r) {
    const double s0 = wall_seconds();
    const Model2D model = make_cantilever(spec);
    BeamSystem2D sys(model);
    TimeIntegrationSettings s;
    s.dt = dt;
    s.t_end = dt * static_cast<double>(steps);
    s.beta = 0.25;
    s.gamma = 0.5;
    // Residual-energy convergence, absolute (as OpenSees' EnergyIncr test): E_k <= abs_energy.
    // The relative test is switched off unless asked for (0 would mean "E_k <= 0").
    s.newton.energy_tolerance = rel_energy > 0.0 ? rel_energy : 1e-300;
    s.newton.absolute_energy_tolerance = abs_energy;
    s.newton.energy_residual = energy_residual == "updated" ? EnergyResidual::Updated : EnergyResidual::Current;
    s.predictor = predictor == "acceleration" ? StepPredictor::ConstantAcceleration
                  : predictor == "velocity"   ? StepPredictor::ConstantVelocity
                                              : StepPredictor::LastState;
    s.newton.line_search = line_search;
    s.newton.residual_tolerance = res_tol > 0.0 ? res_tol : std::numeric_limits<double>::infinity();
    if (rho_inf >= 0.0) {
      s.scheme = TimeScheme::GeneralizedAlpha;
      s.rho_inf = rho_inf;
    }
    if (scheme == "energy-conserving") s.scheme = TimeScheme::EnergyConserving;
    s.max_cutbacks = cutbacks;  // 0: a failed step ends the run (fixed dt, as OpenSees)
    s.band_assembly = band_assembly;
    const bool want_tip = !tip_file.empty() && r == reps - 1;
    s.record_every = want_tip ? 1 : static_cast<int>(steps);  // DynamicResult keeps every recorded state
    const int tip_eq[3] = {sys.dofs().equation(sys.dofs().index(spec.n, 0)), sys.dofs().equation(sys.dofs().index(spec.n, 1)),
                           sys.dofs().equation(sys.dofs().index(spec.n, 2))};
    std::vector<std::array<double, 5>> tip;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sys.size());
    const double w0 = wall_seconds(), c0 = cpu_seconds();
    setup_wall = w0 - s0;
    const auto observe = [&](const DynamicState& st) {
      if (want_tip) tip.push_back({st.t, st.u[tip_eq[0]], st.u[tip_eq[1]], st.u[tip_eq[2]], double(st.iterations)});
    };
    DynamicResult res;
    bool band_active = false;
    if (s.scheme == TimeScheme::EnergyConserving) {
      EnergyConservingIntegrator ec(sys, energy_conserving_settings(s));
      res = ec.run(zero, zero, observe);
    } else {
      TimeIntegrator ti(sys, s);
      res = ti.run(zero, zero, observe);
      band_active = ti.band_assembly_active();
    }
    const double w1 = wall_seconds(), c1 = cpu_seconds();
    if (!res.completed) {
      std::cerr << "run did not complete: " << res.message << "\n";
      ok = false;
    }
    iterations = res.total_iterations;
    const double wall = w1 - w0, cpu = c1 - c0;
    walls.push_back(wall);
    cpus.push_back(cpu);
    per_iter.push_back(1e9 * wall / (double(spec.n) * double(res.total_iterations)));
    const Eigen::Vector3d last(res.states.back().u[tip_eq[0]], res.states.back().u[tip_eq[1]], res.states.back().u[tip_eq[2]]);
    std::printf(
        "{\"benchmark\":\"end_to_end\",\"scheme\":\"%s\",\"rep\":%d,\"n\":%d,\"mass\":\"%s\",\"measure\":\"%s\",\"steps\":%ld,\"dt\":%g,"
        "\"k\":%g,\"energy_residual\":\"%s\",\"band_assembly\":%s,\"completed\":%s,\"wall_s\":%.6f,\"cpu_s\":%.6f,\"setup_s\":%.6f,\"iterations\":%ld,"
        "\"iterations_per_step\":%.4f,\"ns_per_element_iteration\":%.2f,\"tip\":[%.10g,%.10g,%.10g]}\n",
        scheme.empty() ? (rho_inf >= 0.0 ? "generalized-alpha" : "newmark") : scheme.c_str(), r, spec.n, mass_name(spec.mass), measure.c_str(), res.steps, dt, spec.k, energy_residual.c_str(),
        band_active ? "true" : "false", res.completed ? "true" : "false", wall, cpu,
        setup_wall, res.total_iterations, double(res.total_iterations) / double(std::max(1L, res.steps)), per_iter.back(),
        last[0], last[1], last[2]);
    std::fflush(stdout);
    if (want_tip) {
      std::ofstream f(tip_file);
      f.precision(17);
      f << "t,u1,u2,theta,iterations\n";
      for (const auto& row : tip) f << row[0] << ',' << row[1] << ',' << row[2] << ',' << row[3] << ',' << row[4] << '\n';
    }
  }
  const auto mm = std::minmax_element(walls.begin(), walls.end());
  const auto mmn = std::minmax_element(per_iter.begin(), per_iter.end());
  std::printf(
      "{\"benchmark\":\"end_to_end_summary\",\"n\":%d,\"mass\":\"%s\",\"measure\":\"%s\",\"reps\":%d,\"steps\":%ld,"
      "\"wall_s_median\":%.6f,\"wall_s_min\":%.6f,\"wall_s_max\":%.6f,\"cpu_s_median\":%.6f,\"time_per_step_ms\":%.5f,"
      "\"iterations_per_step\":%.4f,\"ns_per_element_iteration_median\":%.2f,\"ns_per_element_iteration_min\":%.2f,"
      "\"ns_per_element_iteration_max\":%.2f,\"peak_rss_mib\":%.2f,\"completed\":%s}\n",
      spec.n, mass_name(spec.mass), measure.c_str(), reps, steps, median(walls), *mm.first, *mm.second, median(cpus),
      1e3 * median(walls) / double(steps), double(iterations) / double(steps), median(per_iter), *mmn.first, *mmn.second,
      peak_rss_mib(), ok ? "true" : "false");
  return ok ? 0 : 1;
}
