// pybind11 module slidebeam._core: type conversion only, no physics. Long runs release
// the GIL. C++ InputError -> slidebeam.InputError (a ValueError); C++ AnalysisError ->
// slidebeam.AnalysisError (the package's class; the front-end functions give it .partial).
#include <chrono>
#include <exception>
#include <memory>
#include <optional>

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/iostream.h>
#include <pybind11/stl.h>

#include "cli.hpp"
#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/frame/frame_dynamics.hpp"
#include "slidebeam/io/case_runner.hpp"
#include "slidebeam/base/cancellation.hpp"
#include "slidebeam/fem/load_history.hpp"
#if defined(SLIDEBEAM_HAVE_IDA)  // set by the CMake target slidebeam::ida
#include "slidebeam/io/case_ida.hpp"
#endif
#include "slidebeam/solvers/arc_length.hpp"
#include "slidebeam/solvers/static_analysis.hpp"
#include "slidebeam/solvers/time_integration.hpp"

namespace py = pybind11;
using namespace slidebeam;

namespace {

StrainMeasure measure_from(const std::string& name) {
  if (name == "cgsm" || name == "CGSM" || name == "ul" || name == "UL") return StrainMeasure::GreenLagrange;
  if (name == "cesm" || name == "CESM") return StrainMeasure::Engineering;
  throw InputError("formulation", "'" + name + "' is not allowed; choose 'cgsm', 'cesm' (co-rotational) or 'ul' (updated Lagrangian)");
}
BeamFormulation formulation_from(const std::string& name) {
  return (name == "ul" || name == "UL") ? BeamFormulation::UpdatedLagrangian : BeamFormulation::Corotational;
}

// A Python value converted to T, or an InputError naming `field` and what was given
// (pybind11's own cast error, a bare RuntimeError, names neither).
template <class T>
T cast_field(const py::handle& value, const std::string& field, const char* expected) {
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    throw InputError(field, std::string("must be ") + expected + ", got " + py::repr(value).cast<std::string>());
  }
}

int dof_from(const py::object& d) {
  if (py::isinstance<py::str>(d)) {
    const std::string s = d.cast<std::string>();
    if (s == "u1") return U1;
    if (s == "u2") return U2;
    if (s == "theta") return THETA;
    throw InputError("dof", "unknown DOF '" + s + "'" + did_you_mean(s, {"u1", "u2", "theta"}) + "; use 'u1', 'u2', 'theta'");
  }
  return cast_field<int>(d, "dof", "'u1', 'u2', 'theta' or 0, 1, 2");
}

// A Python callable f(t) called from a native run (GIL held for the call): a result that
// is not a number is an InputError naming `field`; a non-finite one (if `finite`) and a
// Python exception raised by it stop the run as an AnalysisError naming `what`, t and the
// exception, so the converged states are kept; a KeyboardInterrupt raised in it also
// requests cancellation (Python then raises KeyboardInterrupt with .partial).
std::function<double(double)> time_callable(const py::object& f, const std::string& field, const std::string& what, bool finite) {
  auto fn = std::make_shared<py::object>(f);
  return [fn, field, what, finite](double t) {
    py::gil_scoped_acquire gil;
    py::object value;
    try {
      value = (*fn)(t);
    } catch (py::error_already_set& e) {
      if (e.matches(PyExc_KeyboardInterrupt)) {
        request_cancel();
        throw AnalysisError("interrupted (KeyboardInterrupt in " + what + " at t = " + detail::format_value(t) + ")");
      }
      if (!e.matches(PyExc_Exception)) throw;  // SystemExit and the like go on as they are
      const std::string type = e.type().attr("__name__").cast<std::string>();
      throw AnalysisError(what + " raised " + type + " at t = " + detail::format_value(t) + ": " + py::str(e.value()).cast<std::string>());
    }
    const double v = cast_field<double>(value, field, ("a callable returning a number (at t = " + detail::format_value(t) + ")").c_str());
    if (finite && !std::isfinite(v)) throw AnalysisError(what + " returned a non-finite value at t = " + detail::format_value(t));
    return v;
  };
}

