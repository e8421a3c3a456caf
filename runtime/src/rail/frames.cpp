#include "pathrail/rail/frames.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/gtc/matrix_access.hpp>

#include "detail/vec_math.hpp"

namespace pathrail {

namespace {

using detail::cross;
using detail::dot;
using detail::norm;

// Below this squared length, the difference (or sum) of two unit tangents is rounding noise, and a
// mirror plane normal to it would be picked by that noise. In a regular double-reflection step the
// difference has length about 2; it vanishes only where the path reverses (a cusp, or a path that
// goes back along a line), and there the noise made the roll after the reversal jump at random from
// one query to the next (found by fuzz_export_roundtrip). 1e-20 is |v| = 1e-10: far above the
// rounding of unit vectors, far below any turn a path makes between two frame samples.
constexpr double kUnitNoise2 = 1e-20;

constexpr double kPi = 3.14159265358979323846;

// Rotates v about unit axis k by angle (Rodrigues).
glm::dvec3 rotate_about(const glm::dvec3& v, const glm::dvec3& k, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + cross(k, v) * s + k * (dot(k, v) * (1.0 - c));
}

// The normal r0 (perpendicular to unit t0) turned by the minimal rotation taking t0 to unit t1
// (about t0 x t1), as two reflections: in the plane normal to t0 (t0 -> -t0, r0 unchanged), then in
// the plane normal to t0 + t1 (-t0 -> t1). Where t1 = -t0 the axis is undefined and r0 is kept (the
// frame turns half a turn about its normal).
// *mirrored (when given) is set when only one reflection was made: the step is then a mirror, not a
// rotation, and reverses the sense of any turn about the tangent (RailFrames needs to know).
glm::dvec3 minimal_rotation(const glm::dvec3& r0, const glm::dvec3& t0, const glm::dvec3& t1,
                            bool* mirrored = nullptr) {
  const glm::dvec3 r_l = r0 - 2.0 * dot(t0, r0) * t0;
  const glm::dvec3 v2 = t1 + t0;
  const double c2 = dot(v2, v2);
  if (mirrored) *mirrored = !(c2 > kUnitNoise2);
  return c2 > kUnitNoise2 ? r_l - (2.0 / c2) * dot(v2, r_l) * v2 : r_l;
}

// One double-reflection step: the frame (x0, t0, r0) carried to (x1, t1). When the two points
// coincide (a segment boundary, a corner of a polyline, a part that does not move), or are so close
// that the chord's direction is rounding noise (|x1 - x0| below 1e-10 of `scale`, the path's size),
// the chord gives no direction to reflect in: the frame turns by the minimal rotation from t0 to t1
// instead (a single reflection there would mirror the normal's component in the plane of the turn).
// Where the path reverses between the two points (t1 = -t0 along the chord), the first reflection
// already takes t0 to t1 and the second is skipped: as in minimal_rotation, the normal is kept.
// *mirrored as for minimal_rotation.
PATHRAIL_HOT_INLINE glm::dvec3 double_reflection(const glm::dvec3& x0, const glm::dvec3& t0, const glm::dvec3& r0, const glm::dvec3& x1,
                             const glm::dvec3& t1, double scale, bool* mirrored = nullptr) {
  const glm::dvec3 v1 = x1 - x0;
  const double c1 = dot(v1, v1);
  const double floor = 1e-20 * std::max({dot(x0, x0), dot(x1, x1), scale * scale});
  if (!(c1 > floor)) return minimal_rotation(r0, t0, t1, mirrored);
  const glm::dvec3 r_l = r0 - (2.0 / c1) * dot(v1, r0) * v1;
  const glm::dvec3 t_l = t0 - (2.0 / c1) * dot(v1, t0) * v1;
  const glm::dvec3 v2 = t1 - t_l;
  const double c2 = dot(v2, v2);
  if (mirrored) *mirrored = !(c2 > kUnitNoise2);
  return c2 > kUnitNoise2 ? r_l - (2.0 / c2) * dot(v2, r_l) * v2 : r_l;
}

}  // namespace

namespace {

// `v` made perpendicular to unit `forward` and normalized, into *out; false when (nearly) parallel:
// |p| <= 1e-9 max(|v|, 1e-300). Where |p|^2 clears that threshold's square with room to spare for
// rounding, |v| (a square root) is not needed to know it.
PATHRAIL_HOT_INLINE bool perpendicular_part(const glm::dvec3& forward, const glm::dvec3& v, glm::dvec3* out) noexcept {
  const glm::dvec3 p = v - dot(v, forward) * forward;
  const double pp = dot(p, p), vv = dot(v, v);
  const bool clear = vv >= 1e-280 && vv <= 1e280 && pp > 1.000001e-18 * vv;
  const double length = std::sqrt(pp);
  if (!clear && !(length > 1e-9 * std::max(norm(v), 1e-300))) return false;
  *out = p / length;
  return true;
}

}  // namespace

bool has_perpendicular_up(const glm::dvec3& forward, const glm::dvec3& hint) noexcept {
  glm::dvec3 unused;
  return perpendicular_part(forward, hint, &unused);
}

bool perpendicular_up_of(const glm::dvec3& forward, const glm::dvec3& hint, glm::dvec3* up) noexcept {
  return perpendicular_part(forward, hint, up);
}

glm::dvec3 perpendicular_up(const glm::dvec3& forward, const glm::dvec3& hint, const glm::dvec3& fallback) noexcept {
  glm::dvec3 up;
  if (perpendicular_part(forward, hint, &up) || perpendicular_part(forward, fallback, &up)) return up;
  // The world axis least aligned with forward.
  const glm::dvec3 a = glm::abs(forward);
  const glm::dvec3 axis = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0) : (a.y <= a.z ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
  const glm::dvec3 p = axis - dot(axis, forward) * forward;
  const double length = norm(p);
  return length > 0.0 ? p / length : glm::dvec3(0, 1, 0);
}

struct RotationMinimizingFrames::Chunk {
  struct Sample {
    glm::dvec3 position, tangent, normal;
  };
  struct Segment {
    std::uint32_t first_sample = 0;
    // The segment's own length: a chord shorter than 1e-10 of it has a direction of rounding noise.
    double scale = 0.0;
    // The join to the next segment: the turn about its start tangent from its seed to this
    // segment's last local normal carried across, and whether the turn's sense reverses on the
    // way (an odd number of mirror steps from this segment's start to the next one's).
    double join_cos = 1.0, join_sin = 0.0;
    bool join_flips = false;
  };
  std::vector<Segment> segments;
  std::vector<Sample> samples;     // per segment: samples_per_segment + 1, transported from its seed
  std::vector<std::uint8_t> odd;   // per sample: odd number of mirror steps since the segment's start

