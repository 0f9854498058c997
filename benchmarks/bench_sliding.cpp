// Sliding-beam benchmark (issues #5 and #8): the co-rotational variable-domain element
// (elements/sliding_corotational_beam2d.hpp) and the reverse-spaghetti run of section 6.1.1
// (Stylianou 1993): L0 = 0.4255 m extruding at V = 0.041 m/s, E = 68.96e9 Pa,
// A = 4.3434e-5 m^2, I = 1.059e-11 m^4, rho = 3144.3858 kg/m^3, CGSM, no damping, static tip
// deflection 0.01 m released at t = 0 (preload f2 found by a secant iteration, as
// io/sliding_case.hpp does), Newmark average acceleration, full Newton (default tolerances).
// JSON lines on stdout:
//   "sliding_kernel"      element evaluations per second: R + K + C + M, and R only (dynamic);
//                         the per-step outputs (energies + drive force) fused and separate
//   "sliding_run"         one line per (n, repetition): wall / CPU time, time per step,
//                         iterations per step, ns per element per iteration, tip at t_end,
//                         max |tip deflection| over the last 2 s
//   "sliding_run_summary" per n: medians over the repetitions
//   "sliding_fit"         growth exponent of the run time in n (least squares of log-log)
//   "sliding_convergence" max |tip| over the last 2 s vs n, relative to the finest n
// Usage:
//   bench_sliding [--mode all|kernel|run] [--n 4,8,16,32,64,128] [--t-end 10] [--dt 1e-3]
//                 [--reps 3] [--kernel-seconds 0.5] [--tip tip_n.csv (prefix; one file per n)]
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "slidebeam/elements/sliding_corotational_beam2d.hpp"
#include "slidebeam/sliding/sliding_run.hpp"

using namespace slidebeam_bench;
using Element = slidebeam::SlidingCorotationalBeam2D;

namespace {

BeamSection2D spaghetti_section() {  // section 6.1.1
  BeamSection2D s;
  s.E = 68.96e9;
  s.A = 4.3434e-5;
  s.I = 1.059e-11;
  s.rho = 3144.3858;
  return s;
}

constexpr double kL0 = 0.4255, kV = 0.041, kDeflection = 0.01;

// Keeps the optimizer from dropping the kernel calls.
template <class T>
inline void keep(const T& x) {
  asm volatile("" : : "g"(&x) : "memory");
}

void kernel_benchmark(double seconds, int reps) {
  const Element e(spaghetti_section(), StrainMeasure::GreenLagrange);
  // Element 2 of 8 of the spaghetti at t = 5 s, deformed and moving (large local rotations).
  const AxialState st{kL0 + 5.0 * kV, kV, 0.0, 0.0};
  const SlidingElementMotion m = SlidingElementMotion::at(st, 2, 8);
  Element::Vec6 q, qd, qdd;
  q << -0.002, 0.01, 0.15, -0.004, 0.02, 0.25;
  qd << 0.003, -0.05, 0.2, 0.01, 0.04, -0.15;
  qdd << -0.2, 0.3, 1.0, 0.1, -0.4, 0.7;
  // 0: R + K + C + M, 1: R, 2: the per-step outputs (energies() in one pass), 3: the same
  // outputs by the separate Lagrangian functions (hyper-dual drive force).
  const char* names[4] = {"R+K+C+M", "R", "outputs", "outputs_separate"};
  for (int variant = 0; variant < 4; ++variant) {
    const bool full = variant == 0;
    std::vector<double> rates;
    for (int r = 0; r < reps; ++r) {
      Element::Vec6 R;
      Element::Mat6 K, C, M;
      long count = 0;
      const double w0 = wall_seconds(), c0 = cpu_seconds();
      double c1 = c0;
      while (c1 - c0 < seconds) {
        for (int k = 0; k < 1000; ++k) {
          keep(q);
          if (variant <= 1) {
            e.evaluate(m, q, qd, qdd, true, R, full ? &K : nullptr, full ? &C : nullptr, full ? &M : nullptr);
          } else if (variant == 2) {
            const SlidingElementEnergies en = e.energies(m, q, qd, qdd);
            R[0] = en.kinetic + en.strain + en.gravity + en.drive_force;
          } else {
            R[0] = e.kinetic_energy(m, q, qd) + e.strain_energy(m, q) + e.gravity_energy(m, q) + e.drive_force(m, q, qd, qdd);
          }
          keep(R);
          keep(K);
          keep(C);
          keep(M);
        }
        count += 1000;
        c1 = cpu_seconds();
      }
      const double w1 = wall_seconds();
      rates.push_back(double(count) / (c1 - c0));
      std::printf(
          "{\"benchmark\":\"sliding_kernel\",\"what\":\"%s\",\"rep\":%d,\"evaluations\":%ld,\"cpu_s\":%.6f,\"wall_s\":%.6f,"
          "\"evaluations_per_cpu_second\":%.1f,\"ns_per_evaluation_cpu\":%.2f}\n",
          names[variant], r, count, c1 - c0, w1 - w0, rates.back(), 1e9 / rates.back());
      std::fflush(stdout);
    }
    std::printf("{\"benchmark\":\"sliding_kernel_summary\",\"what\":\"%s\",\"reps\":%d,\"evaluations_per_cpu_second_median\":%.1f,"
                "\"ns_per_evaluation_cpu_median\":%.2f}\n",
                names[variant], reps, median(rates), 1e9 / median(rates));
    std::fflush(stdout);
  }
}

SlidingBeamOptions options(int n) {
  SlidingBeamOptions o;
  o.elements = n;
  return o;
}

/// Transverse tip preload giving the static tip deflection kDeflection (secant, from the
/// linear cantilever P L^3 / (3 EI)).
double preload_for_deflection(const Element& e, int n, const NewtonSettings& ns) {
  const std::function<SlidingBeamSystem<Element>()> make = [&] { return SlidingBeamSystem<Element>(e, AxialMotion::quadratic(kL0, kV), options(n)); };
  return find_tip_preload<Element>(make, 0.0, kDeflection, 10, ns, 1e-12, "deflection").f2;
}

struct RunRow {
  int n = 0;
  double wall = 0, cpu = 0, it_per_step = 0, ns_elem_it = 0, tip_end = 0, tip_max_last2 = 0;
  long steps = 0, iterations = 0;
  bool completed = false;
};

double fit_exponent(const std::vector<double>& ns, const std::vector<double>& ts) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < ns.size(); ++i) {
    mx += std::log(ns[i]);
    my += std::log(ts[i]);
  }
  mx /= double(ns.size());
  my /= double(ns.size());
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < ns.size(); ++i) {
    sxy += (std::log(ns[i]) - mx) * (std::log(ts[i]) - my);
    sxx += (std::log(ns[i]) - mx) * (std::log(ns[i]) - mx);
  }
  return sxx > 0 ? sxy / sxx : NAN;
}

}  // namespace

