#pragma once
// The section forces at both ends of every element at one recorded state ([output] forces
// = true; the CLI's <stem>-forces.csv, Python's result.element_forces).
//
// Axes: the element's co-rotated local axes at this state, e1 along the deformed chord from
// end 1 to end 2 and e2 = e1 turned +90 degrees (counter-clockwise). Sign convention: at
// each end, N, V, M are the force components along e1, e2 and the moment
// (counter-clockwise positive) that the part beyond the section (towards end 2 and on)
// exerts on the part before it. So N > 0 is tension, M > 0 where the section rotation grows
// along e1 (M = EI dtheta/ds in the small-strain limit: sagging, concave towards +e2), and
// V = -dM/ds along an element without a distributed load.
// With the element's end forces f1, f2 (the forces and moments the neighbouring parts exert
// on the element, in global axes) the end sections are
//   end 1:  (N1, V1, M1) = -(f1 . e1, f1 . e2, m1),   end 2:  (N2, V2, M2) = (f2 . e1, f2 . e2, m2),
// and at a node shared by two elements without a load the two sections carry the same force
// (e.g. N2, V2 of one element turned into the other's axes are its N1, V1; M2 = M1).
// The vectors keep their size from row to row, so recording allocates at the first row only.
#include <Eigen/Core>
#include <array>
#include <functional>

namespace slidebeam {

struct ElementForces2D {
  double time = 0.0;  ///< t [s], or the load factor of a static step
  Eigen::VectorXd N1, V1, M1, N2, V2, M2;  ///< [N], [N], [N m] per element, ends 1 and 2

  int elements() const noexcept { return static_cast<int>(N1.size()); }
  void resize(int n) {
    for (Eigen::VectorXd* v : {&N1, &V1, &M1, &N2, &V2, &M2}) v->resize(n);
  }
  /// Stores element e's sections (N1, V1, M1, N2, V2, M2); + 0.0 writes an unloaded
  /// section's -0 (a negated zero force) as 0.
  void set(int e, const std::array<double, 6>& s) {
    N1[e] = s[0] + 0.0;
    V1[e] = s[1] + 0.0;
    M1[e] = s[2] + 0.0;
    N2[e] = s[3] + 0.0;
    V2[e] = s[4] + 0.0;
    M2[e] = s[5] + 0.0;
  }
};

/// Receives the element forces of each recorded row, right after the row itself.
using ForcesObserver = std::function<void(const ElementForces2D&)>;

/// The end sections (N1, V1, M1, N2, V2, M2) of a two-node element from the forces its
/// neighbours exert on it at its ends: f1 = (fx, fy, m) at end 1, f2 at end 2 (global axes;
/// a truss passes m = 0), and the unit chord (c, s) from end 1 to end 2 (see the header).
inline std::array<double, 6> end_sections_from_end_forces(const Eigen::Vector3d& f1, const Eigen::Vector3d& f2, double c,
                                                          double s) {
  return {-(c * f1[0] + s * f1[1]), -(-s * f1[0] + c * f1[1]), -f1[2],  //
          c * f2[0] + s * f2[1], -s * f2[0] + c * f2[1], f2[2]};
}

}  // namespace slidebeam
