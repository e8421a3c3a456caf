// Export of any baked path as Bézier control points: the canonical form, written back as a RawPath
// of kind bezier (step paths stay step) with the same name, closure, dimensions and times.
#pragma once

#include "pathrail/path/baked_path.hpp"
#include "pathrail/path/raw_path.hpp"

namespace pathrail {

/// The path as kind bezier: 3n+1 control points (3n when closed, the last segment returning to
/// point 0), the same knot times when it had times. A step path is returned as a step path with its
/// keys. Building the result gives back the same segments bit for bit.
RawPath to_bezier_path(const BakedPath& path);

}  // namespace pathrail
