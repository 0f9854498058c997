#pragma once
// Variable-order, variable-step BDF integration of any residual-form system with
// SUNDIALS IDA (docs/ida.md). The second-order system
// R(t, u, v, a) = 0 is written in first-order implicit form with y = [u; v]:
//
//   F(t, y, y') = [ u' - v             ]  = 0,
//                 [ R(t, u, v, v')     ]
//
// and IDA's Newton matrix dF/dy + cj dF/dy' is
//
//   [ cj I        -I       ]
//   [ K      C + cj M      ]
//
// with K = dR/du, C = dR/dv, M = dR/da from ResidualSystem::evaluate (coefficients
// (1, 0, 0) give K, (0, 1, cj) give C + cj M, both on the system's fixed pattern).
// The matrix goes to SUNDIALS as a CSC sparse matrix (KLU), a band matrix (the unknowns
// are then interleaved, y = [u_0, v_0, u_1, v_1, ...], so that the bandwidths are about
// twice those of the system's pattern instead of its size) or a dense matrix (tiny
// systems).
//
// This is the only slidebeam header that includes SUNDIALS headers; it needs the
// slidebeam::ida CMake target (SUNDIALS 6.x or 7.x, with KLU for the sparse solver).
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_types.h>
#include <sundials/sundials_version.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>
#if defined(SLIDEBEAM_IDA_HAVE_KLU) && SLIDEBEAM_IDA_HAVE_KLU
#include <sunlinsol/sunlinsol_klu.h>
#define SLIDEBEAM_IDA_KLU_AVAILABLE 1
#else
#define SLIDEBEAM_IDA_KLU_AVAILABLE 0
#endif

#if !defined(SUNDIALS_VERSION_MAJOR) || SUNDIALS_VERSION_MAJOR < 6
#error "slidebeam/solvers/ida.hpp needs SUNDIALS 6.0 or newer (SUNContext API)"
#endif
#if SUNDIALS_VERSION_MAJOR >= 7
#include <sundials/sundials_errors.h>
#endif

#include "slidebeam/base/cancellation.hpp"
#include "slidebeam/base/error.hpp"
#include "slidebeam/linalg/linear_solver.hpp"
#include "slidebeam/fem/residual_system.hpp"
#include "slidebeam/solvers/time_integration.hpp"  // DynamicState, DynamicResult

namespace slidebeam {

namespace detail {
/// IDA's name of a return flag. IDAGetReturnFlagName mallocs the string it returns and
/// leaves freeing it to the caller (LeakSanitizer found 24 bytes lost per failed run).
inline std::string ida_flag_name(int flag) {
  char* name = IDAGetReturnFlagName(flag);
  std::string out = name ? name : "";
  std::free(name);
  return out;
}
}  // namespace detail

/// Linear solver for IDA's Newton systems.
enum class IdaLinearSolver {
  Automatic,  ///< Dense for 2n <= 16 unknowns, else KLU when compiled in, else Band
  SparseKLU,  ///< SUNDIALS KLU on a CSC matrix (needs SUNDIALS built with KLU)
  Band,       ///< SUNDIALS band LU, bandwidths computed from the pattern (interleaved unknowns)
  Dense,      ///< SUNDIALS dense LU (tiny systems; O(n^2) memory, O(n^3) work)
};

inline const char* to_string(IdaLinearSolver s) {
  switch (s) {
    case IdaLinearSolver::Automatic: return "automatic";
    case IdaLinearSolver::SparseKLU: return "klu";
    case IdaLinearSolver::Band: return "band";
    case IdaLinearSolver::Dense: return "dense";
  }
  return "?";
}

/// True when the sparse KLU solver was compiled in (SUNDIALS::sunlinsolklu found).
constexpr bool ida_has_klu() { return SLIDEBEAM_IDA_KLU_AVAILABLE != 0; }

struct IdaSettings {
  double rtol = 1e-6;        ///< relative tolerance (IDA's local error test)
  double atol = 1e-9;        ///< absolute tolerance, the same for every u and v component
  int max_order = 5;         ///< maximum BDF order 1..5 (1 and 2 are A-stable and damp more, docs/ida.md)
  double dt_out = 0.0;       ///< output interval: states are recorded at t_start + k dt_out and t_end
  double t_start = 0.0;
  double t_end = 0.0;
  long max_steps = 1000000;  ///< total internal IDA steps allowed over the whole run
  double initial_step = 0.0; ///< first step size; 0 lets IDA estimate it
  double max_step = 0.0;     ///< largest internal step; 0 means unlimited
  IdaLinearSolver linear_solver = IdaLinearSolver::Automatic;
  /// Times where the residual's explicit time dependence jumps or kinks (load histories:
  /// LoadHistory::breakpoints). IDA stops at each one inside (t_start, t_end), evaluates the
  /// residual there with the left limit of the time (t just below it), and restarts at it
  /// from the same u, v with the acceleration of the new load (M a = -R(t, u, v, 0)), at
  /// order 1 and a fresh first step. Stepping over a jump instead fails IDA's error test
  /// (the acceleration jumps, so no step across it passes unless h < atol m / |dF|).
  /// Unsorted and duplicates are fine; outside the span they are ignored.
  std::vector<double> breakpoints;
};

/// Counters of the last run (from IDA's optional outputs).
struct IdaStatistics {
  long steps = 0;
  long residual_evaluations = 0;
  long jacobian_evaluations = 0;
  long nonlinear_iterations = 0;
  long nonlinear_convergence_failures = 0;
  long error_test_failures = 0;
  int last_order = 0;
  double last_step = 0.0;
  IdaLinearSolver linear_solver = IdaLinearSolver::Automatic;  ///< the solver actually used
  long band_upper = 0, band_lower = 0;                         ///< bandwidths (Band only)
  long restarts = 0;                                           ///< restarts at breakpoints (IdaSettings::breakpoints)
};

inline void validate(const IdaSettings& s) {
  require_relative_tolerance("analysis.rtol", s.rtol);
  require_positive("analysis.atol", s.atol);
  if (s.max_order < 1 || s.max_order > 5)
    throw InputError("analysis.max_order", "must be in 1..5 (BDF order), got " + std::to_string(s.max_order));
  require_positive("analysis.dt_out", s.dt_out);
  require_finite("analysis.t_start", s.t_start);
  require_finite("analysis.t_end", s.t_end);
  if (!(s.t_end > s.t_start))
    throw InputError("analysis.t_end", "must be greater than the start time " + detail::format_value(s.t_start) + ", got " +
                                           detail::format_value(s.t_end));
  if ((s.t_end - s.t_start) / s.dt_out > 1e8)
    throw InputError("analysis.dt_out", "more than 1e8 output times to reach t_end: increase dt_out");
  if (s.max_steps < 1) throw InputError("analysis.max_steps", "must be >= 1, got " + std::to_string(s.max_steps));
  require_non_negative("analysis.initial_step", s.initial_step);
  require_non_negative("analysis.max_step", s.max_step);
  for (double b : s.breakpoints) require_finite("analysis.breakpoints", b);
  if (s.linear_solver == IdaLinearSolver::SparseKLU && !ida_has_klu())
    throw InputError("analysis.linear_solver",
                     "'klu' is not available: SUNDIALS was found without SUNDIALS::sunlinsolklu; use 'band' or 'dense'");
}

class IdaIntegrator {
 public:
  using Vector = Eigen::VectorXd;
  using Observer = std::function<void(const DynamicState&)>;

