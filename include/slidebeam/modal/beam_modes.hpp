#pragma once
// Orthonormal eigenfunctions of the stationary uniform Euler-Bernoulli beam on
// S in [0, 1], the comparison functions of the Galerkin models (chapter 4):
//   cantilever (4.1.30):  phi = cos bS - cosh bS - s (sin bS - sinh bS),
//                         s = (cos b + cosh b)/(sin b + sinh b),  1 + cos b cosh b = 0 (4.1.31)
//   clamped-clamped (4.2.22): phi = cosh bS - cos bS - s (sinh bS - sin bS),
//                         s = (cos b - cosh b)/(sin b - sinh b),  cos b cosh b = 1 (4.2.23)
// Both are normalized to int_0^1 phi_i phi_j dS = delta_ij.
//
// Stable evaluation. The printed form subtracts cosh bS and s sinh bS, both ~ e^b / 2,
// to get an O(1) result: at b ~ 20 (6th-7th mode) all 16 digits cancel. Writing
//   cosh z - s sinh z = (1 - s)/2 e^z + (1 + s)/2 e^-z
// and evaluating (1 - s) e^b / 2 in closed form without cancellation (sinh b - cosh b = -e^-b):
//   cantilever: (1 - s) e^b / 2 = (sin b - cos b - e^-b) / (1 - e^-2b + 2 sin b e^-b)
//   clamped:    (1 - s) e^b / 2 = (cos b - sin b - e^-b) / (1 - e^-2b - 2 sin b e^-b)
// every mode becomes
//   phi(S) = c1 cos bS + c2 sin bS + c3 e^{b (S - 1)} + c4 e^{-b S}
// with O(1) coefficients and O(1) exponentials, and the k-th derivative is
//   phi^(k)(S) = b^k [c1 cos(bS + k pi/2) + c2 sin(bS + k pi/2) + c3 e^{b(S-1)} + (-1)^k c4 e^{-bS}],
// accurate to a few ulps of b^k for every mode number.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "slidebeam/base/error.hpp"

namespace slidebeam {

enum class BeamSupport { Cantilever, ClampedClamped };

inline const char* to_string(BeamSupport s) { return s == BeamSupport::Cantilever ? "cantilever" : "clamped-clamped"; }

/// i-th root (i = 1, 2, ...) of 1 + cos b cosh b = 0 (cantilever) or cos b cosh b = 1
/// (clamped-clamped, nonzero roots), solved as cos b = -/+ sech b by Newton from the
/// asymptotic value (2i - 1) pi/2 resp. (2i + 1) pi/2 (the sech form has no overflow).
inline double beam_eigenvalue(BeamSupport support, int i) {
  if (i < 1 || i > 200) throw InputError("modal.mode", "mode number must be in 1..200, got " + std::to_string(i));
  constexpr double pi = 3.14159265358979323846264338327950288;
  const double sign = support == BeamSupport::Cantilever ? 1.0 : -1.0;  // cos b + sign sech b = 0
  double b = support == BeamSupport::Cantilever ? (2 * i - 1) * pi / 2 : (2 * i + 1) * pi / 2;
  if (support == BeamSupport::Cantilever && i == 1) b = 1.875;
  if (support == BeamSupport::ClampedClamped && i == 1) b = 4.73;
  for (int it = 0; it < 50; ++it) {
    const double sech = 1.0 / std::cosh(b);
    const double f = std::cos(b) + sign * sech;
    const double df = -std::sin(b) - sign * sech * std::tanh(b);
    const double db = f / df;
    b -= db;
    if (std::abs(db) < 1e-16 * b) break;
  }
  return b;
}

/// The first N orthonormal modes of one support type with derivatives up to order 5.
class BeamModes {
 public:
  static constexpr int max_derivative = 5;