int main(int argc, char** argv) {
  slidebeam_bench::print_machine_context("sliding");
  const std::string mode = arg_string(argc, argv, "--mode", "all");
  const std::vector<long> ns = arg_list(argc, argv, "--n", {4, 8, 16, 32, 64, 128});
  const double t_end = arg_double(argc, argv, "--t-end", 10.0);
  const double dt = arg_double(argc, argv, "--dt", 1e-3);
  const int reps = static_cast<int>(arg_long(argc, argv, "--reps", 3));
  const double kernel_seconds = arg_double(argc, argv, "--kernel-seconds", 0.5);
  const std::string tip_prefix = arg_string(argc, argv, "--tip", "");
  bool ok = true;

  if (mode == "all" || mode == "kernel") kernel_benchmark(kernel_seconds, reps);
  if (mode != "all" && mode != "run") return ok ? 0 : 1;

  const Element e(spaghetti_section(), StrainMeasure::GreenLagrange);
  std::vector<RunRow> summary;
  for (long nl : ns) {
    const int n = static_cast<int>(nl);
    SlidingRunSettings rs;
    rs.time.dt = dt;
    rs.time.t_end = t_end;
    rs.time.beta = 0.25;
    rs.time.gamma = 0.5;
    rs.time.record_every = 1;
    rs.initial.static_preload = true;
    rs.initial.preload.f2 = preload_for_deflection(e, n, rs.time.newton);
    std::vector<double> walls, cpus;
    RunRow last;
    for (int r = 0; r < reps; ++r) {
      SlidingBeamSystem<Element> sys(e, AxialMotion::quadratic(kL0, kV), options(n));
      std::vector<std::array<double, 3>> tip;
      tip.reserve(static_cast<std::size_t>((t_end / dt) * 1.01) + 8);
      const double w0 = wall_seconds(), c0 = cpu_seconds();
      const SlidingRunOutcome out = run_sliding(sys, rs, [&](const DynamicState& s, const SlidingOutputs& o) {
        tip.push_back({s.t, o.tip_deflection, static_cast<double>(s.iterations)});
      });
      const double w1 = wall_seconds(), c1 = cpu_seconds();
      RunRow row;
      row.n = n;
      row.wall = w1 - w0;
      row.cpu = c1 - c0;
      row.steps = out.result.steps;
      row.iterations = out.result.total_iterations;
      row.completed = out.result.completed;
      row.it_per_step = double(row.iterations) / double(std::max(1L, row.steps));
      row.ns_elem_it = 1e9 * row.cpu / (double(n) * double(std::max(1L, row.iterations)));
      row.tip_end = tip.back()[1];
      for (const auto& t : tip)
        if (t[0] >= t_end - 2.0 - 1e-9) row.tip_max_last2 = std::max(row.tip_max_last2, std::abs(t[1]));
      if (!row.completed) {
        ok = false;
        std::cerr << "n = " << n << ": run did not complete: " << out.result.message << "\n";
      }
      walls.push_back(row.wall);
      cpus.push_back(row.cpu);
      std::printf(
          "{\"benchmark\":\"sliding_run\",\"n\":%d,\"rep\":%d,\"dt\":%g,\"t_end\":%g,\"preload_f2\":%.10g,"
          "\"preload_tip\":%.10g,\"completed\":%s,\"steps\":%ld,\"wall_s\":%.6f,\"cpu_s\":%.6f,\"time_per_step_us\":%.3f,"
          "\"iterations\":%ld,\"iterations_per_step\":%.4f,\"ns_per_element_iteration_cpu\":%.1f,\"tip_deflection_end\":%.10g,"
          "\"max_abs_tip_last_2s\":%.10g}\n",
          n, r, dt, t_end, rs.initial.preload.f2, out.preload_tip_deflection, row.completed ? "true" : "false", row.steps,
          row.wall, row.cpu, 1e6 * row.cpu / double(std::max(1L, row.steps)), row.iterations, row.it_per_step,
          row.ns_elem_it, row.tip_end, row.tip_max_last2);
      std::fflush(stdout);
      if (!tip_prefix.empty() && r == reps - 1) {
        std::ofstream f(tip_prefix + "_" + std::to_string(n) + ".csv");
        f.precision(17);
        f << "t,tip_deflection,iterations\n";
        for (const auto& t : tip) f << t[0] << ',' << t[1] << ',' << t[2] << '\n';
      }
      last = row;
    }
    last.wall = median(walls);
    last.cpu = median(cpus);
    last.ns_elem_it = 1e9 * last.cpu / (double(n) * double(std::max(1L, last.iterations)));
    summary.push_back(last);
    std::printf(
        "{\"benchmark\":\"sliding_run_summary\",\"n\":%d,\"reps\":%d,\"wall_s_median\":%.6f,\"cpu_s_median\":%.6f,"
        "\"time_per_step_us\":%.3f,\"iterations_per_step\":%.4f,\"ns_per_element_iteration_cpu\":%.1f,"
        "\"tip_deflection_end\":%.10g,\"max_abs_tip_last_2s\":%.10g,\"completed\":%s}\n",
        n, reps, last.wall, last.cpu, 1e6 * last.cpu / double(std::max(1L, last.steps)), last.it_per_step, last.ns_elem_it,
        last.tip_end, last.tip_max_last2, last.completed ? "true" : "false");
    std::fflush(stdout);
  }
  if (summary.size() >= 2) {
    std::vector<double> xn, tc, ti;
    for (const auto& s : summary) {
      xn.push_back(s.n);
      tc.push_back(s.cpu);
      ti.push_back(s.cpu / s.it_per_step);
    }
    std::printf("{\"benchmark\":\"sliding_fit\",\"n_range\":[%d,%d],\"exponent_cpu\":%.4f,\"exponent_cpu_per_iteration\":%.4f}\n",
                summary.front().n, summary.back().n, fit_exponent(xn, tc), fit_exponent(xn, ti));
    const RunRow& ref = summary.back();
    for (const auto& s : summary)
      std::printf("{\"benchmark\":\"sliding_convergence\",\"n\":%d,\"max_abs_tip_last_2s\":%.10g,\"tip_deflection_end\":%.10g,"
                  "\"reference_n\":%d,\"rel_diff_max_abs_tip\":%.3e,\"rel_diff_tip_end\":%.3e}\n",
                  s.n, s.tip_max_last2, s.tip_end, ref.n, (s.tip_max_last2 - ref.tip_max_last2) / ref.tip_max_last2,
                  (s.tip_end - ref.tip_end) / std::abs(ref.tip_max_last2));
  }
  return ok ? 0 : 1;
}