  IdaIntegrator(ResidualSystem& system, const IdaSettings& settings) : sys_(system), s_(settings) {
    validate(s_);
    n_ = sys_.size();
    if (n_ < 1) throw InputError("model", "the system has no free equations");
    Kmat_ = sys_.make_jacobian();
    Kmat_.makeCompressed();
    CMmat_ = Kmat_;
    if (Kmat_.rows() != n_ || Kmat_.cols() != n_)
      throw AnalysisError("the system's Jacobian pattern is " + std::to_string(Kmat_.rows()) + " x " +
                          std::to_string(Kmat_.cols()) + ", expected " + std::to_string(n_) + " x " + std::to_string(n_));
    solver_ = s_.linear_solver;
    if (solver_ == IdaLinearSolver::Automatic)
      solver_ = 2 * n_ <= 16 ? IdaLinearSolver::Dense : (ida_has_klu() ? IdaLinearSolver::SparseKLU : IdaLinearSolver::Band);
    // Layout of y (and of F's rows): block [u; v] for KLU and dense, interleaved for band.
    if (solver_ == IdaLinearSolver::Band) {
      off_u_ = 0;
      off_v_ = 1;
      stride_ = 2;
    } else {
      off_u_ = 0;
      off_v_ = n_;
      stride_ = 1;
    }
    compute_bandwidths();
    build_sparse_structure();
    u_.setZero(n_);
    v_.setZero(n_);
    a_.setZero(n_);
    R_.setZero(n_);
  }

  const IdaSettings& settings() const { return s_; }
  const IdaStatistics& statistics() const { return stats_; }
  /// The linear solver used (Automatic resolved).
  IdaLinearSolver linear_solver() const { return solver_; }

  /// Consistent initial acceleration: M a0 = -R(t0, u0, v0, 0) (as TimeIntegrator does).
  Vector initial_acceleration(const Vector& u0, const Vector& v0) { return consistent_acceleration(s_.t_start, u0, v0); }

  /// The acceleration consistent with (t, u, v): M a = -R(t, u, v, 0) (R is linear in a).
  /// Used at t_start and at every restart at a breakpoint.
  Vector consistent_acceleration(double t, const Vector& u0, const Vector& v0) {
    const Vector zero = Vector::Zero(n_);
    Vector R(n_);
    ResidualSystem::Matrix M = Kmat_;
    sys_.evaluate(t, u0, v0, zero, true, JacobianCoefficients{0.0, 0.0, 1.0}, &R, &M);
    LinearSolver mass_solver(sys_.symmetric_dynamic() ? LinearSolverKind::SymmetricLDLT : LinearSolverKind::GeneralLU);
    if (!mass_solver.factorize(M))
      throw AnalysisError("the mass matrix is singular: every free DOF needs mass (rotational inertia or a point mass)");
    Vector a0;
    mass_solver.solve(-R, a0);
    if (!a0.allFinite()) throw AnalysisError("the initial acceleration is NaN or Inf (check the initial state and loads)");
    return a0;
  }