  std::size_t memory_bytes() const noexcept {
    return sizeof(Chunk) + segments.capacity() * sizeof(Segment) + samples.capacity() * sizeof(Sample) + odd.capacity();
  }
};

namespace {

constexpr std::size_t kFrameChunkSegments = 16;

// Segment j's frames from its own seed (its start tangent's perpendicular nearest `up`, +Z where up
// is along the tangent) and, when a segment follows, the join onto that segment's seed.
void transport_segment(const BakedPath& path, std::size_t j, const glm::dvec3& up, int per_segment,
                       RotationMinimizingFrames::Chunk* chunk) {
  using Chunk = RotationMinimizingFrames::Chunk;
  Chunk::Segment seg;
  seg.first_sample = static_cast<std::uint32_t>(chunk->samples.size());
  seg.scale = path.segment_length(j);
  bool odd = false;
  Chunk::Sample previous{};
  for (int k = 0; k <= per_segment; ++k) {
    const SegmentLocation at{j, static_cast<double>(k) / per_segment};
    Chunk::Sample s;
    s.position = path.position(at);
    s.tangent = path.unit_tangent(at);
    if (k == 0) {
      s.normal = perpendicular_up(s.tangent, up, glm::dvec3(0, 0, 1));
    } else {
      bool mirrored = false;
      const glm::dvec3 n = double_reflection(previous.position, previous.tangent, previous.normal, s.position,
                                             s.tangent, seg.scale, &mirrored);
      s.normal = perpendicular_up(s.tangent, n, previous.normal);  // re-orthonormalize
      odd = odd != mirrored;
    }
    chunk->samples.push_back(s);
    chunk->odd.push_back(odd ? 1 : 0);
    previous = s;
  }
  if (j + 1 < path.segment_count()) {
    // The next segment's first sample is this one's last point: turn by the minimal rotation
    // between their tangents (none where the path is G1 there).
    const glm::dvec3 t1 = path.unit_tangent(SegmentLocation{j + 1, 0.0});
    const glm::dvec3 seed = perpendicular_up(t1, up, glm::dvec3(0, 0, 1));
    bool mirrored = false;
    const glm::dvec3 carried =
        perpendicular_up(t1, minimal_rotation(previous.normal, previous.tangent, t1, &mirrored), previous.normal);
    const double c = dot(seed, carried), s = dot(cross(seed, carried), t1);
    const double h = std::sqrt(c * c + s * s);
    seg.join_cos = h > 0.0 ? c / h : 1.0;
    seg.join_sin = h > 0.0 ? s / h : 0.0;
    seg.join_flips = odd != mirrored;
  }
  chunk->segments.push_back(seg);
}

void copy_segment(const RotationMinimizingFrames::Chunk& from, std::size_t index, RotationMinimizingFrames::Chunk* to) {
  RotationMinimizingFrames::Chunk::Segment seg = from.segments[index];
  const std::size_t first = seg.first_sample;
  const std::size_t count = (index + 1 < from.segments.size() ? from.segments[index + 1].first_sample : from.samples.size()) - first;
  seg.first_sample = static_cast<std::uint32_t>(to->samples.size());
  to->samples.insert(to->samples.end(), from.samples.begin() + first, from.samples.begin() + first + count);
  to->odd.insert(to->odd.end(), from.odd.begin() + first, from.odd.begin() + first + count);
  to->segments.push_back(seg);
}

}  // namespace

RotationMinimizingFrames::RotationMinimizingFrames(const BakedPath& path, const glm::dvec3& up, int samples_per_segment)
    : closed_(path.closed()), per_segment_(std::max(1, samples_per_segment)), length_(path.length()) {
  const double up_length = norm(up);
  up_ = up_length > 0.0 ? up / up_length : glm::dvec3(0, 1, 0);
  const std::size_t n = path.segment_count();
  if (n == 0 || !(path.length() > 0.0)) return;
  placements_.resize(n);
  for (std::size_t first = 0; first < n; first += kFrameChunkSegments) {
    auto chunk = std::make_shared<Chunk>();
    const std::size_t last = std::min(n, first + kFrameChunkSegments);
    chunk->segments.reserve(last - first);
    chunk->samples.reserve((last - first) * static_cast<std::size_t>(per_segment_ + 1));
    for (std::size_t j = first; j < last; ++j) {
      transport_segment(path, j, up_, per_segment_, chunk.get());
      placements_[j].chunk = chunk.get();
      placements_[j].index = static_cast<std::uint32_t>(j - first);
    }
    chunk_first_.push_back(static_cast<std::uint32_t>(first));
    chunks_.push_back(std::move(chunk));
  }
  place(0);
  close_loop(path);
}

// The running product of the joins' turns, from segment `from` on: segment 0 is placed as seeded;
// segment j + 1's turn is segment j's (reversed in sense where the join flips it) followed by the
// join's own turn.
void RotationMinimizingFrames::place(std::size_t from) {
  for (std::size_t j = std::max<std::size_t>(from, 1); j < placements_.size(); ++j) {
    const Placement& before = placements_[j - 1];
    const Chunk::Segment& join = before.chunk->segments[before.index];
    const double c = before.cos, s = join.join_flips ? -before.sin : before.sin;
    Placement& p = placements_[j];
    p.cos = join.join_cos * c - join.join_sin * s;
    p.sin = join.join_cos * s + join.join_sin * c;
    p.mirrored = before.mirrored != join.join_flips;
  }
  if (from == 0 && !placements_.empty()) placements_[0] = Placement{placements_[0].chunk, placements_[0].index};
}

// The frame carried round the loop (and across the seam's corner, if it has one) comes back turned
// by some angle about the start tangent; the opposite turn is spread along the loop by distance.
void RotationMinimizingFrames::close_loop(const BakedPath& path) {
  twist_ = 0.0;
  loop_mirrored_ = false;
  if (!path.closed() || placements_.empty()) return;
  const Placement& head = placements_.front();
  const Chunk::Sample& first = head.chunk->samples[head.chunk->segments[head.index].first_sample];
  const Placement& tail = placements_.back();
  const Chunk::Segment& seg = tail.chunk->segments[tail.index];
  const std::size_t last_index = seg.first_sample + static_cast<std::size_t>(per_segment_);
  const Chunk::Sample& last = tail.chunk->samples[last_index];
  const bool odd = tail.chunk->odd[last_index] != 0;
  const double c = tail.cos, s = odd ? -tail.sin : tail.sin;
  const glm::dvec3 last_normal =
      last.normal * c + cross(last.tangent, last.normal) * s + last.tangent * (dot(last.tangent, last.normal) * (1.0 - c));
  bool seam_mirrored = false;
  const glm::dvec3 end_normal = perpendicular_up(
      first.tangent, minimal_rotation(last_normal, last.tangent, first.tangent, &seam_mirrored), first.normal);
  twist_ = std::atan2(dot(cross(end_normal, first.normal), first.tangent), dot(end_normal, first.normal));
  loop_mirrored_ = (tail.mirrored != odd) != seam_mirrored;
}

RotationMinimizingFrames RotationMinimizingFrames::edited(const RotationMinimizingFrames& old, const BakedPath& path,
                                                          std::size_t first, std::size_t removed, std::size_t inserted) {
  const std::size_t n = path.segment_count();
  const std::size_t old_n = old.placements_.size();
  const auto rebuild = [&] { return RotationMinimizingFrames(path, old.up_, old.per_segment_); };
  if (old_n == 0 || n == 0 || !(path.length() > 0.0) || first > old_n || removed > old_n - first ||
      old_n - removed + inserted != n || old.closed_ != path.closed())
    return rebuild();
  // New segments [lo, hi) are re-transported: the changed ones, the one whose join reaches them,
  // and the runs of segments that do not move next to them (they borrow a neighbour's tangent).
  const auto still = [&](std::size_t j) { return !(path.segment_length(j) > 0.0); };
  std::size_t lo = first, hi = first + inserted;
  if (lo > 0) {
    --lo;
    while (lo > 0 && still(lo)) --lo;
  }
  while (hi < n && still(hi)) ++hi;
  // Near a closed path's seam the borrowing wraps round: rebuild all (rare: only with still segments).
  if (path.closed() && ((lo == 0 && still(0)) || (hi == n && still(n - 1)) || (lo == 0 && still(n - 1)) ||
                        (hi == n && still(0))))
    return rebuild();
  if (hi == lo) hi = std::min(n, lo + 1);
  const std::ptrdiff_t shift = static_cast<std::ptrdiff_t>(inserted) - static_cast<std::ptrdiff_t>(removed);
  const auto old_index = [&](std::size_t j) { return j >= first + inserted ? static_cast<std::size_t>(static_cast<std::ptrdiff_t>(j) - shift) : j; };
  // New [lo, hi) is old [lo, old_end): the old chunks [c_lo, c_hi) hold it and are rebuilt.
  const std::size_t old_end = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(hi) - shift);
  const auto chunk_of = [&](std::size_t old_segment) {
    return static_cast<std::size_t>(std::upper_bound(old.chunk_first_.begin(), old.chunk_first_.end(), old_segment) -
                                    old.chunk_first_.begin() - 1);
  };
  const std::size_t c_lo = chunk_of(std::min(lo, old_n - 1));
  const std::size_t c_hi = std::max(old_end == 0 ? c_lo : chunk_of(old_end - 1), c_lo) + 1;
  const std::size_t seg_lo = old.chunk_first_[c_lo];
  const std::size_t old_seg_hi = c_hi < old.chunks_.size() ? old.chunk_first_[c_hi] : old_n;
  const std::size_t seg_hi = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(old_seg_hi) + shift);
  if (seg_lo > lo || seg_hi < hi || seg_hi > n) return rebuild();

  RotationMinimizingFrames t;
  t.closed_ = old.closed_;
  t.per_segment_ = old.per_segment_;
  t.up_ = old.up_;
  t.length_ = path.length();
  t.chunks_.assign(old.chunks_.begin(), old.chunks_.begin() + static_cast<std::ptrdiff_t>(c_lo));
  t.chunk_first_.assign(old.chunk_first_.begin(), old.chunk_first_.begin() + static_cast<std::ptrdiff_t>(c_lo));
  t.placements_.reserve(n);
  t.placements_.assign(old.placements_.begin(), old.placements_.begin() + static_cast<std::ptrdiff_t>(std::min(lo, old_n)));
  t.placements_.resize(n);
  const std::size_t run = seg_hi - seg_lo;
  const std::size_t pieces = std::max<std::size_t>(1, (run + kFrameChunkSegments - 1) / kFrameChunkSegments);
  const std::size_t per_piece = run <= 2 * kFrameChunkSegments ? std::max<std::size_t>(run, 1) : (run + pieces - 1) / pieces;
  std::shared_ptr<Chunk> chunk;
  for (std::size_t j = seg_lo; j < seg_hi; ++j) {
    if (!chunk) {
      chunk = std::make_shared<Chunk>();
      t.chunk_first_.push_back(static_cast<std::uint32_t>(j));
    }
    if (j >= lo && j < hi) {
      transport_segment(path, j, t.up_, t.per_segment_, chunk.get());
    } else {
      const std::size_t o = old_index(j);
      const Placement& from = old.placements_[o];
      copy_segment(*from.chunk, from.index, chunk.get());
    }
    t.placements_[j].chunk = chunk.get();
    t.placements_[j].index = static_cast<std::uint32_t>(chunk->segments.size() - 1);
    if (chunk->segments.size() == per_piece || j + 1 == seg_hi) t.chunks_.push_back(std::move(chunk)), chunk.reset();
  }
  for (std::size_t c = c_hi; c < old.chunks_.size(); ++c) {
    t.chunks_.push_back(old.chunks_[c]);
    t.chunk_first_.push_back(static_cast<std::uint32_t>(static_cast<std::ptrdiff_t>(old.chunk_first_[c]) + shift));
  }
  for (std::size_t j = seg_hi; j < n; ++j) {
    const Placement& from = old.placements_[old_index(j)];
    t.placements_[j].chunk = from.chunk;
    t.placements_[j].index = from.index;
  }
  t.place(lo);
  t.close_loop(path);
  return t;
}