// A load history from Python: None (statics: the load factor; dynamics: constant 1), a
// dict {"kind": "ramp-constant", "t1": ...} evaluated natively, or any callable f(t)
// (called with the GIL held; the run itself releases it).
TimeFunction history_from(const py::object& h) {
  if (h.is_none()) return {};
  if (py::isinstance<py::dict>(h)) {
    const py::dict d = h.cast<py::dict>();
    LoadHistory lh;
    const std::string kind = d.contains("kind") ? cast_field<std::string>(d["kind"], "history.kind", "a string") : "constant";
    bool found = false;
    std::vector<std::string> names;
    for (const auto& [n, k] : history_names()) {
      names.push_back(n);
      if (n == kind) {
        lh.kind = k;
        found = true;
      }
    }
    if (!found) throw InputError("history.kind", "'" + kind + "' is not allowed" + did_you_mean(kind, names) + "; choose one of " + join(names));
    for (auto item : d) {
      const std::string key = cast_field<std::string>(item.first, "history", "a dict with string keys");
      if (key == "t1") lh.t1 = cast_field<double>(item.second, "history.t1", "a number");
      else if (key == "t2") lh.t2 = cast_field<double>(item.second, "history.t2", "a number");
      else if (key == "times") lh.times = cast_field<std::vector<double>>(item.second, "history.times", "a list of numbers");
      else if (key == "values") lh.values = cast_field<std::vector<double>>(item.second, "history.values", "a list of numbers");
      else if (key != "kind") throw InputError("history." + key, "unknown key; allowed: kind, t1, t2, times, values");
    }
    lh.validate("history");
    return lh.function();
  }
  if (!PyCallable_Check(h.ptr())) throw InputError("history", "must be None, a dict {\"kind\": ...} or a callable f(t)");
  return time_callable(h, "history", "the load history callable", true);
}

// Polls Python's signal handlers (Ctrl-C) from a run that released the GIL, at most every
// 50 ms; a pending KeyboardInterrupt requests cancellation and is re-raised afterwards.
struct InterruptPoller {
  std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
  bool interrupted = false;
  void poll() {
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::milliseconds(50)) return;
    last = now;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      PyErr_Clear();
      interrupted = true;
      request_cancel();
    }
  }
};

// A Python progress callable of a run: called with the latest row as a dict {column: value}
// at most every 0.1 s of wall time (and at the first row). Returning False stops the run
// cleanly (the rows so far kept); an exception it raises stops the run and is re-raised.
struct ProgressCallback {
  py::object fn;  // None: no callback
  std::vector<std::string> columns;
  std::chrono::steady_clock::time_point last{};
  bool called = false, stopped = false;
  std::exception_ptr error;
  void operator()(const std::vector<double>& row) {
    if (fn.is_none() || stopped || error) return;
    const auto now = std::chrono::steady_clock::now();
    if (called && now - last < std::chrono::milliseconds(100)) return;
    last = now;
    called = true;
    py::gil_scoped_acquire gil;
    try {
      py::dict d;
      for (std::size_t k = 0; k < row.size() && k < columns.size(); ++k) d[py::str(columns[k])] = row[k];
      const py::object r = fn(d);
      if (r.ptr() == Py_False) {
        stopped = true;
        request_cancel();
      }
    } catch (...) {
      error = std::current_exception();
      request_cancel();
    }
  }
};

// The energy test's keyword arguments, checked as the case file's [analysis] keys are.
void set_energy_test(NewtonSettings& n, double absolute_energy_tolerance, const std::string& energy_residual) {
  require_non_negative("absolute_energy_tolerance", absolute_energy_tolerance);
  if (energy_residual != "current" && energy_residual != "updated")
    throw InputError("energy_residual", "'" + energy_residual + "' is not allowed; choose 'current' or 'updated'");
  n.absolute_energy_tolerance = absolute_energy_tolerance;
  n.energy_residual = energy_residual == "updated" ? EnergyResidual::Updated : EnergyResidual::Current;
}

py::array_t<double> rows_to_array(const std::vector<std::vector<double>>& rows, std::size_t ncols) {
  py::array_t<double> a({rows.size(), ncols});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < ncols; ++j) m(i, j) = rows[i][j];
  return a;
}

// The nodal shapes of a run ([output] shape = true), one (rows, nodes) array per field
// (fem/nodal_shape.hpp); slidebeam.results.NodalHistory names them and gives their units.
struct ShapeRecord {
  static constexpr const char* kFields[] = {"x", "y", "theta", "u1", "u2", "x1", "x2"};
  std::vector<double> values[7];
  std::size_t rows = 0;
  int nodes = 0;
  bool channel = false;