  /// The Newton matrix dF/dy + cj dF/dy' exactly as handed to SUNDIALS by the Jacobian
  /// callback for the chosen linear solver, read back from the SUNDIALS matrix and returned
  /// dense in the block layout y = [u; v] (rows [F1; F2]). For checking and debugging.
  Eigen::MatrixXd newton_matrix(double t, double cj, const Vector& u, const Vector& v, const Vector& a) {
    Sundials sd;
#if SUNDIALS_VERSION_MAJOR >= 7
    if (SUNContext_Create(SUN_COMM_NULL, &sd.ctx) != 0) throw AnalysisError("SUNContext_Create failed");
#else
    if (SUNContext_Create(nullptr, &sd.ctx) != 0) throw AnalysisError("SUNContext_Create failed");
#endif
    const sunindextype N = 2 * n_;
    sd.y = N_VNew_Serial(N, sd.ctx);
    sd.yp = N_VNew_Serial(N, sd.ctx);
    part(sd.y, off_u_) = u;
    part(sd.y, off_v_) = v;
    part(sd.yp, off_u_) = v;
    part(sd.yp, off_v_) = a;
    if (solver_ == IdaLinearSolver::SparseKLU)
      sd.A = SUNSparseMatrix(N, N, static_cast<sunindextype>(sp_rowind_.size()), CSC_MAT, sd.ctx);
    else if (solver_ == IdaLinearSolver::Band)
      sd.A = SUNBandMatrix(N, static_cast<sunindextype>(band_upper_), static_cast<sunindextype>(band_lower_), sd.ctx);
    else
      sd.A = SUNDenseMatrix(N, N, sd.ctx);
    SUNMatZero(sd.A);
    if (jacobian(t, cj, sd.y, sd.yp, sd.A) != 0) throw AnalysisError("the Jacobian callback failed: " + callback_error_);
    std::vector<Eigen::Index> block(static_cast<std::size_t>(N));  // position -> block index
    for (Eigen::Index k = 0; k < n_; ++k) {
      block[static_cast<std::size_t>(pos_u(k))] = k;
      block[static_cast<std::size_t>(pos_v(k))] = n_ + k;
    }
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(N, N);
    for (sunindextype c = 0; c < N; ++c) {
      if (solver_ == IdaLinearSolver::SparseKLU) {
        const sunindextype* ptr = SUNSparseMatrix_IndexPointers(sd.A);
        const sunindextype* ind = SUNSparseMatrix_IndexValues(sd.A);
        for (sunindextype q = ptr[c]; q < ptr[c + 1]; ++q)
          D(block[static_cast<std::size_t>(ind[q])], block[static_cast<std::size_t>(c)]) += SUNSparseMatrix_Data(sd.A)[q];
      } else {
        for (sunindextype r = 0; r < N; ++r) {
          if (solver_ == IdaLinearSolver::Band && (r - c > band_lower_ || c - r > band_upper_)) continue;
          D(block[static_cast<std::size_t>(r)], block[static_cast<std::size_t>(c)]) =
              solver_ == IdaLinearSolver::Band ? SM_ELEMENT_B(sd.A, r, c) : SM_ELEMENT_D(sd.A, r, c);
        }
      }
    }
    return D;
  }

