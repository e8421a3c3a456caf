// Cubic basis matrices in the power basis (1 u u^2 u^3), as the notes give them:
// p(u) = (1 u u^2 u^3) M G, where G holds the four geometry entries of a segment (control points,
// or points and tangents). Conversion between two bases is G2 = M2^-1 M1 G1 (exact to rounding).
#pragma once

#include <array>

#include <glm/vec3.hpp>

namespace pathrail {

/// A 4x4 matrix, row-major: m[row][column]. Row k holds the coefficients of u^k.
using Mat4 = std::array<std::array<double, 4>, 4>;
/// The geometry of one segment: four points or vectors, in the order the basis expects.
using Geometry4 = std::array<glm::dvec3, 4>;

/// Bézier: G = (p0, p1, p2, p3).
Mat4 bezier_basis() noexcept;
/// Hermite: G = (p0, p3, r0, r3), i.e. start point, end point, start tangent, end tangent.
Mat4 hermite_basis() noexcept;
/// Catmull-Rom with tension s: G = (p[i-3], p[i-2], p[i-1], p[i]); the segment runs from p[i-2] to
/// p[i-1] with tangents s (p[i-1] - p[i-3]) and s (p[i] - p[i-2]). s = 1/2 is the standard matrix.
/// Singular at s = 0 (every point but p[i-2], p[i-1] drops out): it cannot be the target of a
/// conversion there, and its inverse's condition number grows like 1/s as s -> 0.
Mat4 catmull_rom_basis(double s) noexcept;
/// Uniform cubic B-spline: G = (p[i-3], p[i-2], p[i-1], p[i]).
Mat4 bspline_basis() noexcept;
/// The power basis itself (identity): G = (c0, c1, c2, c3) with p(u) = c0 + c1 u + c2 u^2 + c3 u^3.
Mat4 power_basis() noexcept;

Mat4 multiply(const Mat4& a, const Mat4& b) noexcept;
/// Inverse by Gauss-Jordan elimination with partial pivoting, in long double and rounded once (so
/// inverses representable in double come out exact; residue below 1e-17 of the largest entry is
/// taken as an exact zero). Returns false (and leaves `out`
/// unspecified) when the matrix is singular to working precision (a pivot below 1e-14 of the
/// largest entry).
bool invert(const Mat4& m, Mat4* out) noexcept;
/// M applied to a geometry: (M G)_r = sum_c m[r][c] G_c.
Geometry4 apply(const Mat4& m, const Geometry4& g) noexcept;

/// The matrix that turns a geometry in basis `from` into one in basis `to`: to^-1 from.
/// False when `to` is singular.
bool conversion_matrix(const Mat4& from, const Mat4& to, Mat4* out) noexcept;
/// G2 = M2^-1 M1 G1: the same curve in basis `to`. False when `to` is singular.
bool convert_geometry(const Mat4& from, const Mat4& to, const Geometry4& g, Geometry4* out) noexcept;

/// Position (1 u u^2 u^3) M G at u.
glm::dvec3 evaluate_basis(const Mat4& m, const Geometry4& g, double u) noexcept;

}  // namespace pathrail
