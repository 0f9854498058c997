// pybind11 module slidebeam._core: type conversion only, no physics. Long runs release
// the GIL. C++ InputError -> slidebeam.InputError (a ValueError).
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/iostream.h>
#include <pybind11/stl.h>

#include "cli.hpp"
#include "slidebeam/core/beam_system.hpp"
#include "slidebeam/io/case_runner.hpp"
#include "slidebeam/solvers/static_analysis.hpp"

namespace py = pybind11;
using namespace slidebeam;

namespace {

StrainMeasure measure_from(const std::string& name) {
  if (name == "cgsm" || name == "CGSM") return StrainMeasure::GreenLagrange;
  if (name == "cesm" || name == "CESM") return StrainMeasure::Engineering;
  throw InputError("formulation", "'" + name + "' is not allowed; choose 'cgsm' or 'cesm'");
}

int dof_from(const py::object& d) {
  if (py::isinstance<py::str>(d)) {
    const std::string s = d.cast<std::string>();
    if (s == "u1") return U1;
    if (s == "u2") return U2;
    if (s == "theta") return THETA;
    throw InputError("dof", "unknown DOF '" + s + "'" + did_you_mean(s, {"u1", "u2", "theta"}) + "; use 'u1', 'u2', 'theta'");
  }
  return d.cast<int>();
}

py::array_t<double> rows_to_array(const std::vector<std::vector<double>>& rows, std::size_t ncols) {
  py::array_t<double> a({rows.size(), ncols});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < ncols; ++j) m(i, j) = rows[i][j];
  return a;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "slidebeam native core (use the 'slidebeam' package)";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<AnalysisError>(m, "NativeAnalysisError", PyExc_RuntimeError);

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
           [](Model2D& self, int n1, int n2, const BeamSection2D& s, const std::string& f) { return self.add_beam(n1, n2, s, measure_from(f)); },
           py::arg("node1"), py::arg("node2"), py::arg("section"), py::arg("formulation") = "cgsm")
      .def("add_straight_beam",
           [](Model2D& self, const Eigen::Vector2d& a, const Eigen::Vector2d& b, int n, const BeamSection2D& s, const std::string& f) {
             return self.add_straight_beam(a, b, n, s, measure_from(f));
           },
           py::arg("start"), py::arg("end"), py::arg("elements"), py::arg("section"), py::arg("formulation") = "cgsm")
      .def("fix", [](Model2D& self, int node, const py::object& dof) { self.fix(node, dof_from(dof)); }, py::arg("node"), py::arg("dof"))
      .def("clamp", &Model2D::clamp, py::arg("node"))
      .def("add_load",
           [](Model2D& self, int node, double fx, double fy, double moment) {
             if (fx != 0.0 || !std::isfinite(fx)) self.add_load(node, U1, fx);
             if (fy != 0.0 || !std::isfinite(fy)) self.add_load(node, U2, fy);
             if (moment != 0.0 || !std::isfinite(moment)) self.add_load(node, THETA, moment);
           },
           py::arg("node"), py::arg("fx") = 0.0, py::arg("fy") = 0.0, py::arg("moment") = 0.0)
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
         double residual_tolerance, int max_iterations, int max_cutbacks) {
        StaticSettings s;
        s.increments = increments;
        s.final_load_factor = load_factor;
        if (newton != "full" && newton != "modified")
          throw InputError("newton", "'" + newton + "' is not allowed; choose 'full' or 'modified'");
        s.newton.method = newton == "full" ? NewtonMethod::Full : NewtonMethod::Modified;
        s.newton.energy_tolerance = energy_tolerance;
        s.newton.residual_tolerance = residual_tolerance;
        s.newton.max_iterations = max_iterations > 0 ? max_iterations : (newton == "full" ? 30 : 1000);
        s.max_cutbacks = max_cutbacks;
        validate(s);
        BeamSystem2D system(model);
        double load_norm = 0.0;
        for (const auto& l : model.loads()) load_norm += l.value * l.value;
        load_norm = std::sqrt(load_norm);
        StaticResult r;
        {
          py::gil_scoped_release release;
          r = solve_static(system, s, {}, [&](double l) { return std::abs(l) * load_norm; });
        }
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
        out["message"] = r.message;
        return out;
      },
      py::arg("model"), py::arg("increments") = 10, py::arg("load_factor") = 1.0, py::arg("newton") = "full",
      py::arg("energy_tolerance") = NewtonSettings{}.energy_tolerance, py::arg("residual_tolerance") = NewtonSettings{}.residual_tolerance,
      py::arg("max_iterations") = 0, py::arg("max_cutbacks") = 0);

  m.def(
      "run_case_text",
      [](const std::string& text, const std::string& source) {
        const io::CaseSpec c = io::parse_case(text, source);
        io::RunOutcome r;
        {
          py::gil_scoped_release release;
          r = io::run_case(c);
        }
        return py::make_tuple(r.table.columns, rows_to_array(r.table.rows, r.table.columns.size()), r.completed, r.message);
      },
      py::arg("text"), py::arg("source") = "case");
  m.def(
      "validate_case_text",
      [](const std::string& text, const std::string& source) {
        const io::CaseSpec c = io::parse_case(text, source);
        BeamSystem2D system(io::build_model(c));
        return system.size();
      },
      py::arg("text"), py::arg("source") = "case");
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
