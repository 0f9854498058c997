// pybind11 bindings of the Galerkin modal model's Floquet analysis (modal/floquet.hpp):
// type conversion only. Long runs release the GIL. A failed Floquet analysis (AnalysisError)
// reaches Python as slidebeam.AnalysisError (module.cpp's translator).
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "slidebeam/modal/floquet.hpp"

namespace py = pybind11;
using namespace slidebeam;

namespace {

BeamSupport support_from(const std::string& s) {
  if (s == "cantilever") return BeamSupport::Cantilever;
  if (s == "clamped-clamped") return BeamSupport::ClampedClamped;
  throw InputError("support", "'" + s + "' is not allowed; choose 'cantilever' or 'clamped-clamped'");
}

FloquetSettings settings_from(int modes, const std::string& support, const std::string& damping, const std::vector<double>& zeta,
                              double rtol, double atol, double tolerance, bool convergence_check) {
  FloquetSettings s;
  s.modes = modes;
  s.support = support_from(support);
  if (damping == "none") s.damping.kind = ModalDamping::Kind::None;
  else if (damping == "constant") s.damping.kind = ModalDamping::Kind::Constant;
  else if (damping == "yuh-young") s.damping.kind = ModalDamping::Kind::YuhYoung;
  else throw InputError("damping", "'" + damping + "' is not allowed; choose 'none', 'constant' (with zeta) or 'yuh-young'");
  s.damping.zeta = zeta;
  for (double z : zeta) require_non_negative("zeta", z);
  if (s.damping.kind == ModalDamping::Kind::Constant && zeta.empty())
    throw InputError("zeta", "constant modal damping needs at least one zeta value");
  s.rtol = rtol;
  s.atol = atol;
  s.tolerance = tolerance;
  s.convergence_check = convergence_check;
  return s;
}

BeamProperties props(double E, double I, double rho, double A) { return {E, I, rho, A, 0.0}; }

}  // namespace

void bind_modal(py::module_& m) {
  m.def("first_natural_frequency",
        [](double E, double I, double rho, double A, double L0, const std::string& support) {
          return first_natural_frequency(props(E, I, rho, A), L0, support_from(support));
        },
        py::arg("E"), py::arg("I"), py::arg("rho"), py::arg("A"), py::arg("L0"), py::arg("support") = "cantilever");
  m.def(
      "floquet",
      [](double E, double I, double rho, double A, double L0, double a, double omega, int modes, const std::string& support,
         const std::string& damping, const std::vector<double>& zeta, double rtol, double atol, double tolerance,
         bool convergence_check) {
        const FloquetSettings s = settings_from(modes, support, damping, zeta, rtol, atol, tolerance, convergence_check);
        FloquetResult r;
        {
          py::gil_scoped_release release;
          r = floquet_periodic(props(E, I, rho, A), L0, a, omega, s);
        }
        py::dict out;
        out["monodromy"] = r.monodromy;
        out["multipliers"] = Eigen::VectorXcd(r.multipliers);
        out["spectral_radius"] = r.spectral_radius;
        out["stable"] = r.stable;
        out["determinant"] = r.determinant;
        out["liouville_determinant"] = r.liouville_determinant;
        out["period"] = r.period;
        out["period_tau"] = r.period_tau;
        out["convergence_change"] = r.convergence_change;
        out["steps"] = r.steps;
        return out;
      },
      py::arg("E"), py::arg("I"), py::arg("rho"), py::arg("A"), py::arg("L0"), py::arg("a"), py::arg("omega"), py::arg("modes") = 4,
      py::arg("support") = "cantilever", py::arg("damping") = "none", py::arg("zeta") = std::vector<double>{},
      py::arg("rtol") = FloquetSettings{}.rtol, py::arg("atol") = FloquetSettings{}.atol,
      py::arg("tolerance") = FloquetSettings{}.tolerance, py::arg("convergence_check") = false);
  m.def(
      "stability_chart",
      [](double E, double I, double rho, double A, double L0, const std::vector<double>& ratios, const std::vector<double>& amplitudes,
         int modes, const std::string& support, const std::string& damping, const std::vector<double>& zeta, double rtol, double atol) {
        const FloquetSettings s = settings_from(modes, support, damping, zeta, rtol, atol, 0.0, false);
        StabilityChartResult r;
        {
          py::gil_scoped_release release;
          r = run_stability_chart(props(E, I, rho, A), L0, ratios, amplitudes, s);
        }
        py::dict out;  // NaN at the points not computed when a Floquet analysis failed
        out["spectral_radius"] = r.spectral_radius;
        out["completed"] = r.completed;
        out["message"] = r.message;
        return out;
      },
      py::arg("E"), py::arg("I"), py::arg("rho"), py::arg("A"), py::arg("L0"), py::arg("omega_ratios"), py::arg("amplitudes"),
      py::arg("modes") = 4, py::arg("support") = "cantilever", py::arg("damping") = "none", py::arg("zeta") = std::vector<double>{},
      py::arg("rtol") = 1e-8, py::arg("atol") = 1e-10);
}