glm::dvec3 RotationMinimizingFrames::first_normal() const noexcept {
  if (placements_.empty()) return up_;
  const Placement& head = placements_.front();
  return head.chunk->samples[head.chunk->segments[head.index].first_sample].normal;
}

std::size_t RotationMinimizingFrames::memory_bytes() const noexcept {
  std::size_t bytes = placements_.capacity() * sizeof(Placement) + chunk_first_.capacity() * sizeof(std::uint32_t) +
                      chunks_.capacity() * sizeof(chunks_[0]);
  for (const auto& c : chunks_) bytes += c->memory_bytes();
  return bytes;
}

bool RotationMinimizingFrames::shares_chunk(std::size_t c, const RotationMinimizingFrames& other, std::size_t d) const noexcept {
  return c < chunks_.size() && d < other.chunks_.size() && chunks_[c] == other.chunks_[d];
}

glm::dvec3 RotationMinimizingFrames::normal_at(const BakedPath& path, SegmentLocation at, double distance) const noexcept {
  if (placements_.empty()) return up_;
  return normal_at(at, distance, path.position(at), path.unit_tangent(at));
}

glm::dvec3 RotationMinimizingFrames::normal_at(SegmentLocation at, double distance, const glm::dvec3& position,
                                               const glm::dvec3& tangent) const noexcept {
  return normal_at(at, distance, position, tangent, nullptr);
}