  /// Integrates from (u0, v0) at t_start to t_end; records the initial state and every
  /// output time t_start + k dt_out (and t_end). IDA lands exactly on each output time
  /// (stop time), where commit_state is called, and on each breakpoint, where it restarts.
  /// A failure or a cancellation stops the run with a message; the states computed so far
  /// are kept, plus IDA's last successful internal step when it lies past the last output.
  /// Cancellation (request_cancel) is polled in every residual and Jacobian evaluation, so
  /// a run stops within one residual evaluation of the request, inside an output interval.
  DynamicResult run(const Vector& u0, const Vector& v0, const Observer& observer = {}) {
    if (u0.size() != n_ || v0.size() != n_)
      throw InputError("initial_conditions", "u0 and v0 must have " + std::to_string(n_) + " entries, got " +
                                                 std::to_string(u0.size()) + " and " + std::to_string(v0.size()));
    DynamicResult res;
    stats_ = IdaStatistics{};
    stats_.linear_solver = solver_;
    stats_.band_upper = solver_ == IdaLinearSolver::Band ? band_upper_ : 0;
    stats_.band_lower = solver_ == IdaLinearSolver::Band ? band_lower_ : 0;
    done_ = Counters{};
    callback_error_.clear();
    nonfinite_time_ = std::numeric_limits<double>::quiet_NaN();
    nonfinite_count_ = 0;
    ida_message_.clear();
    cancelled_ = false;
    left_limit_ = std::numeric_limits<double>::infinity();

    DynamicState cur;
    cur.t = s_.t_start;
    cur.step = 0;
    cur.u = u0;
    cur.v = v0;
    cur.a = initial_acceleration(u0, v0);
    record(res, cur, observer);

    Sundials sd;
    setup(sd, cur);

    const double T = s_.t_end;
    const long nominal = std::max(1L, static_cast<long>(std::ceil((T - s_.t_start) / s_.dt_out - 1e-9)));
    // Breakpoints closer than `snap` to an output time are taken as that output time (a
    // stop time a few ulps after another would be rejected by IDA as too close).
    const double snap = 1e-9 * s_.dt_out;
    const std::vector<double> bps = sorted_breakpoints(snap);
    std::size_t ib = 0;
    long nni_last = 0;  // Newton iterations up to the last output
    for (long k = 1; k <= nominal; ++k) {
      if (cancel_requested()) {
        interrupted(res, cur.t, cur.t);
        finish(sd, res);
        return res;
      }
      const double tout = k == nominal ? T : s_.t_start + static_cast<double>(k) * s_.dt_out;
      for (;;) {  // the segments of (cur.t, tout] between breakpoints
        double tstop = tout;
        bool at_breakpoint = false;
        if (ib < bps.size() && bps[ib] <= tout + snap) {
          at_breakpoint = true;
          if (bps[ib] < tout - snap) tstop = bps[ib];
          ++ib;
        }
        const long remaining = s_.max_steps - (done_.steps + ida_steps(sd));
        if (remaining < 1) {
          fail(res, sd, cur, "the step limit analysis.max_steps = " + std::to_string(s_.max_steps) + " was reached", "");
          finish(sd, res);
          return res;
        }
        IDASetMaxNumSteps(sd.mem, remaining);
        IDASetStopTime(sd.mem, tstop);
        left_limit_ = at_breakpoint ? tstop : std::numeric_limits<double>::infinity();
        nonfinite_count_ = 0;
        sunrealtype tret = cur.t;
        const int flag = IDASolve(sd.mem, tstop, &tret, sd.y, sd.yp, IDA_NORMAL);
        left_limit_ = std::numeric_limits<double>::infinity();
        stats_.steps = done_.steps + ida_steps(sd);
        if (flag < 0) {
          if (cancelled_)
            interrupted(res, tret, cur.t);
          else
            fail(res, sd, cur, describe_failure(flag), detail::ida_flag_name(flag));
          // Keep IDA's last successful internal step when it lies beyond the last output.
          if (tret > cur.t && tret <= T) {
            DynamicState last;
            last.t = tret;
            last.step = cur.step;
            extract(sd, last);
            if (last.u.allFinite() && last.v.allFinite() && last.a.allFinite()) record(res, last, observer);
          }
          finish(sd, res);
          return res;
        }
        if (at_breakpoint && !restart(res, sd, cur, tstop)) {
          finish(sd, res);
          return res;
        }
        if (tstop == tout) break;
      }
      cur.t = tout;  // IDA stops exactly at tout (stop time)
      cur.step = static_cast<int>(k);
      extract(sd, cur);
      const long nni = done_.nonlinear_iterations + ida_nonlinear_iterations(sd);
      cur.iterations = static_cast<int>(nni - nni_last);
      nni_last = nni;
      stats_.nonlinear_iterations = nni;
      sys_.commit_state(cur.t, cur.u, cur.v, cur.a);
      record(res, cur, observer);
    }
    res.completed = true;
    finish(sd, res);
    return res;
  }

 private:
  // RAII owner of the SUNDIALS objects of one run.
  struct Sundials {
    SUNContext ctx = nullptr;
    N_Vector y = nullptr, yp = nullptr;
    SUNMatrix A = nullptr;
    SUNLinearSolver LS = nullptr;
    void* mem = nullptr;
    Sundials() = default;
    Sundials(const Sundials&) = delete;
    Sundials& operator=(const Sundials&) = delete;
    ~Sundials() {
      if (mem) IDAFree(&mem);
      if (LS) SUNLinSolFree(LS);
      if (A) SUNMatDestroy(A);
      if (yp) N_VDestroy(yp);
      if (y) N_VDestroy(y);
      if (ctx) SUNContext_Free(&ctx);
    }
  };

  // ---- layout helpers: position of u_k / v_k in y and of the equation rows in F.
  sunindextype pos_u(Eigen::Index k) const { return static_cast<sunindextype>(off_u_ + stride_ * k); }
  sunindextype pos_v(Eigen::Index k) const { return static_cast<sunindextype>(off_v_ + stride_ * k); }
  using StridedMap = Eigen::Map<Vector, 0, Eigen::InnerStride<>>;
  StridedMap part(N_Vector x, Eigen::Index off) const {
    return StridedMap(N_VGetArrayPointer(x) + off, n_, Eigen::InnerStride<>(stride_));
  }

  void compute_bandwidths() {
    // Entries of the 2n x 2n matrix: (F1_j, u_j), (F1_j, v_j), (F2_i, u_j) and (F2_i, v_j)
    // for (i, j) in the pattern; F1_j shares the position of u_j, F2_i that of v_i.
    long mu = 0, ml = 0;
    auto note = [&](sunindextype r, sunindextype c) {
      mu = std::max<long>(mu, static_cast<long>(c - r));
      ml = std::max<long>(ml, static_cast<long>(r - c));
    };
    for (Eigen::Index j = 0; j < n_; ++j) {
      note(pos_u(j), pos_u(j));
      note(pos_u(j), pos_v(j));
      for (ResidualSystem::Matrix::InnerIterator it(Kmat_, j); it; ++it) {
        note(pos_v(it.row()), pos_u(j));
        note(pos_v(it.row()), pos_v(j));
      }
    }
    band_upper_ = mu;
    band_lower_ = ml;
  }

