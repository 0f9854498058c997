#pragma once
// [analysis] newton and energy_residual, shared by every case kind (static, dynamic,
// [frame3d], [sliding]). energy_residual: which residual the Newton energy test (2.1.35)
// multiplies the increment with:
//   "current" (default): R(x_k), the residual the increment was solved from;
//   "updated": R(x_k + dx_k), as OpenSees' EnergyIncr test (NewtonSettings::energy_residual).
#include <string>

#include "slidebeam/io/toml_reader.hpp"
#include "slidebeam/solvers/newton.hpp"

namespace slidebeam::io {

/// [analysis] newton = "full" (default) | "modified" (the tangent of the step's start).
inline NewtonMethod read_newton_method(const TableReader& a) {
  return a.choice("newton", {"full", "modified"}, std::string("full")) == "full" ? NewtonMethod::Full : NewtonMethod::Modified;
}

/// [analysis] line_search = false (default) | true: the energy line search of
/// NewtonSettings::line_search, which keeps Newton's first iterates from diverging on fine
/// meshes (the 16 000-element tip-load cantilever: docs/reliability.md).
inline bool read_line_search(const TableReader& a) { return a.boolean("line_search", false); }

inline EnergyResidual read_energy_residual(const TableReader& a) {
  return a.choice("energy_residual", {"current", "updated"}, std::string("current")) == "updated" ? EnergyResidual::Updated
                                                                                                 : EnergyResidual::Current;
}

}  // namespace slidebeam::io
