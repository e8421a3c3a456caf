// The whole-path timings a BakedRail owns behind a pointer (baked_rail.hpp): a `profile` timing's
// speed profile and a `follow` timing's auto-dolly track. Built by the rail builder through the
// motion area; read by the rail's sampling. Private to the runtime.
#pragma once

#include "pathrail/motion/auto_dolly.hpp"
#include "pathrail/motion/rail_profile.hpp"

namespace pathrail::detail {

struct TimingCurves {
  RailProfile profile;  // kProfile: motion time -> distance, rest to rest
  FollowTrack follow;   // kFollow: rail time -> unwrapped distance along the rail's path
};

}  // namespace pathrail::detail
