// Doctest helpers for engines that test their own cutscenes and cameras with pathrail (and that
// pathrail's own tests use): approximate checks for vectors, quaternions (q equals -q) and whole
// transforms, and a comparison of golden-frame tables (the CSV or JSON of `pathrail sample`) that
// names the first frame and column that differ, as `pathrail compare` does.
//
// Header-only; include it after <doctest/doctest.h> in a test that links doctest. Not part of the
// runtime library and not needed by it.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "pathrail/core/transform.hpp"

namespace pathrail::testing {

/// Largest componentwise |a - b|.
inline double max_abs_difference(const glm::dvec3& a, const glm::dvec3& b) {
  return std::fmax(std::fabs(a.x - b.x), std::fmax(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
}

/// Largest componentwise difference of two quaternions as rotations: min over q and -q.
inline double quaternion_difference(const glm::dquat& a, const glm::dquat& b) {
  const double same = std::fmax(std::fmax(std::fabs(a.x - b.x), std::fabs(a.y - b.y)),
                                std::fmax(std::fabs(a.z - b.z), std::fabs(a.w - b.w)));
  const double flip = std::fmax(std::fmax(std::fabs(a.x + b.x), std::fabs(a.y + b.y)),
                                std::fmax(std::fabs(a.z + b.z), std::fabs(a.w + b.w)));
  return std::fmin(same, flip);
}

inline std::string to_string(const glm::dvec3& v) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}
inline std::string to_string(const glm::dquat& q) {
  std::ostringstream s;
  s.precision(17);
  s << "(x " << q.x << ", y " << q.y << ", z " << q.z << ", w " << q.w << ")";
  return s.str();
}

/// The result of comparing two frame tables.
struct FrameTableDifference {
  bool equal = true;       ///< Equal within the tolerance (quaternion columns up to sign).
  std::size_t frame = 0;   ///< Row index of the first difference (when !equal).
  std::string column;      ///< Its column name, or "" for a shape difference (columns, row count).
  std::string message;     ///< One line, e.g. "frame 7, column py: 1.5 vs 1.501".
};

/// Parses a table: CSV with one header row, or {"columns": [...], "rows": [[...], ...]} JSON (a
/// minimal reader for what `pathrail sample` writes). Returns false on malformed text.
inline bool parse_frame_table(const std::string& text, std::vector<std::string>* columns,
                              std::vector<std::vector<double>>* rows) {
  columns->clear();
  rows->clear();
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return false;
  if (text[first] == '{') {
    // JSON: take the strings of "columns" and the numbers of each row of "rows".
    const std::size_t c = text.find("\"columns\"");
    const std::size_t r = text.find("\"rows\"");
    if (c == std::string::npos || r == std::string::npos) return false;
    std::size_t i = text.find('[', c);
    const std::size_t end = text.find(']', i);
    while (i < end) {
      const std::size_t q0 = text.find('"', i);
      if (q0 == std::string::npos || q0 > end) break;
      const std::size_t q1 = text.find('"', q0 + 1);
      columns->push_back(text.substr(q0 + 1, q1 - q0 - 1));
      i = q1 + 1;
    }
    i = text.find('[', r) + 1;
    while (true) {
      const std::size_t open = text.find('[', i), close_all = text.find(']', i);
      if (open == std::string::npos || close_all < open) break;
      const std::size_t close = text.find(']', open);
      std::vector<double> row;
      std::istringstream cells(text.substr(open + 1, close - open - 1));
      std::string cell;
      while (std::getline(cells, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
      rows->push_back(row);
      i = close + 1;
    }
    return !columns->empty();
  }
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::istringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (columns->empty()) {
      *columns = cells;
      continue;
    }
    std::vector<double> row;
    for (const std::string& x : cells) {
      char* stop = nullptr;
      row.push_back(std::strtod(x.c_str(), &stop));
      if (stop == x.c_str()) return false;
    }
    rows->push_back(row);
  }
  return !columns->empty();
}

/// Compares two frame tables (text) within an absolute tolerance per value; the columns qx, qy, qz,
/// qw count as one quaternion, equal to its negation.
inline FrameTableDifference compare_frame_tables(const std::string& a_text, const std::string& b_text, double tolerance) {
  FrameTableDifference d;
  std::vector<std::string> ca, cb;
  std::vector<std::vector<double>> ra, rb;
  if (!parse_frame_table(a_text, &ca, &ra) || !parse_frame_table(b_text, &cb, &rb)) {
    d.equal = false;
    d.message = "a table could not be read";
    return d;
  }
  if (ca != cb) {
    d.equal = false;
    d.message = "the columns differ";
    return d;
  }
  int qx = -1;
  for (std::size_t c = 0; c + 3 < ca.size(); ++c)
    if (ca[c] == "qx" && ca[c + 1] == "qy" && ca[c + 2] == "qz" && ca[c + 3] == "qw") qx = static_cast<int>(c);
  const std::size_t n = ra.size() < rb.size() ? ra.size() : rb.size();
  for (std::size_t r = 0; r < n; ++r) {
    if (ra[r].size() != ca.size() || rb[r].size() != ca.size()) {
      d.equal = false;
      d.frame = r;
      d.message = "frame " + std::to_string(r) + ": wrong number of values";
      return d;
    }
    // Compare the quaternion with whichever of q and -q is closer.
    bool flip = false;
    if (qx >= 0) {
      double same = 0.0, negated = 0.0;
      for (std::size_t k = static_cast<std::size_t>(qx); k < static_cast<std::size_t>(qx) + 4; ++k) {
        same = std::fmax(same, std::fabs(ra[r][k] - rb[r][k]));
        negated = std::fmax(negated, std::fabs(ra[r][k] + rb[r][k]));
      }
      flip = negated < same;
    }
    for (std::size_t c = 0; c < ca.size(); ++c) {
      const bool quat = qx >= 0 && c >= static_cast<std::size_t>(qx) && c < static_cast<std::size_t>(qx) + 4;
      const double va = ra[r][c], vb = quat && flip ? -rb[r][c] : rb[r][c];
      if (!(std::fabs(va - vb) <= tolerance) && va != vb) {
        std::ostringstream m;
        m.precision(17);
        m << "frame " << r << ", column " << ca[c] << ": " << va << " vs " << vb;
        d.equal = false;
        d.frame = r;
        d.column = ca[c];
        d.message = m.str();
        return d;
      }
    }
  }
  if (ra.size() != rb.size()) {
    d.equal = false;
    d.frame = n;
    d.message = "the tables have " + std::to_string(ra.size()) + " and " + std::to_string(rb.size()) + " frames";
  }
  return d;
}

}  // namespace pathrail::testing

/// |a - b| <= tol componentwise for glm::dvec3, printing both on failure.
#define PATHRAIL_CHECK_VEC3_NEAR(a, b, tol)                                                              \
  do {                                                                                                   \
    const glm::dvec3 pathrail_a_ = (a), pathrail_b_ = (b);                                               \
    INFO("a = ", ::pathrail::testing::to_string(pathrail_a_), ", b = ", ::pathrail::testing::to_string(pathrail_b_)); \
    CHECK(::pathrail::testing::max_abs_difference(pathrail_a_, pathrail_b_) <= (tol));                   \
  } while (false)

/// The same rotation within tol per component (q and -q are equal).
#define CHECK_QUAT_NEAR(a, b, tol)                                                                       \
  do {                                                                                                   \
    const glm::dquat pathrail_qa_ = (a), pathrail_qb_ = (b);                                             \
    INFO("a = ", ::pathrail::testing::to_string(pathrail_qa_), ", b = ", ::pathrail::testing::to_string(pathrail_qb_)); \
    CHECK(::pathrail::testing::quaternion_difference(pathrail_qa_, pathrail_qb_) <= (tol));              \
  } while (false)

/// Transforms equal within a position tolerance (world units), a rotation tolerance (per quaternion
/// component, up to sign) and a scale tolerance.
#define CHECK_TRANSFORM_NEAR(a, b, position_tol, rotation_tol, scale_tol)                               \
  do {                                                                                                   \
    const ::pathrail::Transform pathrail_ta_ = (a), pathrail_tb_ = (b);                                  \
    PATHRAIL_CHECK_VEC3_NEAR(pathrail_ta_.position, pathrail_tb_.position, position_tol);               \
    CHECK_QUAT_NEAR(pathrail_ta_.rotation, pathrail_tb_.rotation, rotation_tol);                         \
    PATHRAIL_CHECK_VEC3_NEAR(pathrail_ta_.scale, pathrail_tb_.scale, scale_tol);                         \
  } while (false)

/// Frame tables (CSV or JSON text of `pathrail sample`) equal within tol; prints the first difference.
#define CHECK_FRAMES_MATCH(actual_text, golden_text, tol)                                                \
  do {                                                                                                   \
    const ::pathrail::testing::FrameTableDifference pathrail_d_ =                                        \
        ::pathrail::testing::compare_frame_tables((actual_text), (golden_text), (tol));                  \
    INFO(pathrail_d_.message);                                                                           \
    CHECK(pathrail_d_.equal);                                                                            \
  } while (false)