glm::dvec3 RotationMinimizingFrames::normal_at(SegmentLocation at, double distance, const glm::dvec3& position,
                                               const glm::dvec3& tangent, bool* mirrored,
                                               FrameCursor* cursor) const noexcept {
  if (mirrored) *mirrored = false;
  if (placements_.empty()) return up_;
  const double scaled = at.u * per_segment_;
  int k = scaled >= per_segment_ ? per_segment_ : static_cast<int>(scaled);
  if (k < 0) k = 0;
  // The segment's frames, from the cursor while it stays on the segment.
  FrameCursor here;
  FrameCursor& seg = cursor ? *cursor : here;
  if (!cursor || seg.table != identity_ || seg.segment != at.segment) {
    const Placement& place = placements_[at.segment];
    const Chunk::Segment& record = place.chunk->segments[place.index];
    seg.table = identity_;
    seg.segment = at.segment;
    seg.samples = &place.chunk->samples[record.first_sample];
    seg.odd = &place.chunk->odd[record.first_sample];
    seg.scale = record.scale;
    seg.cos = place.cos;
    seg.sin = place.sin;
    seg.mirrored = place.mirrored;
  }
  const Chunk::Sample& s = static_cast<const Chunk::Sample*>(seg.samples)[k];
  seg.last = &s;
  glm::dvec3 normal = s.normal;
  bool step_mirrored = false;
  if (static_cast<double>(k) != scaled) {
    normal = double_reflection(s.position, s.tangent, s.normal, position, tangent, seg.scale, &step_mirrored);
  }
  normal = perpendicular_up(tangent, normal, s.normal);
  const bool odd = (seg.odd[k] != 0) != step_mirrored;
  if (mirrored) *mirrored = seg.mirrored != odd;
  // The segment's placing turn about the tangent (its sense reversed after an odd number of mirrors).
  const double c = seg.cos, sn = odd ? -seg.sin : seg.sin;
  if (c != 1.0 || sn != 0.0) normal = normal * c + cross(tangent, normal) * sn + tangent * (dot(tangent, normal) * (1.0 - c));
  if (twist_ != 0.0 && length_ > 0.0) {
    // The start of the loop takes none of the twist, whatever distance came with it (a closed path
    // locates distance L at the start again, where the frame must equal the frame at 0).
    const double fraction = at.segment == 0 && at.u <= 0.0 ? 0.0 : std::clamp(distance / length_, 0.0, 1.0);
    normal = rotate_about(normal, tangent, twist_ * fraction);
  }
  return normal;
}

