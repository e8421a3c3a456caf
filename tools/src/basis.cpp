#include "pathrail/tools/basis.hpp"

#include <cmath>
#include <utility>

namespace pathrail {

Mat4 bezier_basis() noexcept {
  return {{{1, 0, 0, 0}, {-3, 3, 0, 0}, {3, -6, 3, 0}, {-1, 3, -3, 1}}};
}

Mat4 hermite_basis() noexcept {
  // Columns p0, p3, r0, r3: h00 = 1 - 3u^2 + 2u^3, h01 = 3u^2 - 2u^3, h10 = u - 2u^2 + u^3,
  // h11 = -u^2 + u^3.
  return {{{1, 0, 0, 0}, {0, 0, 1, 0}, {-3, 3, -2, -1}, {2, -2, 1, 1}}};
}

Mat4 catmull_rom_basis(double s) noexcept {
  return {{{0, 1, 0, 0},
           {-s, 0, s, 0},
           {2 * s, s - 3, 3 - 2 * s, -s},
           {-s, 2 - s, s - 2, s}}};
}

Mat4 bspline_basis() noexcept {
  const double k = 1.0 / 6.0;
  return {{{1 * k, 4 * k, 1 * k, 0},
           {-3 * k, 0, 3 * k, 0},
           {3 * k, -6 * k, 3 * k, 0},
           {-1 * k, 3 * k, -3 * k, 1 * k}}};
}

Mat4 power_basis() noexcept {
  return {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
}

Mat4 multiply(const Mat4& a, const Mat4& b) noexcept {
  Mat4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double sum = 0.0;
      for (int k = 0; k < 4; ++k) sum += a[i][k] * b[k][j];
      r[i][j] = sum;
    }
  return r;
}

namespace {

// Matrices are inverted and multiplied in long double (80-bit on x86-64) and rounded to double once
// at the end, so results that are representable in double, like the small-integer conversion
// matrices of the notes, come out exact instead of a few ulps off.
using Wide = long double;
using WideMat4 = std::array<std::array<Wide, 4>, 4>;

WideMat4 widen(const Mat4& m) {
  WideMat4 w{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) w[r][c] = m[r][c];
  return w;
}

// Rounds to double. Entries below 1e-17 of the largest are long-double rounding residue of an
// exact zero (x86-64 long double keeps about 1e-19 relative), so they become exactly 0.
Mat4 narrow(const WideMat4& w) {
  Wide largest = 0.0L;
  for (const auto& row : w)
    for (Wide v : row) largest = std::fmax(largest, std::fabs(v));
  Mat4 m{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      m[r][c] = std::fabs(w[r][c]) < 1e-17L * largest ? 0.0 : static_cast<double>(w[r][c]);
  return m;
}

WideMat4 multiply_wide(const WideMat4& a, const WideMat4& b) {
  WideMat4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      Wide sum = 0.0L;
      for (int k = 0; k < 4; ++k) sum += a[i][k] * b[k][j];
      r[i][j] = sum;
    }
  return r;
}

// Gauss-Jordan with partial pivoting; false when a pivot falls below 1e-14 of the largest entry.
bool invert_wide(const WideMat4& m, WideMat4* out) {
  WideMat4 a = m;
  WideMat4 inv{};
  for (int i = 0; i < 4; ++i) inv[i][i] = 1.0L;
  Wide largest = 0.0L;
  for (const auto& row : m)
    for (Wide v : row) largest = std::fmax(largest, std::fabs(v));
  if (!(largest > 0.0L)) return false;
  for (int col = 0; col < 4; ++col) {
    int pivot = col;
    for (int r = col + 1; r < 4; ++r)
      if (std::fabs(a[r][col]) > std::fabs(a[pivot][col])) pivot = r;
    if (std::fabs(a[pivot][col]) < 1e-14L * largest) return false;
    std::swap(a[pivot], a[col]);
    std::swap(inv[pivot], inv[col]);
    const Wide scale = 1.0L / a[col][col];
    for (int c = 0; c < 4; ++c) {
      a[col][c] *= scale;
      inv[col][c] *= scale;
    }
    for (int r = 0; r < 4; ++r) {
      if (r == col) continue;
      const Wide f = a[r][col];
      if (f == 0.0L) continue;
      for (int c = 0; c < 4; ++c) {
        a[r][c] -= f * a[col][c];
        inv[r][c] -= f * inv[col][c];
      }
    }
  }
  *out = inv;
  return true;
}

}  // namespace

bool invert(const Mat4& m, Mat4* out) noexcept {
  WideMat4 inv;
  if (!invert_wide(widen(m), &inv)) return false;
  *out = narrow(inv);
  return true;
}

Geometry4 apply(const Mat4& m, const Geometry4& g) noexcept {
  Geometry4 r{};
  for (int i = 0; i < 4; ++i) {
    glm::dvec3 sum(0.0);
    for (int k = 0; k < 4; ++k) sum += m[i][k] * g[k];
    r[i] = sum;
  }
  return r;
}

bool conversion_matrix(const Mat4& from, const Mat4& to, Mat4* out) noexcept {
  WideMat4 to_inverse;
  if (!invert_wide(widen(to), &to_inverse)) return false;
  *out = narrow(multiply_wide(to_inverse, widen(from)));
  return true;
}

bool convert_geometry(const Mat4& from, const Mat4& to, const Geometry4& g, Geometry4* out) noexcept {
  Mat4 c;
  if (!conversion_matrix(from, to, &c)) return false;
  *out = apply(c, g);
  return true;
}

glm::dvec3 evaluate_basis(const Mat4& m, const Geometry4& g, double u) noexcept {
  const Geometry4 c = apply(m, g);  // power-basis coefficients
  return c[0] + u * (c[1] + u * (c[2] + u * c[3]));
}

}  // namespace pathrail
