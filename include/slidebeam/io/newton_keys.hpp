#pragma once
// [analysis] energy_residual: which residual the Newton energy test (2.1.35) multiplies the
// increment with, shared by every case kind (static, dynamic, [frame3d], [sliding]).
//   "current" (default): R(x_k), the residual the increment was solved from;
//   "updated": R(x_k + dx_k), as OpenSees' EnergyIncr test (NewtonSettings::energy_residual).
#include <string>

#include "slidebeam/io/toml_reader.hpp"
#include "slidebeam/solvers/newton.hpp"

namespace slidebeam::io {

inline EnergyResidual read_energy_residual(const TableReader& a) {
  return a.choice("energy_residual", {"current", "updated"}, std::string("current")) == "updated" ? EnergyResidual::Updated
                                                                                                 : EnergyResidual::Current;
}

}  // namespace slidebeam::io