  BeamModes(BeamSupport support, int N) : support_(support), n_(N) {
    if (N < 1 || N > 60) throw InputError("modal.modes", "the number of modes must be in 1..60, got " + std::to_string(N));
    beta_.resize(N);
    c_.resize(N);
    for (int i = 0; i < N; ++i) {
      const double b = beam_eigenvalue(support, i + 1);
      beta_[i] = b;
      const double e = std::exp(-b), sb = std::sin(b), cb = std::cos(b);
      std::array<double, 4> c{};
      if (support == BeamSupport::Cantilever) {
        const double s = (cb + std::cosh(b)) / (sb + std::sinh(b));  // -> 1, no cancellation here
        const double half_one_minus_s_eb = (sb - cb - e) / (1.0 - e * e + 2.0 * sb * e);
        // phi = cos - s sin - [(1-s)/2 e^z + (1+s)/2 e^-z]
        c = {1.0, -s, -half_one_minus_s_eb, -0.5 * (1.0 + s)};
      } else {
        const double s = (cb - std::cosh(b)) / (sb - std::sinh(b));
        const double half_one_minus_s_eb = (cb - sb - e) / (1.0 - e * e - 2.0 * sb * e);
        // phi = [(1-s)/2 e^z + (1+s)/2 e^-z] - cos + s sin
        c = {-1.0, s, half_one_minus_s_eb, 0.5 * (1.0 + s)};
      }
      c_[i] = c;
    }
  }

  int size() const noexcept { return n_; }
  BeamSupport support() const noexcept { return support_; }
  /// beta_i of mode i (0-based).
  double beta(int i) const { return beta_.at(i); }
  /// Dimensionless circular frequency beta_i^2 (frequency = beta_i^2 sqrt(EI/(rho A L^4))).
  double frequency(int i) const { return beta_.at(i) * beta_.at(i); }

  /// d^k phi_i / dS^k at S (i 0-based, 0 <= k <= 5).
  double value(int i, int k, double S) const {
    const double b = beta_[i];
    const auto& c = c_[i];
    const double x = b * S;
    // cos(x + k pi/2), sin(x + k pi/2) by quarter turns (exact, no argument rounding).
    const double cx = std::cos(x), sx = std::sin(x);
    double ck, sk;
    switch (k & 3) {
      case 0: ck = cx, sk = sx; break;
      case 1: ck = -sx, sk = cx; break;
      case 2: ck = -cx, sk = -sx; break;
      default: ck = sx, sk = -cx; break;
    }
    const double ep = std::exp(b * (S - 1.0)), em = std::exp(-x);
    const double r = c[0] * ck + c[1] * sk + c[2] * ep + ((k & 1) ? -c[3] : c[3]) * em;
    return std::pow(b, k) * r;
  }

  /// out(i, k) = d^k phi_i / dS^k at S for k = 0..kmax (out must be N x (kmax + 1)).
  template <class Derived>
  void evaluate(double S, int kmax, Eigen::MatrixBase<Derived>& out) const {
    for (int i = 0; i < n_; ++i) {
      const double b = beta_[i];
      const auto& c = c_[i];
      const double x = b * S, cx = std::cos(x), sx = std::sin(x);
      const double ep = c[2] * std::exp(b * (S - 1.0)), em = c[3] * std::exp(-x);
      double bk = 1.0;
      for (int k = 0; k <= kmax; ++k) {
        double ck, sk;
        switch (k & 3) {
          case 0: ck = cx, sk = sx; break;
          case 1: ck = -sx, sk = cx; break;
          case 2: ck = -cx, sk = -sx; break;
          default: ck = sx, sk = -cx; break;
        }
        out(i, k) = bk * (c[0] * ck + c[1] * sk + ep + ((k & 1) ? -em : em));
        bk *= b;
      }
    }
  }

  /// The textbook form (4.1.30)/(4.2.22) evaluated literally in double precision, kept
  /// only to demonstrate (in tests) the cancellation the stable form avoids.
  double value_textbook(int i, double S) const {
    const double b = beta_[i], x = b * S;
    if (support_ == BeamSupport::Cantilever) {
      const double s = (std::cos(b) + std::cosh(b)) / (std::sin(b) + std::sinh(b));
      return std::cos(x) - std::cosh(x) - s * (std::sin(x) - std::sinh(x));
    }
    const double s = (std::cos(b) - std::cosh(b)) / (std::sin(b) - std::sinh(b));
    return std::cosh(x) - std::cos(x) - s * (std::sinh(x) - std::sin(x));
  }

 private:
  BeamSupport support_;
  int n_;
  std::vector<double> beta_;
  std::vector<std::array<double, 4>> c_;
};

}  // namespace slidebeam