  void build_sparse_structure() {
    // CSC of [[cj I, -I], [K, C + cj M]] in the block layout: in column j (u_j) first the
    // top-block entry (row j), then K's column j shifted down by n; the same for v_j.
    const int nnzP = static_cast<int>(Kmat_.nonZeros());
    const int N = 2 * n_;
    sp_colptr_.assign(static_cast<std::size_t>(N) + 1, 0);
    sp_rowind_.clear();
    sp_rowind_.reserve(static_cast<std::size_t>(2 * n_ + 2 * nnzP));
    for (int half = 0; half < 2; ++half)
      for (int j = 0; j < n_; ++j) {
        const int c = half * n_ + j;
        sp_rowind_.push_back(j);
        for (ResidualSystem::Matrix::InnerIterator it(Kmat_, j); it; ++it)
          sp_rowind_.push_back(static_cast<sunindextype>(n_ + it.row()));
        sp_colptr_[static_cast<std::size_t>(c) + 1] = static_cast<sunindextype>(sp_rowind_.size());
      }
  }

  void setup(Sundials& sd, const DynamicState& st) {
    auto check = [&](bool ok, const char* what) {
      if (!ok) throw AnalysisError(std::string("IDA setup failed: ") + what);
    };
#if SUNDIALS_VERSION_MAJOR >= 7
    check(SUNContext_Create(SUN_COMM_NULL, &sd.ctx) == 0, "SUNContext_Create");
    SUNContext_ClearErrHandlers(sd.ctx);
    SUNContext_PushErrHandler(sd.ctx, &IdaIntegrator::error_handler7, this);
#else
    check(SUNContext_Create(nullptr, &sd.ctx) == 0, "SUNContext_Create");
#endif
    const sunindextype N = 2 * n_;
    sd.y = N_VNew_Serial(N, sd.ctx);
    sd.yp = N_VNew_Serial(N, sd.ctx);
    check(sd.y && sd.yp, "N_VNew_Serial");
    part(sd.y, off_u_) = st.u;
    part(sd.y, off_v_) = st.v;
    part(sd.yp, off_u_) = st.v;
    part(sd.yp, off_v_) = st.a;
    sd.mem = IDACreate(sd.ctx);
    check(sd.mem != nullptr, "IDACreate");
#if SUNDIALS_VERSION_MAJOR < 7
    IDASetErrHandlerFn(sd.mem, &IdaIntegrator::error_handler6, this);
#endif
    check(IDAInit(sd.mem, &IdaIntegrator::residual_cb, s_.t_start, sd.y, sd.yp) == IDA_SUCCESS, "IDAInit");
    check(IDASetUserData(sd.mem, this) == IDA_SUCCESS, "IDASetUserData");
    check(IDASStolerances(sd.mem, s_.rtol, s_.atol) == IDA_SUCCESS, "IDASStolerances");
    check(IDASetMaxOrd(sd.mem, s_.max_order) == IDA_SUCCESS, "IDASetMaxOrd");
    if (s_.initial_step > 0) check(IDASetInitStep(sd.mem, s_.initial_step) == IDA_SUCCESS, "IDASetInitStep");
    if (s_.max_step > 0) check(IDASetMaxStep(sd.mem, s_.max_step) == IDA_SUCCESS, "IDASetMaxStep");
    switch (solver_) {
      case IdaLinearSolver::SparseKLU:
#if SLIDEBEAM_IDA_KLU_AVAILABLE
        sd.A = SUNSparseMatrix(N, N, static_cast<sunindextype>(sp_rowind_.size()), CSC_MAT, sd.ctx);
        check(sd.A != nullptr, "SUNSparseMatrix");
        sd.LS = SUNLinSol_KLU(sd.y, sd.A, sd.ctx);
        check(sd.LS != nullptr, "SUNLinSol_KLU");
#else
        check(false, "KLU is not compiled in");
#endif
        break;
      case IdaLinearSolver::Band:
        sd.A = SUNBandMatrix(N, static_cast<sunindextype>(band_upper_), static_cast<sunindextype>(band_lower_), sd.ctx);
        check(sd.A != nullptr, "SUNBandMatrix");
        sd.LS = SUNLinSol_Band(sd.y, sd.A, sd.ctx);
        check(sd.LS != nullptr, "SUNLinSol_Band");
        break;
      default:
        sd.A = SUNDenseMatrix(N, N, sd.ctx);
        check(sd.A != nullptr, "SUNDenseMatrix");
        sd.LS = SUNLinSol_Dense(sd.y, sd.A, sd.ctx);
        check(sd.LS != nullptr, "SUNLinSol_Dense");
        break;
    }
    check(IDASetLinearSolver(sd.mem, sd.LS, sd.A) == IDA_SUCCESS, "IDASetLinearSolver");
    check(IDASetJacFn(sd.mem, &IdaIntegrator::jacobian_cb) == IDA_SUCCESS, "IDASetJacFn");
  }

  void extract(const Sundials& sd, DynamicState& st) const {
    st.u = part(sd.y, off_u_);
    st.v = part(sd.y, off_v_);
    st.a = part(sd.yp, off_v_);
  }

