#pragma once
// The deformed shape at one recorded state: position, rotation and displacement of every
// node ([output] shape = true; the CLI's <stem>-shape.csv, Python's result.nodal).
//
//  * x, y: global position [m] of the node (for a sliding beam, of the material at the
//    mesh point s_k = k L(t)/n, placed by the channel's exit and angle).
//  * theta: rotation of the section from its undeformed orientation [rad]; a plane
//    rotation is the same in the channel and the global frame.
//  * u1, u2: the displacement DOFs [m]: global axes for frames, channel axes J1, J2 for
//    sliding beams (the tip node's are the tip_u1, tip_u2 columns).
//  * x1, x2 (sliding beams only, empty otherwise): position in the channel frame, x1
//    along J1 from the exit (x1 = s_k + u1, x2 = u2).
// The vectors keep their size from row to row, so recording allocates at the first row only.
#include <Eigen/Core>
#include <functional>

namespace slidebeam {

struct NodalShape2D {
  double time = 0.0;  ///< t [s], or the load factor of a static step
  Eigen::VectorXd x, y, theta, u1, u2;
  Eigen::VectorXd x1, x2;  ///< channel frame (sliding beams); empty for frames

  int nodes() const noexcept { return static_cast<int>(x.size()); }
  bool in_channel() const noexcept { return x1.size() > 0; }
  void resize(int n, bool channel) {
    for (Eigen::VectorXd* v : {&x, &y, &theta, &u1, &u2}) v->resize(n);
    x1.resize(channel ? n : 0);
    x2.resize(channel ? n : 0);
  }
};

/// Receives the shape of each recorded row, right after the row itself.
using ShapeObserver = std::function<void(const NodalShape2D&)>;

}  // namespace slidebeam