bool RotationMinimizingFrames::fits(const BakedPath& path) const noexcept {
  const std::size_t n = path.segment_count();
  if (n == 0 || !(path.length() > 0.0)) return placements_.empty();
  return placements_.size() == n && length_ == path.length();
}

std::shared_ptr<const RotationMinimizingFrames> make_frame_table(const BakedPath& path) {
  return std::make_shared<const RotationMinimizingFrames>(path, kFrameTableUp);
}

RailFrames::RailFrames(std::shared_ptr<const RotationMinimizingFrames> table, const BakedPath& path,
                       const glm::dvec3& up)
    : table_(std::move(table)) {
  const double up_length = norm(up);
  Seed seed;
  seed.up = up_length > 0.0 ? up / up_length : glm::dvec3(0, 1, 0);
  if (!table_ || !table_->has_frames()) {
    if (seed.up != kFrameTableUp) seed_ = std::make_shared<const Seed>(seed);
    return;
  }
  // The rail's first normal, seeded as RotationMinimizingFrames seeds its own.
  const SegmentLocation start{0, 0.0};
  const glm::dvec3 tangent = path.unit_tangent(start);
  const glm::dvec3 own = perpendicular_up(tangent, seed.up, glm::dvec3(0, 0, 1));
  const glm::dvec3 shared = table_->first_normal();
  if (own == shared) return;  // the table's normals are the rail's exactly: no seed
  seed.angle = std::atan2(dot(cross(shared, own), tangent), dot(shared, own));
  seed.cos = std::cos(seed.angle);
  seed.sin = std::sin(seed.angle);
  if (table_->loop_mirrored() && path.length() > 0.0) {
    // The rail's own twist, as its own table would measure it: the table's plus twice the turn,
    // wrapped into (-pi, pi] as atan2 gives it.
    const double own_twist = std::remainder(table_->closing_twist() + 2.0 * seed.angle, 2.0 * kPi);
    seed.loop_twist_delta = own_twist - table_->closing_twist();
    seed.length = path.length();
  }
  seed_ = std::make_shared<const Seed>(seed);
}

