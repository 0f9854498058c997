// pybind11 bindings of a Galerkin case as a first-order system (modal/galerkin_first_order.hpp),
// for outside integrators (slidebeam.galerkin): type conversion only. Parsing goes through the
// case layer (io/case_file.hpp), so the model is the one `slidebeam run` integrates.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>

#include "slidebeam/io/case_file.hpp"
#include "slidebeam/modal/galerkin_first_order.hpp"

namespace py = pybind11;
using namespace slidebeam;

namespace {

class GalerkinCaseModel {
 public:
  GalerkinCaseModel(const std::string& text, const std::string& source) {
    io::CaseSpec spec = io::parse_case(text, source);
    const auto* g = std::get_if<io::GalerkinCase>(&spec.model);
    if (!g) throw InputError("case", "'" + source + "' is not a Galerkin case (it has no [galerkin] table)");
    case_ = *g;
    beam_ = std::make_unique<GalerkinSlidingBeam>(case_.beam, case_.motion.motion, case_.options);
    system_ = std::make_unique<GalerkinFirstOrder>(*beam_);
    Eigen::VectorXd q0, qd0;
    io::galerkin_initial_state(case_, *beam_, q0, qd0);
    y0_.resize(2 * q0.size());
    y0_ << q0, qd0 * beam_->time_scale();  // dq/dtau -> dq/dt
  }
  Eigen::VectorXd rhs(double t, const Eigen::VectorXd& y) { return system_->rhs(t, y); }
  Eigen::MatrixXd jacobian(double t, const Eigen::VectorXd& y) { return system_->jacobian(t, y); }
  double tip_deflection(const Eigen::VectorXd& y) const {
    if (y.size() != y0_.size() && y.size() != y0_.size() / 2)
      throw InputError("y", "needs " + std::to_string(y0_.size()) + " entries ([q, dq/dt]) or " + std::to_string(y0_.size() / 2) + " (q)");
    return beam_->tip_deflection(y.head(y0_.size() / 2));
  }
  const io::GalerkinCase& spec() const { return case_; }
  const GalerkinSlidingBeam& beam() const { return *beam_; }
  const Eigen::VectorXd& y0() const { return y0_; }

 private:
  io::GalerkinCase case_;
  std::unique_ptr<GalerkinSlidingBeam> beam_;
  std::unique_ptr<GalerkinFirstOrder> system_;
  Eigen::VectorXd y0_;
};

}  // namespace

void bind_galerkin(py::module_& m) {
  py::class_<GalerkinCaseModel>(m, "GalerkinCaseModel")
      .def(py::init<const std::string&, const std::string&>(), py::arg("text"), py::arg("source") = "case")
      .def("rhs", &GalerkinCaseModel::rhs, py::arg("t"), py::arg("y"))
      .def("jacobian", &GalerkinCaseModel::jacobian, py::arg("t"), py::arg("y"))
      .def("tip_deflection", &GalerkinCaseModel::tip_deflection, py::arg("y"))
      .def_property_readonly("y0", &GalerkinCaseModel::y0)
      .def_property_readonly("modes", [](const GalerkinCaseModel& g) { return g.spec().options.modes; })
      .def_property_readonly("nonlinear", [](const GalerkinCaseModel& g) { return g.spec().options.model == GalerkinModel::Nonlinear; })
      .def_property_readonly("t_start", [](const GalerkinCaseModel& g) { return g.spec().run.t_start; })
      .def_property_readonly("t_end", [](const GalerkinCaseModel& g) { return g.spec().run.t_end; })
      .def_property_readonly("output_dt", [](const GalerkinCaseModel& g) { return g.spec().run.output_dt; })
      .def_property_readonly("rtol", [](const GalerkinCaseModel& g) { return g.spec().run.rtol; })
      .def_property_readonly("atol", [](const GalerkinCaseModel& g) { return g.spec().run.atol; })
      .def_property_readonly("time_scale", [](const GalerkinCaseModel& g) { return g.beam().time_scale(); })
      .def_property_readonly("L0", [](const GalerkinCaseModel& g) { return g.beam().L0(); });
}
