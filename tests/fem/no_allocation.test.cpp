// No heap allocation inside a Newton iteration after the first (issue #8).
//
// Instrument: this file replaces the global operator new/delete AND interposes the C heap
// (malloc, calloc, realloc, aligned allocations, free) of the test executable, because Eigen
// allocates through std::malloc, not through operator new. Every replacement forwards to
// glibc (__libc_malloc & co.) and counts only while the calling thread's `g_counting` flag
// is on, so the other tests of the same executable are not disturbed. Sanitizer builds have
// their own allocator interposition: there the instrument is compiled out and the
// measuring test cases only say so.
//
// Window: a decorator ResidualSystem sees the call sequence of newton_solve
//   start R+J | (factorize, solve, x += dx, R (+J for the next iteration), checks) x k
// (one call per iteration: R and J are evaluated in one pass) and counts from the end of
// the first iteration's residual on. A solve starts at the first call after commit_state
// or at a new time / load factor; the stretch between the end of a solve's last iteration
// and the start of the next solve (step bookkeeping, state copies, the observer: outside
// Newton) is discarded. Counted per solve: every iteration's factorization, solve and
// update, its residual and Jacobian, its checks.
#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/linalg/linear_solver.hpp"
#include "slidebeam/solvers/static_analysis.hpp"
#include "slidebeam/solvers/time_integration.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SLIDEBEAM_ALLOC_COUNTING 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define SLIDEBEAM_ALLOC_COUNTING 0
#endif
#endif
#if !defined(SLIDEBEAM_ALLOC_COUNTING) && defined(__GLIBC__)
#define SLIDEBEAM_ALLOC_COUNTING 1
#endif
#ifndef SLIDEBEAM_ALLOC_COUNTING
#define SLIDEBEAM_ALLOC_COUNTING 0
#endif

namespace {
thread_local bool g_counting = false;
thread_local long g_allocations = 0;
inline void note_allocation() noexcept {
  if (g_counting) ++g_allocations;
}
}  // namespace