glm::dvec3 RailFrames::normal_at(SegmentLocation at, double distance, const glm::dvec3& position,
                                 const glm::dvec3& tangent, FrameCursor* cursor) const noexcept {
  if (!table_ || !table_->has_frames()) return seed_ ? seed_->up : kFrameTableUp;
  // The table's normals are the rail's: no turn, so whether the transport mirrored does not matter.
  if (!seed_) return table_->normal_at(at, distance, position, tangent, nullptr, cursor);
  bool mirrored = false;
  const glm::dvec3 n = table_->normal_at(at, distance, position, tangent, &mirrored, cursor);
  const Seed& seed = *seed_;
  // After an odd number of mirror steps (reversals of the path) the turn about the tangent runs the
  // other way. On a loop whose transport is a mirror, the rail's closing twist also differs from
  // the table's (by the turn's double, wrapped as the twist is), spread by distance as the twist is.
  double turn_cos = seed.cos, turn_sin = mirrored ? -seed.sin : seed.sin;
  if (seed.loop_twist_delta != 0.0) {
    const double fraction = at.segment == 0 && at.u <= 0.0 ? 0.0 : std::clamp(distance / seed.length, 0.0, 1.0);
    const double turn = (mirrored ? -seed.angle : seed.angle) + seed.loop_twist_delta * fraction;
    turn_cos = std::cos(turn);
    turn_sin = std::sin(turn);
  }
  // Rodrigues with the turn's cosine and sine (n is perpendicular to the unit tangent).
  return n * turn_cos + cross(tangent, n) * turn_sin + tangent * (dot(tangent, n) * (1.0 - turn_cos));
}