  void add(const NodalShape2D& s) {
    nodes = s.nodes();
    channel = s.in_channel();
    const Eigen::VectorXd* v[7] = {&s.x, &s.y, &s.theta, &s.u1, &s.u2, &s.x1, &s.x2};
    for (int f = 0; f < (channel ? 7 : 5); ++f) values[f].insert(values[f].end(), v[f]->data(), v[f]->data() + nodes);
    ++rows;
  }
  py::object to_python() const {
    if (rows == 0) return py::none();
    py::dict d;
    for (int f = 0; f < (channel ? 7 : 5); ++f) {
      py::array_t<double> a({rows, static_cast<std::size_t>(nodes)});
      std::copy(values[f].begin(), values[f].end(), a.mutable_data());
      d[kFields[f]] = a;
    }
    return std::move(d);
  }
};

// The element forces of a run ([output] forces = true), one (rows, elements) array per end
// force (fem/element_forces.hpp); slidebeam.results.ElementForceHistory names them.
struct ForcesRecord {
  static constexpr const char* kFields[] = {"N1", "V1", "M1", "N2", "V2", "M2"};
  std::vector<double> values[6];
  std::size_t rows = 0;
  int elements = 0;

  void add(const ElementForces2D& f) {
    elements = f.elements();
    const Eigen::VectorXd* v[6] = {&f.N1, &f.V1, &f.M1, &f.N2, &f.V2, &f.M2};
    for (int k = 0; k < 6; ++k) values[k].insert(values[k].end(), v[k]->data(), v[k]->data() + elements);
    ++rows;
  }
  py::object to_python() const {
    if (rows == 0) return py::none();
    py::dict d;
    for (int k = 0; k < 6; ++k) {
      py::array_t<double> a({rows, static_cast<std::size_t>(elements)});
      std::copy(values[k].begin(), values[k].end(), a.mutable_data());
      d[kFields[k]] = a;
    }
    return std::move(d);
  }
};

// Runs a parsed case with the GIL released, polling Ctrl-C at every converged row;
// returns (columns, rows, completed, message, interrupted, warnings) (Python raises
// KeyboardInterrupt with the rows as .partial when interrupted), and with `with_shape` a
// seventh and an eighth entry: None, or with [output] shape = true the dict of ShapeRecord,
// and None, or with [output] forces = true the dict of ForcesRecord.
py::tuple run_case_polling(const io::CaseSpec& c, bool with_shape = false, const py::object& progress = py::none(),
                           bool observed = false) {
  io::RunOutcome r;
  InterruptPoller poller;
  ProgressCallback on_progress{progress};
  ShapeRecord shape;
  ForcesRecord forces;
  clear_cancel();
  {
    py::gil_scoped_release release;
    r = io::run_case(
        c, [&](const std::vector<std::string>& cols) { on_progress.columns = cols; },
        [&](const std::vector<double>& row) {
          poller.poll();
          on_progress(row);
        },
        true, [&](const NodalShape2D& s) { shape.add(s); }, [&](const ElementForces2D& f) { forces.add(f); });
  }
  const bool interrupted = r.interrupted || poller.interrupted || cancel_requested();
  clear_cancel();
  if (on_progress.error) std::rethrow_exception(on_progress.error);
  if (observed)  // (columns, rows, completed, message, interrupted, warnings, shape, forces, stopped by the callback)
    return py::make_tuple(r.table.columns, rows_to_array(r.table.rows, r.table.columns.size()), r.completed, r.message,
                          interrupted && !on_progress.stopped, r.warnings, shape.to_python(), forces.to_python(), on_progress.stopped);
  if (!with_shape)
    return py::make_tuple(r.table.columns, rows_to_array(r.table.rows, r.table.columns.size()), r.completed, r.message, interrupted,
                          r.warnings);
  return py::make_tuple(r.table.columns, rows_to_array(r.table.rows, r.table.columns.size()), r.completed, r.message, interrupted,
                        r.warnings, shape.to_python(), forces.to_python());
}