  // IDA's counters since its last (re)initialization; IDAReInit zeroes them, so the run's
  // totals are done_ (the segments before the last restart) plus these.
  struct Counters {
    long steps = 0, residual_evaluations = 0, jacobian_evaluations = 0, nonlinear_iterations = 0,
         nonlinear_convergence_failures = 0, error_test_failures = 0;
  };
  static Counters ida_counters(const Sundials& sd) {
    Counters c;
    if (!sd.mem) return c;
    long v = 0;
    if (IDAGetNumSteps(sd.mem, &v) == IDA_SUCCESS) c.steps = v;
    if (IDAGetNumResEvals(sd.mem, &v) == IDA_SUCCESS) c.residual_evaluations = v;
    if (IDAGetNumJacEvals(sd.mem, &v) == IDA_SUCCESS) c.jacobian_evaluations = v;
    if (IDAGetNumNonlinSolvIters(sd.mem, &v) == IDA_SUCCESS) c.nonlinear_iterations = v;
    if (IDAGetNumNonlinSolvConvFails(sd.mem, &v) == IDA_SUCCESS) c.nonlinear_convergence_failures = v;
    if (IDAGetNumErrTestFails(sd.mem, &v) == IDA_SUCCESS) c.error_test_failures = v;
    return c;
  }
  static long ida_steps(const Sundials& sd) {
    long v = 0;
    return sd.mem && IDAGetNumSteps(sd.mem, &v) == IDA_SUCCESS ? v : 0;
  }
  static long ida_nonlinear_iterations(const Sundials& sd) {
    long v = 0;
    return sd.mem && IDAGetNumNonlinSolvIters(sd.mem, &v) == IDA_SUCCESS ? v : 0;
  }

  void finish(Sundials& sd, DynamicResult& res) {
    if (sd.mem) {
      const Counters c = ida_counters(sd);
      stats_.steps = done_.steps + c.steps;
      stats_.residual_evaluations = done_.residual_evaluations + c.residual_evaluations;
      stats_.jacobian_evaluations = done_.jacobian_evaluations + c.jacobian_evaluations;
      stats_.nonlinear_iterations = done_.nonlinear_iterations + c.nonlinear_iterations;
      stats_.nonlinear_convergence_failures = done_.nonlinear_convergence_failures + c.nonlinear_convergence_failures;
      stats_.error_test_failures = done_.error_test_failures + c.error_test_failures;
      int q = 0;
      sunrealtype h = 0;
      if (IDAGetLastOrder(sd.mem, &q) == IDA_SUCCESS) stats_.last_order = q;
      if (IDAGetLastStep(sd.mem, &h) == IDA_SUCCESS) stats_.last_step = h;
    }
    res.steps = stats_.steps;
    res.total_iterations = stats_.nonlinear_iterations;
  }

  // The breakpoints inside (t_start, t_end), sorted, those within `snap` of each other merged.
  std::vector<double> sorted_breakpoints(double snap) const {
    std::vector<double> b;
    for (double t : s_.breakpoints)
      if (t > s_.t_start + snap && t < s_.t_end - snap) b.push_back(t);
    std::sort(b.begin(), b.end());
    b.erase(std::unique(b.begin(), b.end(), [snap](double x, double y) { return y - x <= snap; }), b.end());
    return b;
  }

  // At a breakpoint t (IDA has just stopped there, the residual evaluated with the left
  // limit): the same u, v with the acceleration of the load after t, and IDA restarted from
  // them (order 1, a new first step). False (and `res` says why) when that fails.
  bool restart(DynamicResult& res, Sundials& sd, const DynamicState& cur, double t) {
    const Counters c = ida_counters(sd);
    done_.steps += c.steps;
    done_.residual_evaluations += c.residual_evaluations;
    done_.jacobian_evaluations += c.jacobian_evaluations;
    done_.nonlinear_iterations += c.nonlinear_iterations;
    done_.nonlinear_convergence_failures += c.nonlinear_convergence_failures;
    done_.error_test_failures += c.error_test_failures;
    DynamicState st;
    extract(sd, st);
    std::string why;
    try {
      st.a = consistent_acceleration(t, st.u, st.v);
    } catch (const std::exception& e) {
      why = e.what();
    }
    if (!why.empty()) {
      std::ostringstream os;
      os.precision(10);
      os << "the restart at the load breakpoint t = " << t << " failed: " << why;
      fail(res, sd, cur, os.str(), "");
      return false;
    }
    part(sd.yp, off_u_) = st.v;
    part(sd.yp, off_v_) = st.a;
    if (IDAReInit(sd.mem, t, sd.y, sd.yp) != IDA_SUCCESS) {
      fail(res, sd, cur, "IDAReInit failed at the load breakpoint", "");
      return false;
    }
    ++stats_.restarts;
    return true;
  }

  // A cancellation: at t, the last output at t_out (t > t_out: inside an output interval,
  // IDA's last internal step at t is appended to the states by the caller).
  void interrupted(DynamicResult& res, double t, double t_out) {
    std::ostringstream os;
    os.precision(10);
    os << "IDA integration interrupted at t = " << t;
    if (t > t_out) os << " (inside the output interval after t = " << t_out << ")";
    os << "; " << stats_.steps << " steps computed, results up to t = " << t << " kept";
    if (t > t_out) os << " (the last at IDA's last internal step, off the output grid)";
    res.message = os.str();
    res.interrupted = true;
  }