double RailFrames::twist_per_distance() const noexcept {
  if (!table_ || !table_->has_frames()) return 0.0;
  const double own = seed_ && seed_->loop_twist_delta != 0.0 && seed_->length > 0.0 ? seed_->loop_twist_delta / seed_->length : 0.0;
  return table_->twist_per_distance() + own;
}

glm::dvec3 forward_axis_vector(ForwardAxis axis) noexcept {
  switch (axis) {
    case ForwardAxis::kNegZ: return {0, 0, -1};
    case ForwardAxis::kPosZ: return {0, 0, 1};
    case ForwardAxis::kNegX: return {-1, 0, 0};
    case ForwardAxis::kPosX: return {1, 0, 0};
    case ForwardAxis::kNegY: return {0, -1, 0};
    case ForwardAxis::kPosY: return {0, 1, 0};
  }
  return {0, 0, -1};
}

glm::dvec3 local_up_vector(ForwardAxis axis) noexcept {
  return axis == ForwardAxis::kNegY || axis == ForwardAxis::kPosY ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
}

namespace {

struct Axes {
  double f[3], u[3], s[3];
};

constexpr Axes local_axes(double fx, double fy, double fz, double ux, double uy, double uz) {
  // s = cross(f, u), component by component as detail::cross rounds (signed zeros included).
  return Axes{{fx, fy, fz}, {ux, uy, uz}, {fy * uz - fz * uy, fz * ux - fx * uz, fx * uy - fy * ux}};
}

// R = W L^T for one local frame L known at compile time: the same products and sums as the
// matrix product (so the same signed zeros), with the multiplications by the constants 1 and -1
// folded by the compiler. Then glm::quat_cast, normalized, w >= 0.
template <int kAxis>
glm::dquat frame_rotation_for(const glm::dvec3& wf, const glm::dvec3& wu) noexcept {
  constexpr Axes kLocal[6] = {local_axes(0, 0, -1, 0, 1, 0), local_axes(0, 0, 1, 0, 1, 0),
                              local_axes(-1, 0, 0, 0, 1, 0), local_axes(1, 0, 0, 0, 1, 0),
                              local_axes(0, -1, 0, 0, 0, 1), local_axes(0, 1, 0, 0, 0, 1)};
  constexpr Axes l = kLocal[kAxis];
  const glm::dvec3 ws = cross(wf, wu);
  glm::dmat3 r;
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row) r[c][row] = wf[row] * l.f[c] + wu[row] * l.u[c] + ws[row] * l.s[c];
  glm::dquat q = glm::quat_cast(r);
  const double length = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  q = length > 0.0 ? q / length : glm::dquat(1, 0, 0, 0);
  if (q.w < 0.0) q = -q;
  return q;
}

}  // namespace

glm::dquat frame_rotation(const glm::dvec3& forward, const glm::dvec3& up, ForwardAxis axis) noexcept {
  // The local frames in ForwardAxis order (kNegZ, kPosZ, kNegX, kPosX: up +Y; kNegY, kPosY: up +Z).
  switch (axis) {
    case ForwardAxis::kNegZ: return frame_rotation_for<0>(forward, up);
    case ForwardAxis::kPosZ: return frame_rotation_for<1>(forward, up);
    case ForwardAxis::kNegX: return frame_rotation_for<2>(forward, up);
    case ForwardAxis::kPosX: return frame_rotation_for<3>(forward, up);
    case ForwardAxis::kNegY: return frame_rotation_for<4>(forward, up);
    case ForwardAxis::kPosY: return frame_rotation_for<5>(forward, up);
  }
  return frame_rotation_for<0>(forward, up);
}

}  // namespace pathrail