// A [sliding] case whose axial motion is given by Python callables L(t), V(t), dV/dt(t)
// (pybind11 re-acquires the GIL for each call); the [motion] table of the case is replaced.
py::tuple run_sliding_user_motion(const std::string& text, const std::string& source, const py::function& L, const py::function& V,
                                  const py::function& dV, bool with_shape, const py::object& progress = py::none(),
                                  bool observed = false) {
  io::CaseSpec c = io::parse_case(text, source);
  if (c.kind() != io::CaseModel::Sliding) throw InputError("sliding", "a user-defined motion needs a [sliding] case");
  io::SlidingCase& sc = c.sliding();
  sc.motion.kind = "user";
  sc.motion.motion = AxialMotion::user(time_callable(L, "motion.L", "the motion callable L", false),
                                       time_callable(V, "motion.V", "the motion callable V", false),
                                       time_callable(dV, "motion.dV", "the motion callable dV", false));
  const double L0 = sc.motion.motion.at(sc.run.time.t_start).L;
  require_positive("motion.L(t_start)", L0);
  std::optional<double> LB;
  if (sc.options.total_length > 0.0) LB = sc.options.total_length;
  io::validate_motion(sc.motion, sc.run.time.t_start, sc.run.time.t_end, 1e-3 * L0, LB);
  return run_case_polling(c, with_shape, progress, observed);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "slidebeam native core (use the 'slidebeam' package)";
  void register_sliding_step() noexcept; register_sliding_step();  // bindings/sliding_step.cpp (its own translation unit)
#if defined(SLIDEBEAM_HAVE_IDA)
  slidebeam::io::register_ida_backend();
#endif
  void bind_modal(py::module_&); bind_modal(m);  // bindings/modal_bindings.cpp (Floquet analysis)
  void bind_galerkin(py::module_&); bind_galerkin(m);  // bindings/galerkin_bindings.cpp (rhs and Jacobian of a Galerkin case)
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  // A native AnalysisError that no runner turned into a stopped run reaches Python as the
  // package's slidebeam.AnalysisError (one exception hierarchy); the front-end function
  // that called in sets its .partial (slidebeam.results.front_end).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const AnalysisError& e) {
      const py::object cls = py::module_::import("slidebeam.results").attr("AnalysisError");
      PyErr_SetObject(cls.ptr(), cls(e.what()).ptr());
    }
  });

  py::class_<BeamSection2D>(m, "Section", "Section and material of a planar beam (consistent units).")
      .def(py::init([](double E, double A, double I, double rho) {
             BeamSection2D s{E, A, I, rho};
             s.validate("section");
             return s;
           }),
           py::arg("E"), py::arg("A"), py::arg("I"), py::arg("rho") = 0.0)
      .def_readonly("E", &BeamSection2D::E)
      .def_readonly("A", &BeamSection2D::A)
      .def_readonly("I", &BeamSection2D::I)
      .def_readonly("rho", &BeamSection2D::rho)
      .def("__repr__", [](const BeamSection2D& s) {
        return "Section(E=" + io::format_number(s.E) + ", A=" + io::format_number(s.A) + ", I=" + io::format_number(s.I) +
               ", rho=" + io::format_number(s.rho) + ")";
      });

  py::class_<Model2D>(m, "Model", "A planar beam model: nodes, co-rotational beam elements, supports, loads.")
      .def(py::init<>())
      .def("add_node", &Model2D::add_node, py::arg("x"), py::arg("y"))
      .def("add_beam",
           [](Model2D& self, int n1, int n2, const BeamSection2D& s, const std::string& f) {
             return self.add_beam(n1, n2, s, measure_from(f), formulation_from(f));
           },
           py::arg("node1"), py::arg("node2"), py::arg("section"), py::arg("formulation") = "cgsm")
      .def("add_straight_beam",
           [](Model2D& self, const Eigen::Vector2d& a, const Eigen::Vector2d& b, int n, const BeamSection2D& s, const std::string& f) {
             return self.add_straight_beam(a, b, n, s, measure_from(f), formulation_from(f));
           },
           py::arg("start"), py::arg("end"), py::arg("elements"), py::arg("section"), py::arg("formulation") = "cgsm")
      .def("fix", [](Model2D& self, int node, const py::object& dof) { self.fix(node, dof_from(dof)); }, py::arg("node"), py::arg("dof"))
      .def("clamp", &Model2D::clamp, py::arg("node"))
      .def("add_load",
           [](Model2D& self, int node, double fx, double fy, double moment, const py::object& history) {
             const TimeFunction f = history_from(history);
             if (fx != 0.0 || !std::isfinite(fx)) self.add_load(node, U1, fx, f);
             if (fy != 0.0 || !std::isfinite(fy)) self.add_load(node, U2, fy, f);
             if (moment != 0.0 || !std::isfinite(moment)) self.add_load(node, THETA, moment, f);
           },
           py::arg("node"), py::arg("fx") = 0.0, py::arg("fy") = 0.0, py::arg("moment") = 0.0, py::arg("history") = py::none())
      .def("add_point_mass", &Model2D::add_point_mass, py::arg("node"), py::arg("mass"), py::arg("rotary_inertia") = 0.0)
      .def("add_spring", [](Model2D& self, int node, const py::object& dof, double k, double c) { self.add_spring(node, dof_from(dof), k, c); },
           py::arg("node"), py::arg("dof"), py::arg("stiffness"), py::arg("damping") = 0.0)
      .def("add_truss", &Model2D::add_truss, py::arg("node1"), py::arg("node2"), py::arg("E"), py::arg("A"), py::arg("rho") = 0.0,
           py::arg("lumped_mass") = false)
      .def("set_mass_model",
           [](Model2D& self, const std::string& m, bool rotary) {
             if (m == "corotational") self.set_mass_model(BeamMassModel::Corotational, rotary);
             else if (m == "conventional") self.set_mass_model(BeamMassModel::Conventional, rotary);
             else if (m == "lumped") self.set_mass_model(BeamMassModel::Lumped, rotary);
             else throw InputError("mass.model", "'" + m + "' is not allowed; choose corotational, conventional or lumped");
           },
           py::arg("model"), py::arg("rotary_inertia") = false)
      .def("set_rayleigh_damping", &Model2D::set_rayleigh_damping, py::arg("alpha"), py::arg("beta"))
      .def("set_gravity", [](Model2D& self, const Eigen::Vector2d& g, const py::object& h) { self.set_gravity(g, history_from(h)); },
           py::arg("acceleration"), py::arg("history") = py::none())
      .def_property_readonly("num_nodes", &Model2D::num_nodes)
      .def_property_readonly("num_elements", [](const Model2D& self) { return self.beams().size(); })
      .def_property_readonly("nodes", [](const Model2D& self) {
        Eigen::MatrixXd X(self.num_nodes(), 2);
        for (int i = 0; i < self.num_nodes(); ++i) X.row(i) = self.nodes()[i].transpose();
        return X;
      });

  m.def(
      "solve_static",
      [](const Model2D& model, int increments, double load_factor, const std::string& newton, double energy_tolerance,
         double residual_tolerance, int max_iterations, int max_cutbacks, double absolute_energy_tolerance,
         const std::string& energy_residual, const std::string& control, double arc_length, int max_steps, bool branch_check) {
        StaticSettings s;
        if (control != "load" && control != "arc-length")
          throw InputError("control", "'" + control + "' is not allowed; choose 'load' or 'arc-length'");
        s.control = control == "arc-length" ? StaticControl::ArcLength : StaticControl::Load;
        s.arc_length = arc_length;
        s.max_steps = max_steps;
        s.branch_check = branch_check;
        s.increments = increments;
        s.final_load_factor = load_factor;
        if (newton != "full" && newton != "modified")
          throw InputError("newton", "'" + newton + "' is not allowed; choose 'full' or 'modified'");
        s.newton.method = newton == "full" ? NewtonMethod::Full : NewtonMethod::Modified;
        s.newton.energy_tolerance = energy_tolerance;
        s.newton.residual_tolerance = residual_tolerance;
        set_energy_test(s.newton, absolute_energy_tolerance, energy_residual);
        s.newton.max_iterations = max_iterations > 0 ? max_iterations : (newton == "full" ? 30 : 1000);
        s.max_cutbacks = max_cutbacks;
        validate(s);
        BeamSystem2D system(model);
        double load_norm = 0.0;
        for (const auto& l : model.loads()) load_norm += l.value * l.value;
        load_norm = std::sqrt(load_norm);
        std::vector<StaticStep> steps;  // collected as they converge: they outlive an AnalysisError
        StaticResult r;
        InterruptPoller poller;
        clear_cancel();
        try {
          py::gil_scoped_release release;
          const auto keep = [&](const StaticStep& st) {
            steps.push_back(st);
            poller.poll();
          };
          r = s.control == StaticControl::ArcLength ? solve_arc_length(system, s, keep)
                                                    : solve_static(system, s, keep, [&](double l) { return std::abs(l) * load_norm; });
        } catch (const AnalysisError& e) {  // a load history that turns NaN, an element inverting on commit
          stop_on_error(r, e, kept_states(steps.size(), false, steps.empty() ? 0.0 : steps.back().load_factor));
        }
        const bool interrupted = r.interrupted || poller.interrupted || cancel_requested();
        clear_cancel();
        r.steps = std::move(steps);
        const std::size_t n = r.steps.size();
        py::array_t<double> lambda(n);
        py::array_t<int> iterations(n);
        py::array_t<double> u({n, static_cast<std::size_t>(model.num_nodes()), std::size_t(3)});
        auto um = u.mutable_unchecked<3>();
        for (std::size_t i = 0; i < n; ++i) {
          lambda.mutable_at(i) = r.steps[i].load_factor;
          iterations.mutable_at(i) = r.steps[i].iterations;
          const Eigen::VectorXd full = system.expand(r.steps[i].u);
          for (int k = 0; k < model.num_nodes(); ++k)
            for (int d = 0; d < 3; ++d) um(i, k, d) = full[3 * k + d];
        }
        py::dict out;
        out["load_factor"] = lambda;
        out["displacements"] = u;
        out["iterations"] = iterations;
        out["completed"] = r.completed;
        out["interrupted"] = interrupted;
        out["message"] = r.message;
        out["warnings"] = r.warnings;
        return out;
      },
      py::arg("model"), py::arg("increments") = 10, py::arg("load_factor") = 1.0, py::arg("newton") = "full",
      py::arg("energy_tolerance") = NewtonSettings{}.energy_tolerance, py::arg("residual_tolerance") = NewtonSettings{}.residual_tolerance,
      py::arg("max_iterations") = 0, py::arg("max_cutbacks") = 10, py::arg("absolute_energy_tolerance") = 0.0,
      py::arg("energy_residual") = "current", py::arg("control") = "load", py::arg("arc_length") = 0.0, py::arg("max_steps") = 0,
      py::arg("branch_check") = true);

  m.def(
      "solve_dynamic",
      [](const Model2D& model, double dt, double t_end, const std::string& integrator, double rho_inf, double beta, double gamma,
         const std::string& newton, double energy_tolerance, double residual_tolerance, int max_iterations, int max_cutbacks,
         int record_every, const py::object& u0_obj, const py::object& v0_obj, double absolute_energy_tolerance,
         const std::string& energy_residual) {
        TimeIntegrationSettings s;
        if (integrator != "newmark" && integrator != "generalized-alpha" && integrator != "energy-conserving")
          throw InputError("integrator", "'" + integrator + "' is not allowed; choose 'newmark', 'generalized-alpha' or 'energy-conserving'");
        s.scheme = integrator == "newmark" ? TimeScheme::Newmark : integrator == "generalized-alpha" ? TimeScheme::GeneralizedAlpha : TimeScheme::EnergyConserving;
        s.dt = dt;
        s.t_end = t_end;
        s.rho_inf = rho_inf;
        s.beta = beta;
        s.gamma = gamma;
        if (newton != "full" && newton != "modified") throw InputError("newton", "'" + newton + "' is not allowed; choose 'full' or 'modified'");
        s.newton.method = newton == "full" ? NewtonMethod::Full : NewtonMethod::Modified;
        s.newton.energy_tolerance = energy_tolerance;
        s.newton.residual_tolerance = residual_tolerance;
        set_energy_test(s.newton, absolute_energy_tolerance, energy_residual);
        s.newton.max_iterations = max_iterations > 0 ? max_iterations : (newton == "full" ? 30 : 1000);
        s.max_cutbacks = max_cutbacks;
        s.record_every = record_every;
        s.store_states = false;
        validate(s);
        // Every converged step reaches the observer, which applies the stride: the last
        // converged state is kept on any stop (a failed step, an AnalysisError, Ctrl-C).
        s.record_every = 1;
        BeamSystem2D system(model);
        const int nn = model.num_nodes();
        auto initial = [&](const py::object& o, const char* what) {
          Eigen::VectorXd x = Eigen::VectorXd::Zero(system.size());
          if (o.is_none()) return x;
          const Eigen::MatrixXd full = cast_field<Eigen::MatrixXd>(o, what, "an array of shape (nodes, 3)");
          if (full.rows() != nn || full.cols() != 3)
            throw InputError(what, "must have shape (" + std::to_string(nn) + ", 3) (nodes x [u1, u2, theta]), got (" +
                                       std::to_string(full.rows()) + ", " + std::to_string(full.cols()) + ")");
          for (int k = 0; k < nn; ++k)
            for (int d = 0; d < 3; ++d) {
              const int eq = system.dofs().equation(system.dofs().index(k, d));
              if (eq >= 0) x[eq] = full(k, d);
              else if (full(k, d) != 0.0)
                throw InputError(what, "node " + std::to_string(k) + " " + dof2d_name(d) + " is prescribed and must be 0, got " +
                                           detail::format_value(full(k, d)));
            }
          return x;
        };
        const Eigen::VectorXd u0 = initial(u0_obj, "u0"), v0 = initial(v0_obj, "v0");
        std::vector<double> t, kin, strain;
        std::vector<int> iters;
        std::vector<Eigen::VectorXd> U, V, A;
        auto record = [&](const DynamicState& st) {
          t.push_back(st.t);
          iters.push_back(st.iterations);
          U.push_back(system.expand(st.u));
          V.push_back(system.expand(st.v));
          A.push_back(system.expand(st.a));
          kin.push_back(system.kinetic_energy(st.u, st.v));
          strain.push_back(system.strain_energy(st.u));
        };
        std::optional<DynamicState> pending;  // the last converged state, when off the stride
        InterruptPoller poller;
        DynamicResult r;
        clear_cancel();
        try {
          py::gil_scoped_release release;
          r = run_frame_dynamics(system, s, u0, v0, [&](const DynamicState& st) {
            if (t.empty() || st.step % record_every == 0 || st.t >= t_end - 1e-12 * dt) {
              record(st);
              pending.reset();
            } else {
              pending = st;
            }
            poller.poll();
          });
        } catch (const AnalysisError& e) {  // a load history that turns NaN, a singular mass matrix, ...
          if (pending) record(*pending);
          pending.reset();
          stop_on_error(r, e, kept_states(t.size(), true, t.empty() ? 0.0 : t.back()));
        }
        if (pending) record(*pending);
        const bool interrupted = r.interrupted || poller.interrupted || cancel_requested();
        clear_cancel();
        const std::size_t n = t.size();
        auto stack = [&](const std::vector<Eigen::VectorXd>& X) {
          py::array_t<double> a({n, static_cast<std::size_t>(nn), std::size_t(3)});
          auto m = a.mutable_unchecked<3>();
          for (std::size_t i = 0; i < n; ++i)
            for (int k = 0; k < nn; ++k)
              for (int d = 0; d < 3; ++d) m(i, k, d) = X[i][3 * k + d];
          return a;
        };
        py::dict out;
        out["t"] = py::array_t<double>(n, t.data());
        out["displacements"] = stack(U);
        out["velocities"] = stack(V);
        out["accelerations"] = stack(A);
        out["kinetic_energy"] = py::array_t<double>(n, kin.data());
        out["strain_energy"] = py::array_t<double>(n, strain.data());
        out["iterations"] = py::array_t<int>(n, iters.data());
        out["completed"] = r.completed;
        out["interrupted"] = interrupted;
        out["message"] = r.message;
        return out;
      },
      py::arg("model"), py::arg("dt"), py::arg("t_end"), py::arg("integrator") = "newmark", py::arg("rho_inf") = 1.0,
      py::arg("beta") = 0.25, py::arg("gamma") = 0.5, py::arg("newton") = "full",
      py::arg("energy_tolerance") = NewtonSettings{}.energy_tolerance, py::arg("residual_tolerance") = NewtonSettings{}.residual_tolerance,
      py::arg("max_iterations") = 0, py::arg("max_cutbacks") = 4, py::arg("record_every") = 1, py::arg("u0") = py::none(),
      py::arg("v0") = py::none(), py::arg("absolute_energy_tolerance") = 0.0, py::arg("energy_residual") = "current");

  m.def(
      "run_case_text",
      [](const std::string& text, const std::string& source) {
        const io::CaseSpec c = io::parse_case(text, source);
        return run_case_polling(c);
      },
      py::arg("text"), py::arg("source") = "case");
  m.def(
      "run_case_text_with_shape",
      [](const std::string& text, const std::string& source) { return run_case_polling(io::parse_case(text, source), true); },
      py::arg("text"), py::arg("source") = "case");
  m.def(
      "run_case_text_observed",
      [](const std::string& text, const std::string& source, const py::object& progress) {
        return run_case_polling(io::parse_case(text, source), true, progress, true);
      },
      py::arg("text"), py::arg("source"), py::arg("progress"));
  m.def(
      "run_sliding_case_text_observed",
      [](const std::string& text, const std::string& source, const py::function& L, const py::function& V, const py::function& dV,
         const py::object& progress) { return run_sliding_user_motion(text, source, L, V, dV, true, progress, true); },
      py::arg("text"), py::arg("source"), py::arg("L"), py::arg("V"), py::arg("dV"), py::arg("progress"));
  m.def(
      "run_sliding_case_text",
      [](const std::string& text, const std::string& source, const py::function& L, const py::function& V, const py::function& dV) {
        return run_sliding_user_motion(text, source, L, V, dV, false);
      },
      py::arg("text"), py::arg("source"), py::arg("L"), py::arg("V"), py::arg("dV"));
  m.def(
      "run_sliding_case_text_with_shape",
      [](const std::string& text, const std::string& source, const py::function& L, const py::function& V, const py::function& dV) {
        return run_sliding_user_motion(text, source, L, V, dV, true);
      },
      py::arg("text"), py::arg("source"), py::arg("L"), py::arg("V"), py::arg("dV"));
  m.def(
      "validate_case_text",
      [](const std::string& text, const std::string& source) {
        const io::CaseSpec c = io::parse_case(text, source);
        return std::visit(overloaded{[](const io::GalerkinCase& g) { return g.options.modes; },  // parsing validated the case
                                     [](const io::SlidingCase& s) { return sliding_free_dofs(s.options); },
                                     [](const io::Frame3DCase& f) { return io::frame3d_free_dofs(f); },
                                     [](const io::FrameCase& f) {
                                       BeamSystem2D system(io::build_model(f));
                                       return system.size();
                                     }},
                          c.model);
      },
      py::arg("text"), py::arg("source") = "case");
  m.def(
      "modes_case_text",
      [](const std::string& text, const std::string& source, int count, std::optional<double> time, bool unloaded, const std::string& method,
         bool loaded) {
        // issue #18, io/case_modes.hpp: the lowest modes of a case, shapes as (mode, node, dof)
        const io::CaseSpec c = io::parse_case(text, source);
        io::ModesOptions o;
        o.modal.count = count;
        if (method == "auto")
          o.modal.method = ModalMethod::Automatic;
        else if (method == "dense")
          o.modal.method = ModalMethod::Dense;
        else if (method == "sparse")
          o.modal.method = ModalMethod::Sparse;
        else
          throw InputError("method", "'" + method + "' is not allowed; choose 'auto', 'dense' or 'sparse'");
        o.time = time;
        o.unloaded = unloaded;
        o.loaded = loaded;
        io::CaseModes r;
        {
          py::gil_scoped_release release;
          r = io::case_modes(c, o);
        }
        const ModalResult& mr = r.modes;
        const py::ssize_t k = mr.count(), nn = r.nodes.rows();
        py::array_t<double> shapes({k, nn, py::ssize_t(3)});
        auto sh = shapes.mutable_unchecked<3>();
        for (py::ssize_t i = 0; i < k; ++i)
          for (py::ssize_t n = 0; n < nn; ++n)
            for (py::ssize_t d = 0; d < 3; ++d) sh(i, n, d) = r.shapes[static_cast<std::size_t>(i)](n, d);
        Eigen::VectorXd omega(k), freq(k), period(k);
        std::vector<std::string> stability;
        for (int i = 0; i < k; ++i) {
          omega[i] = mr.omega(i);
          freq[i] = mr.frequency(i);
          period[i] = mr.period(i);
          stability.emplace_back(stability_name(mr.stability[static_cast<std::size_t>(i)]));
        }
        py::dict out;
        out["omega2"] = Eigen::VectorXd(mr.omega2);
        out["omega"] = omega;
        out["frequency"] = freq;
        out["period"] = period;
        out["stability"] = stability;
        out["shapes"] = shapes;
        out["nodes"] = r.nodes;
        out["displacement"] = r.displacement;
        out["state"] = r.state;
        out["method"] = mr.method;
        out["model"] = r.model;
        out["free_dofs"] = r.free_dofs;
        out["error_bound"] = Eigen::VectorXd(mr.error_bound);
        return out;
      },
      py::arg("text"), py::arg("source") = "case", py::arg("count") = 6, py::arg("time") = py::none(), py::arg("unloaded") = false,
      py::arg("method") = "auto", py::arg("loaded") = false);
  m.def("examples", []() {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& [name, text] : app::builtin_examples()) out.emplace_back(name, text);
    return out;
  });
  m.def(
      "cli_main",
      [](const std::vector<std::string>& argv) {
        std::vector<const char*> args;
        for (const auto& a : argv) args.push_back(a.c_str());
        py::scoped_ostream_redirect out_redirect(std::cout, py::module_::import("sys").attr("stdout"));
        py::scoped_ostream_redirect err_redirect(std::cerr, py::module_::import("sys").attr("stderr"));
        return app::run_cli(static_cast<int>(args.size()), args.data());
      },
      py::arg("argv"));
}