  std::string describe_failure(int flag) const {
    std::string why;
    switch (flag) {
      case IDA_TOO_MUCH_WORK: why = "the step limit analysis.max_steps was reached"; break;
      case IDA_TOO_MUCH_ACC: why = "the requested accuracy is too strict for double precision (raise analysis.rtol/atol)"; break;
      case IDA_ERR_FAIL: why = "repeated error-test failures (the step size went to its minimum)"; break;
      case IDA_CONV_FAIL: why = "repeated Newton convergence failures"; break;
      case IDA_LSETUP_FAIL: why = "the Newton matrix could not be factorized (singular tangent?)"; break;
      case IDA_LSOLVE_FAIL: why = "the linear solve failed"; break;
      case IDA_RES_FAIL:
        why = nonfinite_count_ > kMaxNonfiniteRetries
                  ? "the residual stayed NaN or Inf after " + std::to_string(kMaxNonfiniteRetries) + " step reductions"
                  : "the residual failed unrecoverably";
        break;
      case IDA_REP_RES_ERR: why = "the residual repeatedly failed (non-finite values)"; break;
      case IDA_CONSTR_FAIL: why = "the constraints could not be satisfied"; break;
      default: why = "IDA reported an error"; break;
    }
    if (!callback_error_.empty()) why += ": " + callback_error_;
    if (std::isfinite(nonfinite_time_)) {
      std::ostringstream os;
      os.precision(10);
      os << "; the residual was NaN or Inf at t = " << nonfinite_time_;
      why += os.str();
    }
    return why;
  }

  void fail(DynamicResult& res, Sundials& sd, const DynamicState& cur, const std::string& why, const std::string& flag_name) {
    sunrealtype tcur = cur.t;
    if (sd.mem) IDAGetCurrentTime(sd.mem, &tcur);
    std::ostringstream os;
    os.precision(10);
    os << "IDA integration stopped at t = " << tcur;
    if (!flag_name.empty()) os << " (" << flag_name << ")";
    os << ": " << why;
    if (!ida_message_.empty()) os << " [IDA: " << ida_message_ << "]";
    os << "; " << stats_.steps << " steps computed, results up to t = " << cur.t << " kept";
    res.message = os.str();
  }

  static void record(DynamicResult& res, const DynamicState& st, const Observer& obs) {
    res.states.push_back(st);
    if (obs) obs(st);
  }

  // ---- SUNDIALS callbacks (no exception may cross the C boundary).
  static int residual_cb(sunrealtype t, N_Vector yy, N_Vector yp, N_Vector rr, void* data) {
    auto* self = static_cast<IdaIntegrator*>(data);
    try {
      return self->residual(t, yy, yp, rr);
    } catch (const std::exception& e) {
      self->callback_error_ = e.what();
    } catch (...) {
      self->callback_error_ = "unknown exception in the residual";
    }
    return -1;
  }

  // The time the system sees: at a breakpoint IDA is stopping at (left_limit_), just below
  // it, so that the step ending there integrates the load before the jump.
  double system_time(double t) const {
    return t >= left_limit_ ? std::nextafter(left_limit_, -std::numeric_limits<double>::infinity()) : t;
  }

  int residual(double t, N_Vector yy, N_Vector yp, N_Vector rr) {
    // Cancellation inside an output interval: an unrecoverable error ends IDASolve at once
    // (IDA_RES_FAIL) with y, y' at its last successful step; run() reports an interruption.
    if (cancel_requested()) {
      cancelled_ = true;
      return -1;
    }
    t = system_time(t);
    u_ = part(yy, off_u_);
    v_ = part(yy, off_v_);
    a_ = part(yp, off_v_);
    StridedMap F1 = part(rr, off_u_), F2 = part(rr, off_v_);
    F1 = part(yp, off_u_) - v_;
    sys_.evaluate(t, u_, v_, a_, true, JacobianCoefficients{1.0, 0.0, 0.0}, &R_, nullptr);
    F2 = R_;
    if (!R_.allFinite()) {
      if (!std::isfinite(nonfinite_time_) || t < nonfinite_time_) nonfinite_time_ = t;
      // Recoverable (IDA retries with a smaller step: a trial step may overshoot into an
      // invalid configuration) a few times per output interval; a residual that stays
      // non-finite would otherwise make IDA creep towards the bad time with ever smaller steps.
      return ++nonfinite_count_ > kMaxNonfiniteRetries ? -1 : 1;
    }
    return 0;
  }

  static int jacobian_cb(sunrealtype t, sunrealtype cj, N_Vector yy, N_Vector yp, N_Vector, SUNMatrix J, void* data, N_Vector,
                         N_Vector, N_Vector) {
    auto* self = static_cast<IdaIntegrator*>(data);
    try {
      return self->jacobian(t, cj, yy, yp, J);
    } catch (const std::exception& e) {
      self->callback_error_ = e.what();
    } catch (...) {
      self->callback_error_ = "unknown exception in the Jacobian";
    }
    return -1;
  }