#if SLIDEBEAM_ALLOC_COUNTING
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
  note_allocation();
  return __libc_malloc(n);
}
void* calloc(std::size_t m, std::size_t n) {
  note_allocation();
  return __libc_calloc(m, n);
}
void* realloc(void* p, std::size_t n) {
  note_allocation();
  return __libc_realloc(p, n);
}
void* memalign(std::size_t a, std::size_t n) {
  note_allocation();
  return __libc_memalign(a, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  note_allocation();
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
  note_allocation();
  void* p = __libc_memalign(a, n);
  if (!p && n) return 12;  // ENOMEM
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
}  // extern "C"

// operator new/delete: through the (counting) C heap above, counted once per allocation.
void* operator new(std::size_t n) {
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return ::operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return std::malloc(n ? n : 1); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return std::malloc(n ? n : 1); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
#endif

using namespace slidebeam;

namespace {

/// Forwards to a system and accounts the allocations inside Newton iterations.
class CountingSystem : public ResidualSystem {
 public:
  explicit CountingSystem(ResidualSystem& inner) : inner_(inner) {}
  int size() const override { return inner_.size(); }
  bool symmetric() const override { return inner_.symmetric(); }
  bool symmetric_dynamic() const override { return inner_.symmetric_dynamic(); }
  Matrix make_jacobian() const override { return inner_.make_jacobian(); }

  void evaluate(double t, const Vector& u, const Vector& v, const Vector& a, bool dynamic, const JacobianCoefficients& c,
                Vector* R, Matrix* J) override {
    counted(t, R, [&] { inner_.evaluate(t, u, v, a, dynamic, c, R, J); });
  }
  // Band assembly (TimeIntegrator's default on the band LDL^T path) is counted the same way.
  bool prepare_band_assembly(int b) override { return inner_.prepare_band_assembly(b); }
  void evaluate_band(double t, const Vector& u, const Vector& v, const Vector& a, bool dynamic, const JacobianCoefficients& c,
                     Vector* R, double* band) override {
    ++band_evaluations_;
    counted(t, R, [&] { inner_.evaluate_band(t, u, v, a, dynamic, c, R, band); });
  }
  long band_evaluations() const noexcept { return band_evaluations_; }

  template <class Call>
  void counted(double t, Vector* R, Call&& call) {
    auto evaluate_inner = [&] { call(); };
    if (!R) {  // not newton_solve (it always asks for R)
      evaluate_inner();
      return;
    }
    const bool start_of_solve = fresh_ || t != last_t_;
    fresh_ = false;
    last_t_ = t;
    if (start_of_solve) {
      discard_tail();
      ++solves_;
      iteration_ = 0;
      evaluate_inner();
      return;
    }
    ++iteration_;  // this residual closes iteration `iteration_`
    const bool counted = g_counting;
    commit();      // its factorization, solve and update (and the previous checks)
    evaluate_inner();
    commit();
    if (counted) ++counted_iterations_;
    if (!g_counting) {  // from the end of the first iteration on
      g_counting = true;
      mark_ = g_allocations;
    }
  }
  void commit_state(double t, const Vector& u, const Vector& v, const Vector& a) override {
    discard_tail();
    fresh_ = true;
    inner_.commit_state(t, u, v, a);
  }

  /// Ends the measurement (call when the analysis has returned).
  void stop() {
    discard_tail();
    g_counting = false;
  }
  long allocations() const noexcept { return in_newton_; }
  long counted_iterations() const noexcept { return counted_iterations_; }
  long solves() const noexcept { return solves_; }

 private:
  void commit() {
    if (g_counting) {
      in_newton_ += g_allocations - mark_;
      mark_ = g_allocations;
    }
  }
  void discard_tail() { mark_ = g_allocations; }

  ResidualSystem& inner_;
  bool fresh_ = true;
  double last_t_ = 0.0;
  long solves_ = 0, iteration_ = 0, counted_iterations_ = 0;
  long mark_ = 0, in_newton_ = 0;
  long band_evaluations_ = 0;
};

Model2D cantilever(int n, BeamMassModel mass, bool dynamic_load) {
  Model2D m;
  BeamSection2D s;
  s.E = 1.0;
  s.I = 1.0;
  s.A = 1e4;
  s.rho = 1e-4;  // rho A = 1
  const auto ids = m.add_straight_beam({0, 0}, {1, 0}, n, s, StrainMeasure::GreenLagrange);
  m.clamp(ids.front());
  if (dynamic_load)
    m.add_load(ids.back(), U2, 3.0, [](double t) { return t > 0 ? 1.0 : 0.0; });
  else
    m.add_load(ids.back(), U2, 3.0);  // k = P L^2 / EI = 3, proportional to the load factor
  m.set_mass_model(mass);
  return m;
}

struct Counted {
  long allocations = 0, iterations = 0, solves = 0;
  bool completed = false;
  long band_evaluations = 0;  ///< Jacobians assembled straight into the band storage
};

Counted count_static(int n) {
  BeamSystem2D inner(cantilever(n, BeamMassModel::Lumped, false));
  CountingSystem sys(inner);
  StaticSettings s;
  s.increments = 5;
  const StaticResult r = solve_static(sys, s);
  sys.stop();
  return {sys.allocations(), sys.counted_iterations(), sys.solves(), r.completed};
}

Counted count_newmark(int n, BeamMassModel mass, int steps) {
  BeamSystem2D inner(cantilever(n, mass, true));
  CountingSystem sys(inner);
  TimeIntegrationSettings s;
  s.dt = 0.005;
  s.t_end = steps * s.dt;
  s.record_every = steps;
  TimeIntegrator ti(sys, s);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(inner.size());
  const DynamicResult r = ti.run(z, z);
  sys.stop();
  return {sys.allocations(), sys.counted_iterations(), sys.solves(), r.completed, sys.band_evaluations()};
}

}  // namespace

TEST_CASE("no allocation: the counting instrument sees operator new and Eigen's malloc", "[core][allocation]") {
  if (!SLIDEBEAM_ALLOC_COUNTING) {
    WARN("allocation counting is compiled out (sanitizer or non-glibc build)");
    return;
  }
  g_allocations = 0;
  g_counting = true;
  {
    std::vector<int> v(100);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(1000);
    (void)v;
    (void)x;
  }
  g_counting = false;
  CHECK(g_allocations == 2);
  { std::vector<int> w(100); }  // not counted: the flag is off
  CHECK(g_allocations == 2);
}

TEST_CASE("no allocation: assembling R and K, C, M of a beam system does not allocate", "[core][allocation]") {
  if (!SLIDEBEAM_ALLOC_COUNTING) return;
  for (auto mass : {BeamMassModel::Lumped, BeamMassModel::Conventional, BeamMassModel::Corotational}) {
    BeamSystem2D sys(cantilever(50, mass, true));
    const int n = sys.size();
    Eigen::VectorXd u = Eigen::VectorXd::Constant(n, 0.01), v = Eigen::VectorXd::Constant(n, 0.1),
                    a = Eigen::VectorXd::Constant(n, -0.2), R(n);
    auto J = sys.make_jacobian();
    // The first residual evaluation sizes BeamSystem2D::full_F_ (beam_system.hpp:175, a member
    // left empty by the constructor): one allocation per system lifetime, before any iteration.
    sys.evaluate(0.5, u, v, a, true, {1.0, 400.0, 160000.0}, &R, &J);
    g_allocations = 0;
    g_counting = true;
    sys.evaluate(0.5, u, v, a, true, {1.0, 400.0, 160000.0}, &R, &J);
    sys.evaluate(0.5, u, v, a, true, {1.0, 400.0, 160000.0}, nullptr, &J);
    sys.evaluate(0.5, u, v, a, true, {1.0, 400.0, 160000.0}, &R, nullptr);
    sys.evaluate(0.5, u, v, a, false, {1.0, 0.0, 0.0}, &R, &J);
    g_counting = false;
    INFO("mass model " << int(mass));
    CHECK(g_allocations == 0);
  }
}

// The whole Newton iteration: assembly + LinearSolver::factorize + solve + update + residual.
// Symmetric tangents (LDL^T): LinearSolver keeps the AMD-permuted pattern and factorizes it
// in place (include/slidebeam/linalg/linear_solver.hpp), so nothing allocates.
TEST_CASE("no allocation: Newton iterations after the first, static solve and Newmark steps (LDL^T)", "[core][allocation]") {
  if (!SLIDEBEAM_ALLOC_COUNTING) {
    WARN("allocation counting is compiled out (sanitizer or non-glibc build)");
    return;
  }
  const Counted st = count_static(40);
  REQUIRE(st.completed);
  REQUIRE(st.iterations > 5);  // the window saw real iterations
  INFO("static (LDL^T): " << st.allocations << " allocations in " << st.iterations << " Newton iterations after the first ("
                          << st.solves << " increments)");
  CHECK(st.allocations == 0);
  const Counted lumped = count_newmark(40, BeamMassModel::Lumped, 20);
  REQUIRE(lumped.completed);
  REQUIRE(lumped.iterations > 20);
  INFO("Newmark, lumped mass (LDL^T): " << lumped.allocations << " allocations in " << lumped.iterations << " iterations");
  CHECK(lumped.allocations == 0);
  CHECK(lumped.band_evaluations > 20);  // the measured iterations assembled into the band storage
}

// Unsymmetric tangents (the co-rotational and conventional mass models): the chain's
// natural numbering is banded, so LinearSolver takes its band LU (fixed storage, no
// symbolic phase). Eigen's SparseLU, still used for non-banded patterns, allocates about
// 16 times per factorization (it copies the permuted matrix and sizes its workspace).
TEST_CASE("no allocation: Newton iterations after the first, Newmark steps (LU)", "[core][allocation]") {
  if (!SLIDEBEAM_ALLOC_COUNTING) {
    WARN("allocation counting is compiled out (sanitizer or non-glibc build)");
    return;
  }
  const Counted corot = count_newmark(40, BeamMassModel::Corotational, 20);
  REQUIRE(corot.completed);
  REQUIRE(corot.iterations > 20);
  INFO("Newmark, co-rotational mass (band LU): " << corot.allocations << " allocations in " << corot.iterations << " iterations");
  CHECK(corot.allocations == 0);
}
