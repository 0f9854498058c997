#pragma once
// Contractions of flat four-index tensors T(i,j,k,l) (strides 1, N, N^2, N^3) with
// vectors, the kernels of the cubic Galerkin terms (4.2.16). No allocation.
#include <array>

namespace slidebeam {
namespace modal_detail {

/// out[r] += alpha * sum T(.., r at slot `free`, ..) x_a y_b z_c, the other slots in
/// increasing order taking x, y, z.
inline void contract3(const double* T, int N, int free, const double* x, const double* y, const double* z, double alpha,
                      double* out) {
  const long st[4] = {1, N, static_cast<long>(N) * N, static_cast<long>(N) * N * N};
  std::array<int, 3> o{};
  for (int s = 0, k = 0; s < 4; ++s)
    if (s != free) o[k++] = s;
  const long sf = st[free], s1 = st[o[0]], s2 = st[o[1]], s3 = st[o[2]];
  for (int r = 0; r < N; ++r) {
    double acc = 0.0;
    for (int a = 0; a < N; ++a) {
      double acc_b = 0.0;
      for (int b = 0; b < N; ++b) {
        const double* p = T + r * sf + a * s1 + b * s2;
        double acc_c = 0.0;
        for (int c = 0; c < N; ++c) acc_c += p[c * s3] * z[c];
        acc_b += acc_c * y[b];
      }
      acc += acc_b * x[a];
    }
    out[r] += alpha * acc;
  }
}

/// J(r, c) += alpha * sum T(.., r at slot `row`, c at slot `col`, ..) x_a y_b (column-major J).
inline void contract2(const double* T, int N, int row, int col, const double* x, const double* y, double alpha, double* J) {
  const long st[4] = {1, N, static_cast<long>(N) * N, static_cast<long>(N) * N * N};
  std::array<int, 2> o{};
  for (int s = 0, k = 0; s < 4; ++s)
    if (s != row && s != col) o[k++] = s;
  const long sr = st[row], sc = st[col], s1 = st[o[0]], s2 = st[o[1]];
  for (int c = 0; c < N; ++c)
    for (int r = 0; r < N; ++r) {
      const double* p = T + r * sr + c * sc;
      double acc = 0.0;
      for (int a = 0; a < N; ++a) {
        double acc_b = 0.0;
        for (int b = 0; b < N; ++b) acc_b += p[a * s1 + b * s2] * y[b];
        acc += acc_b * x[a];
      }
      J[r + static_cast<long>(N) * c] += alpha * acc;
    }
}

}  // namespace modal_detail
}  // namespace slidebeam