  int jacobian(double t, double cj, N_Vector yy, N_Vector yp, SUNMatrix J) {
    if (cancel_requested()) {  // as in residual(): IDA_LSETUP_FAIL, reported as an interruption
      cancelled_ = true;
      return -1;
    }
    t = system_time(t);
    u_ = part(yy, off_u_);
    v_ = part(yy, off_v_);
    a_ = part(yp, off_v_);
    sys_.evaluate(t, u_, v_, a_, true, JacobianCoefficients{1.0, 0.0, 0.0}, nullptr, &Kmat_);
    sys_.evaluate(t, u_, v_, a_, true, JacobianCoefficients{0.0, 1.0, cj}, nullptr, &CMmat_);
    const double* Kx = Kmat_.valuePtr();
    const double* Cx = CMmat_.valuePtr();
    const int* outer = Kmat_.outerIndexPtr();
    const int* inner = Kmat_.innerIndexPtr();
    if (solver_ == IdaLinearSolver::SparseKLU) {
      // SUNMatZero (called by IDA before this) clears the structure too: rewrite it.
      std::copy(sp_colptr_.begin(), sp_colptr_.end(), SUNSparseMatrix_IndexPointers(J));
      std::copy(sp_rowind_.begin(), sp_rowind_.end(), SUNSparseMatrix_IndexValues(J));
      sunrealtype* x = SUNSparseMatrix_Data(J);
      sunindextype p = 0;
      for (int j = 0; j < n_; ++j) {
        x[p++] = cj;
        for (int q = outer[j]; q < outer[j + 1]; ++q) x[p++] = Kx[q];
      }
      for (int j = 0; j < n_; ++j) {
        x[p++] = -1.0;
        for (int q = outer[j]; q < outer[j + 1]; ++q) x[p++] = Cx[q];
      }
    } else if (solver_ == IdaLinearSolver::Band) {
      SUNMatZero(J);
      for (int j = 0; j < n_; ++j) {
        SM_ELEMENT_B(J, pos_u(j), pos_u(j)) = cj;
        SM_ELEMENT_B(J, pos_u(j), pos_v(j)) = -1.0;
        for (int q = outer[j]; q < outer[j + 1]; ++q) {
          SM_ELEMENT_B(J, pos_v(inner[q]), pos_u(j)) += Kx[q];
          SM_ELEMENT_B(J, pos_v(inner[q]), pos_v(j)) += Cx[q];
        }
      }
    } else {
      SUNMatZero(J);
      for (int j = 0; j < n_; ++j) {
        SM_ELEMENT_D(J, pos_u(j), pos_u(j)) = cj;
        SM_ELEMENT_D(J, pos_u(j), pos_v(j)) = -1.0;
        for (int q = outer[j]; q < outer[j + 1]; ++q) {
          SM_ELEMENT_D(J, pos_v(inner[q]), pos_u(j)) += Kx[q];
          SM_ELEMENT_D(J, pos_v(inner[q]), pos_v(j)) += Cx[q];
        }
      }
    }
    for (Eigen::Index q = 0; q < Kmat_.nonZeros(); ++q)
      if (!std::isfinite(Kx[q]) || !std::isfinite(Cx[q])) {
        callback_error_ = "the Jacobian has NaN or Inf entries";
        return 1;  // recoverable: IDA reduces the step
      }
    return 0;
  }

#if SUNDIALS_VERSION_MAJOR >= 7
  static void error_handler7(int line, const char* func, const char* file, const char* msg, SUNErrCode code, void* data,
                             SUNContext) {
    (void)line;
    (void)file;
    (void)code;
    auto* self = static_cast<IdaIntegrator*>(data);
    self->ida_message_ = std::string(func ? func : "") + ": " + (msg ? msg : "");
  }
#else
  static void error_handler6(int code, const char* module, const char* function, char* msg, void* data) {
    auto* self = static_cast<IdaIntegrator*>(data);
    if (code == IDA_WARNING) return;
    (void)module;
    self->ida_message_ = std::string(function ? function : "") + ": " + (msg ? msg : "");
  }
#endif

  ResidualSystem& sys_;
  IdaSettings s_;
  IdaStatistics stats_;
  int n_ = 0;
  IdaLinearSolver solver_ = IdaLinearSolver::Dense;
  Eigen::Index off_u_ = 0, off_v_ = 0, stride_ = 1;
  long band_upper_ = 0, band_lower_ = 0;
  ResidualSystem::Matrix Kmat_, CMmat_;              // K and C + cj M on the system pattern
  std::vector<sunindextype> sp_colptr_, sp_rowind_;  // CSC structure of the 2n x 2n matrix
  Vector u_, v_, a_, R_;                             // preallocated callback work vectors
  std::string callback_error_, ida_message_;
  double nonfinite_time_ = std::numeric_limits<double>::quiet_NaN();
  int nonfinite_count_ = 0;
  bool cancelled_ = false;                                       // a callback saw cancel_requested()
  double left_limit_ = std::numeric_limits<double>::infinity();  // the breakpoint IDA is stopping at
  Counters done_;                                                // IDA's counters before the last restart
  static constexpr int kMaxNonfiniteRetries = 20;
};

}  // namespace slidebeam
