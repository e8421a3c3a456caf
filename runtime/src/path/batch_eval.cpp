#include "pathrail/path/batch_eval.hpp"

namespace pathrail {

template <typename T>
PowerBasisPath<T>::PowerBasisPath(const std::vector<BezierSegment>& segments) {
  segments_.resize(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::array<glm::dvec3, 4> c = to_power_basis(segments[i]);
    for (int k = 0; k < 4; ++k)
      for (int axis = 0; axis < 3; ++axis) segments_[i].c[k][axis] = static_cast<T>(c[k][axis]);
  }
}

template <typename T>
PowerBasisPath<T>::PowerBasisPath(const BakedPath& path) : PowerBasisPath(path.segments().to_vector()) {}

// Only the constructors are out of line; evaluation stays inline so it takes the caller's flags.
template PowerBasisPath<float>::PowerBasisPath(const std::vector<BezierSegment>&);
template PowerBasisPath<double>::PowerBasisPath(const std::vector<BezierSegment>&);
template PowerBasisPath<float>::PowerBasisPath(const BakedPath&);
template PowerBasisPath<double>::PowerBasisPath(const BakedPath&);

}  // namespace pathrail
