// hello_rail: how an engine uses pathrail. Describe a path by keyframes, bake a rail once,
// then sample a full transform every frame with a cursor (no allocation, thread-safe).
#include <cstdio>

#include "pathrail/rail/rail_builder.hpp"

int main() {
  // 1. Keyframes: a centripetal Catmull-Rom path through four points.
  pathrail::RawPath path;
  path.name = "track";
  path.kind = pathrail::PathKind::kCatmullRom;
  path.points = {{0, 0, 0}, {4, 0, 1}, {8, 2, 1}, {12, 2, 0}};

  // 2. How the camera moves along it: 2 units per second, rotation-minimizing frames.
  pathrail::RawRail rail;
  rail.name = "camera";
  rail.path = "track";
  rail.timing.mode = pathrail::TimingMode::kSpeed;
  rail.timing.speed = 2.0;
  rail.has_camera = true;

  // 3. Bake once. Bad data comes back as a Status naming the field; nothing throws.
  pathrail::Result<pathrail::BakedRail> baked = pathrail::build_rail(rail, path);
  if (!baked) {
    std::fprintf(stderr, "%s\n", baked.status().to_string().c_str());
    return 1;
  }

  // 4. Every frame: sample with a cursor kept per camera.
  pathrail::RailCursor cursor;
  for (int frame = 0; frame <= 3; ++frame) {
    const double time = frame / 60.0;
    const pathrail::RailSample s = baked->sample(time, &cursor);
    const glm::dvec3& p = s.transform.position;
    const glm::dquat& q = s.transform.rotation;
    std::printf("frame %d: t=%.4f s, distance %.4f, position (%.4f, %.4f, %.4f), rotation (%.4f, %.4f, %.4f, %.4f)\n",
                frame, time, s.distance, p.x, p.y, p.z, q.x, q.y, q.z, q.w);
  }
  std::printf("rail length %.6f, duration %.6f s\n", baked->path().length(), baked->duration());
  return 0;
}
