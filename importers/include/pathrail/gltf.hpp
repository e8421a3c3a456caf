// pathrail::gltf: glTF 2.0 animation import and export (docs/gltf.md).
//
// Import reads a .gltf (embedded or external buffers) or .glb with Debian's tinygltf 2.7.0 behind a
// hardened front end: the file is read here with a size cap, tinygltf gets memory and file-system
// callbacks that refuse anything outside the asset's folder, images are never decoded, every
// KHR_animation_pointer channel is taken out of the JSON before tinygltf parses it (and read here
// with nlohmann-json), and everything tinygltf does not check (index ranges, accessor extents,
// component types, counts per interpolation, times, duplicate targets, matrices on animated
// nodes) is validated before anything is returned. Import is all-or-nothing; errors name the glTF
// object ("animations[0].samplers[2].input: times not increasing at key 4"), and an error about the
// file itself is located at the file's name (the importers' convention, pathrail/import.hpp and
// docs/importers.md); no exception escapes.
//
// Sampling follows the glTF 2.0 specification (3.11 and Appendix C) exactly: STEP, LINEAR (slerp on
// the short arc for rotations), CUBICSPLINE (tangents times the key interval; rotations normalized);
// clamped before the first and after the last key; an exact key time returns that key's value.
//
// Export writes rails (a RailSet) as a glTF 2.0 file that the Khronos validator accepts: one node per
// rail (a perspective camera node when the rail has a camera), one animation holding every rail.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "pathrail/import.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/path/raw_path.hpp"
#include "pathrail/rail/raw_rail.hpp"
#include "pathrail/core/status.hpp"
#include "pathrail/core/transform.hpp"

namespace pathrail {

/// What an animation channel drives.
enum class GltfTargetPath {
  kTranslation,  ///< Node translation, VEC3.
  kRotation,     ///< Node rotation, unit quaternion stored x, y, z, w.
  kScale,        ///< Node scale, VEC3.
  kWeights,      ///< Node morph-target weights, one scalar per target.
  kCameraProperty,  ///< A camera property through KHR_animation_pointer (`/cameras/N/...`).
};

/// glTF sampler interpolation (animation.sampler.interpolation).
enum class GltfInterpolation { kStep, kLinear, kCubicSpline };

/// Camera properties a KHR_animation_pointer channel can drive (all float scalars).
enum class GltfCameraProperty { kYfov, kAspectRatio, kPerspectiveZnear, kPerspectiveZfar, kXmag, kYmag, kOrthoZnear, kOrthoZfar };

/// "translation", "rotation", "scale", "weights", "pointer".
const char* gltf_target_path_name(GltfTargetPath path) noexcept;
/// "STEP", "LINEAR", "CUBICSPLINE".
const char* gltf_interpolation_name(GltfInterpolation interpolation) noexcept;

/// One sampler, decoded: times in seconds (the file's float32 values, exactly), and values as
/// doubles decoded per the spec (normalized integers: max(c / 127, -1), c / 255, max(c / 32767, -1),
/// c / 65535). `values` holds `components` numbers per element, elements in file order: one per
/// key for STEP and LINEAR, three per key (in-tangent, value, out-tangent) for CUBICSPLINE.
struct GltfSampler {
  GltfInterpolation interpolation = GltfInterpolation::kLinear;
  std::vector<double> times;
  std::vector<double> values;
  /// Numbers per element: 3 (translation, scale), 4 (rotation x, y, z, w), the morph-target count
  /// (weights), 1 (camera property).
  std::size_t components = 0;
  /// Index of the input and output accessors in the file (for messages).
  int input_accessor = -1, output_accessor = -1;

  /// Number of keys (times.size()).
  std::size_t key_count() const noexcept { return times.size(); }
  /// Pointer to key k's value (`components` numbers); k < key_count().
  const double* value(std::size_t k) const noexcept;
};

/// One channel: a sampler driving a node's path, or a camera property.
struct GltfChannel {
  std::size_t sampler = 0;  ///< Index into GltfAnimation::samplers (checked in range).
  GltfTargetPath path = GltfTargetPath::kTranslation;
  int node = -1;    ///< Target node (TRS and weights paths); -1 for camera properties.
  int camera = -1;  ///< Target camera (kCameraProperty); -1 otherwise.
  GltfCameraProperty property = GltfCameraProperty::kYfov;  ///< kCameraProperty only.
  /// The KHR_animation_pointer JSON pointer, when the channel came from one (node pointers such as
  /// "/nodes/3/rotation" are turned into plain node channels and keep their pointer here).
  std::string pointer;
  /// Index of the channel in the file's `channels` array (for messages).
  std::size_t file_index = 0;
};

struct GltfAnimation {
  std::string name;
  std::vector<GltfSampler> samplers;
  std::vector<GltfChannel> channels;
  /// The animation's one clock: the largest input time of its samplers, seconds (>= 0).
  double duration = 0.0;
};

/// A camera (3.10). Absent optional fields are 0: aspect_ratio 0 = the viewport's, zfar 0 (on a
/// perspective camera) = infinite projection.
struct GltfCamera {
  std::string name;
  bool perspective = true;       ///< false: orthographic.
  double yfov = 0.0;             ///< Radians, > 0 (perspective).
  double aspect_ratio = 0.0;     ///< > 0, or 0 when absent (perspective).
  double xmag = 0.0, ymag = 0.0; ///< Half width and height, non-zero (orthographic).
  double znear = 0.0;            ///< > 0 (perspective), >= 0 (orthographic).
  double zfar = 0.0;             ///< > znear, or 0 for infinite (perspective only).
};

/// A node's rest state (what unanimated channels hold) and what it refers to.
struct GltfNode {
  std::string name;
  Transform rest;               ///< translation, rotation, scale (identity when absent).
  bool has_matrix = false;      ///< The node has `matrix` instead of TRS (then it cannot be animated).
  int camera = -1;              ///< Index into GltfDocument::cameras, or -1.
  int mesh = -1;                ///< Index of its mesh in the file, or -1.
  std::size_t morph_targets = 0;  ///< Morph targets of its mesh (0 when none).
  std::vector<double> weights;  ///< Rest morph weights (node.weights, else mesh.weights, else 0s).
  std::vector<int> children;
};

/// Everything the importer keeps: nodes, cameras and animations, validated.
struct GltfDocument {
  std::vector<GltfNode> nodes;
  std::vector<GltfCamera> cameras;
  std::vector<GltfAnimation> animations;
  /// Non-fatal findings, each "location: message" (an extension accepted without support, a
  /// KHR_animation_pointer channel on a property this library does not animate, ...): the same
  /// list the readers append to their ImportReport.
  std::vector<std::string> warnings;

  /// Index of the animation with this name, or, if no animation has that name and `name_or_index`
  /// is a decimal number, that index; -1 when there is none, and also when several animations
  /// share the name (names need not be unique: such a name picks none; animations_named lists
  /// them, and the import warned at "animations[i].name").
  int find_animation(std::string_view name_or_index) const noexcept;
  /// Indices of every animation named `name`, ascending (empty when none is).
  std::vector<std::size_t> animations_named(std::string_view name) const;
};

/// Which axis is up on the application side of import and export. glTF itself is always +Y up
/// (right-handed, -Z forward for cameras).
enum class GltfUpAxis {
  kYUp,  ///< The application is Y-up like glTF: coordinates are taken as they are.
  kZUp,  ///< The application is Z-up: (x, y, z) in glTF is (x, -z, y) in the application.
};

/// glTF -> application frame (the one conversion import applies; app_to_gltf is its inverse).
/// With A the rotation taking glTF axes to application axes (identity for kYUp, +90 degrees about
/// X for kZUp) and s = unit_scale (application units per glTF metre):
///  - position -> s A position (also right for translation tangents and velocities, which are
///    differences of positions: the map is linear);
///  - rotation -> A rotation A^-1 (for kZUp: w kept, the vector part rotated like a position but
///    not scaled; exact, and linear, so CUBICSPLINE rotation tangents convert the same way);
///  - scale -> its components permuted like the axes (kZUp: (sx, sy, sz) -> (sx, sz, sy)), never
///    negated or multiplied by s.
/// kYUp with unit_scale 1 returns `gltf` unchanged, bit for bit. unit_scale is not checked here
/// (see check_gltf_unit_scale).
Transform gltf_to_app(const Transform& gltf, GltfUpAxis up_axis, double unit_scale) noexcept;

/// Application -> glTF frame, the inverse of gltf_to_app: position -> A^-1 position / s, rotation
/// -> A^-1 rotation A, scale permuted back (for kZUp: (x, y, z)_app -> (x, z, -y)_glTF).
Transform app_to_gltf(const Transform& app, GltfUpAxis up_axis, double unit_scale) noexcept;

/// OK when `unit_scale` is finite and > 0 and `up_axis` is one of the enumerators; otherwise
/// kOutOfRange at location "unit_scale" (or "up_axis") with a message saying what is wrong.
Status check_gltf_axes(GltfUpAxis up_axis, double unit_scale);

/// Limits and policy of the loader. Every limit is inclusive and exceeding one is kLimitExceeded.
struct GltfReadOptions {
  std::size_t max_file_bytes = std::size_t{64} << 20;      ///< The .gltf/.glb itself (fstat'ed first).
  /// Each external buffer file (its size checked before anything is read); over it:
  /// kLimitExceeded at "buffers[i].uri". Image files are never read.
  std::size_t max_external_bytes = std::size_t{64} << 20;
  /// The total of every external buffer file read (a file named by several buffers counts once per
  /// buffer: it is read once per buffer) plus every data: URI decoded (buffers and images), checked
  /// from the files' sizes and the URIs' lengths before anything is read; over it: kLimitExceeded
  /// at the uri that takes the total past the limit ("buffers[5].uri"). The GLB BIN chunk is part
  /// of the file (max_file_bytes) and does not count.
  std::size_t max_total_external_bytes = std::size_t{256} << 20;
  bool allow_external_files = true;  ///< false: only data: URIs and the GLB chunk are used.
  /// Nesting of arrays and objects in the JSON (the top-level object is 1), checked by an iterative
  /// SAX pass before any DOM exists; over it: kLimitExceeded at the container ("extras[0][0]"). The
  /// same pass makes a key repeated in one object kDuplicateName at that key.
  int max_json_depth = 64;
  std::size_t max_keys = 1000000;    ///< Keys of one sampler.
  /// Up axis of the application: kZUp converts glTF's Y-up data to Z-up on import (gltf_to_app on
  /// every translation, rotation and scale value and tangent, and on node rest transforms).
  GltfUpAxis up_axis = GltfUpAxis::kYUp;
  /// Application units per glTF metre (finite, > 0; else kOutOfRange): translations, their
  /// tangents, node rest translations and camera znear/zfar/xmag/ymag are multiplied by it. Morph
  /// weights, yfov and aspect ratio are unchanged.
  double unit_scale = 1.0;
};

/// Parses glTF or GLB bytes already in memory (GLB when they start with "glTF"). `base_dir` is the
/// folder external URIs resolve in (they may not leave it: `..`, symlinks out, missing and
/// non-regular files are kIoError at "buffers[i].uri" whose message names the file ("file not
/// found: x.bin"), oversize ones kLimitExceeded there; an image's file is never read, a bad one is
/// a warning at "images[i].uri"); empty means external files are refused. Never throws; on failure nothing but
/// the error is returned. On success the warnings (GltfDocument::warnings) are also appended to
/// `report` when one is given.
Result<GltfDocument> read_gltf_memory(std::string_view bytes, const std::string& base_dir,
                                      const GltfReadOptions& options = {}, ImportReport* report = nullptr);

/// Reads a .gltf or .glb file (by content, not by extension). An error about the file itself has
/// the file name as its location and the reason as its message: kIoError when it cannot be opened
/// or read or is not a regular file ("scene.glb: cannot open: No such file or directory"),
/// kLimitExceeded when larger than max_file_bytes ("scene.glb: 1363 bytes, more than the limit of
/// 1362"); then as read_gltf_memory with the file's folder as base_dir (locations inside the
/// document, never the file name: callers print "FILE: location: message").
///
/// Both readers return the document in the application frame of options.up_axis and
/// options.unit_scale (gltf_to_app, applied after validation); a bad unit_scale is kOutOfRange.
Result<GltfDocument> read_gltf_file(const std::string& filename, const GltfReadOptions& options = {},
                                    ImportReport* report = nullptr);

/// Samples one sampler at `time` (seconds) into `out` (sampler.components numbers), per the spec:
/// clamped outside [first, last] key; an exact key time gives the key's value as stored; STEP holds
/// the key; LINEAR interpolates (Appendix C.3), or for `rotation` uses the spec's slerp with the
/// short-arc sign (C.4, plain lerp when the keys are within 1e-12 rad); CUBICSPLINE evaluates the
/// Hermite form with tangents times t_d (C.5), normalized when `rotation` (where a cubic rotation
/// passes through zero, keys q and -q, it has no direction: the nearer key's value, normalized).
/// NaN time gives key 0.
/// Allocation-free; `out` must have room for sampler.components doubles.
void sample_gltf_sampler(const GltfSampler& sampler, bool rotation, double time, double* out) noexcept;

/// The rail channels' name of a glTF interpolation (the same three: time_channels.hpp).
KeyInterpolation key_interpolation(GltfInterpolation interpolation) noexcept;

/// The state of one animated node at one time.
struct GltfNodePose {
  int node = -1;
  Transform transform;          ///< Rest values for the channels the animation does not drive.
  std::vector<double> weights;  ///< Morph weights (rest values when not animated).
};

/// The state of one camera at one time (rest values where not animated).
struct GltfCameraPose {
  int camera = -1;
  GltfCamera values;
};

/// Everything an animation drives at `time` (seconds on the animation's clock; clamped by each
/// sampler): one pose per animated node in ascending node index, then every animated camera.
struct GltfAnimationPose {
  std::vector<GltfNodePose> nodes;
  std::vector<GltfCameraPose> cameras;
};

/// Samples animation `animation` (an index into doc.animations, asserted in range) at `time`.
GltfAnimationPose sample_gltf_animation(const GltfDocument& doc, std::size_t animation, double time);

/// An animated node turned into a rail: `path` from its translation keys (STEP -> step, LINEAR ->
/// linear, CUBICSPLINE -> hermite with the file's in/out tangents, per second), with the keys'
/// times; `rail` with `keys` timing on that path, clamp wrap, and, when the node's rotation is
/// animated, orientation `keys` with one rotation per knot (slerp). A node with rotation keys but
/// no translation channel gets a linear path standing at its rest translation at the rotation's
/// times. Rotation keys at other times than the translation's are sampled per spec at the knots
/// (a warning says so), as are STEP or CUBICSPLINE rotations. A camera node's rail has the camera's
/// yfov/znear/zfar (a finite zfar: 1000 x znear when infinite). Scale and weights are not carried
/// (a warning). Names: path "<node name or node N>", rail the same.
struct GltfRail {
  RawPath path;
  RawRail rail;
  std::vector<std::string> warnings;
};

/// Converts node `node` of animation `animation`. Errors: kOutOfRange for bad indices,
/// kUnsupported when the animation drives neither its translation nor its rotation.
Result<GltfRail> gltf_node_to_rail(const GltfDocument& doc, std::size_t animation, int node);

/// Options of the exporter.
struct GltfExportOptions {
  /// Key rate (keys per second) for rails that do not follow their path's key times, and for
  /// rotation, scale and yfov keys. > 0 and finite.
  double fps = 60.0;
  /// true: GLB container; false: .gltf JSON with the buffer embedded as a base64 data: URI.
  bool binary = true;
  /// DCC-safe keys: importers that drop CUBICSPLINE tangents and put their own auto-clamped
  /// handles on the key values (Blender 3.x) must still land on the rail. The translation is
  /// then always sampled (also under `keys` timing), and keys are added until a curve through them
  /// with auto-clamped handles (Blender's rule: slopes from the neighbouring keys, handles a
  /// 2.5614th of the interval long, flat at extremes and at the ends, clamped to the
  /// neighbours' values) stays within dcc_tolerance of the path's bounding-box diagonal. The
  /// tangents are still written, for importers that use them. `--keys sampled` on the CLI.
  bool dcc_safe = false;
  double dcc_tolerance = 1e-4;
  /// Most keys one rail's sampled channels may get (about duration x fps, plus its knots and
  /// keys): a longer motion or a higher fps is kLimitExceeded at "/rails/N" before any key is made.
  std::size_t max_keys = 1000000;
  /// Animation name written into the file.
  std::string animation_name = "pathrail";
  /// Up axis of the rails: kZUp converts them back to glTF's Y-up on export (app_to_gltf on every
  /// translation value and tangent, rotation, scale and the nodes' rest transforms).
  GltfUpAxis up_axis = GltfUpAxis::kYUp;
  /// Rail units per glTF metre (finite, > 0; else kOutOfRange): translations, tangents and the
  /// camera's znear/zfar are divided by it. yfov is unchanged.
  double unit_scale = 1.0;
};

/// Exports every rail of `set` (errors located at "/rails/I", I the rail's file index) as a
/// glTF 2.0 asset in memory. Per rail, a node (a perspective camera node with the rail's yfov,
/// znear and a finite zfar when it has a camera) and, in one animation shared by all rails:
///  - translation, CUBICSPLINE: when the rail uses `keys` timing (and not dcc_safe), one key per
///    knot with the Bézier form's tangents (out 3(P1 - P0) / dt, in 3(P3 - P2) / dt), which replays
///    the rail exactly up to float32 rounding (a step path: STEP keys); otherwise the sampled keys
///    below with the rail's exact position and velocity;
///  - rotation, CUBICSPLINE with tangents from the angular velocity (dq/dt = (0, w) q / 2), kept in
///    one hemisphere;
///  - scale (only when some key differs from (1, 1, 1)) and yfov (through KHR_animation_pointer,
///    only when it changes), CUBICSPLINE with one-sided differences as tangents;
///  - time-keyed channels (RawRail::channels) as they are, znear/zfar through the pointer too.
/// The sampled keys: every 1/fps s and the end, the knot times, where the rail passes a knot or a
/// roll/scale/yfov key (with separate in- and out-tangents there), and the middles of intervals
/// that miss the rail by more than a quarter of 1e-6 of its size, 1e-5 rad or 1e-6 rad of yfov
/// (at most 8 times the frame keys plus 1,000); with dcc_safe, more where a tangent-dropping
/// importer would miss (GltfExportOptions::dcc_safe). Beyond max_keys: kLimitExceeded.
/// Times are rail times (seconds) from the rail's start. Errors: kOutOfRange on a negative time or
/// one that does not fit float32, kBadCount when two keys collapse to the same float32 time,
/// kNotFinite on a non-finite value, kOutOfRange on an empty set, bad fps or bad unit_scale. Values
/// are converted from the rails' frame with app_to_gltf (options.up_axis, options.unit_scale).
/// Never throws.
Result<std::string> export_gltf(const RailSet& set, const GltfExportOptions& options = {});

/// Exports rails directly, as built (build_rail on a shared path, or picked from sets), each
/// sampled by BakedRail::sample; errors are located at "/rails/N" with N its place in `rails`. A
/// rail that looks at another rail needs its set for the target's motion: kUnsupported at
/// "/rails/N/orientation/target_rail" (export the set instead); a null rail is kMissingField.
Result<std::string> export_gltf(const std::vector<const BakedRail*>& rails, const GltfExportOptions& options = {});

/// Exports (as export_gltf) and writes `filename` atomically (write_file_atomic): GLB for ".glb",
/// embedded .gltf for ".gltf" (case-insensitive); other extensions are kUnsupported. On any error
/// the old file is untouched. Errors about the file (its extension, and write_file_atomic's) have
/// an empty location and name the file in the message; export errors are export_gltf's.
Status write_gltf_file(const RailSet& set, const std::string& filename, GltfExportOptions options = {});
/// The same for rails given directly (as the export_gltf above).
Status write_gltf_file(const std::vector<const BakedRail*>& rails, const std::string& filename,
                       GltfExportOptions options = {});

// ----- playing an animation frame after frame ----------------------------------------------------

/// Caller-side storage for one frame of a GltfAnimationPlayer, sized once by
/// GltfAnimationPlayer::make_frame (which fills it with the rest values); every sample() then
/// overwrites it in place without allocating.
struct GltfPlayerFrame {
  /// One per animated node, in slot order: ascending node index, as GltfAnimationPose::nodes.
  std::vector<Transform> transforms;
  /// The morph weights of every animated node, slot after slot: node slot i has
  /// GltfAnimationPlayer::weight_count(i) numbers from GltfAnimationPlayer::weight_offset(i).
  std::vector<double> weights;
  /// One per animated camera, ascending camera index, as GltfAnimationPose::cameras.
  std::vector<GltfCamera> cameras;
};

/// Plays one animation of a document: built once from (doc, animation), it resolves every channel
/// to its target's slot and its sampler, and keeps the rest values of the animated nodes and
/// cameras; then sample(time, frame) writes the whole animated state at `time` into caller
/// storage with no allocation, no lookup by node and a cost that depends only on the animation's
/// channels and keys (O(channels x log keys)), not on how many nodes the document has.
///
/// The values are those of sample_gltf_animation, bit for bit (which plays through a player
/// itself): per animated node its rest transform and weights with the animated channels
/// replaced, per animated camera its values with the animated properties replaced.
///
/// The player refers to the document's samplers: `doc` must outlive the player and not change.
/// A built player is immutable; sample() is const and may run on many threads at once, each into
/// its own frame.
class GltfAnimationPlayer {
 public:
  /// An empty player (no animation, no slots; sample() writes nothing).
  GltfAnimationPlayer() = default;

  /// The player of doc.animations[animation]; kOutOfRange when there is no such animation.
  static Result<GltfAnimationPlayer> create(const GltfDocument& doc, std::size_t animation);

  /// Animated nodes (slots of GltfPlayerFrame::transforms).
  std::size_t node_count() const noexcept { return nodes_.size(); }
  /// The node index of node slot `slot` (< node_count()).
  int node(std::size_t slot) const noexcept { return nodes_[slot]; }
  /// The slot of node `node`, or -1 when the animation does not drive it (or there is no such
  /// node). O(1): a table indexed by node, built with the player.
  int node_slot(int node) const noexcept;
  /// Morph weights of node slot `slot`: weight_count(slot) numbers from weight_offset(slot) in
  /// GltfPlayerFrame::weights (0 for a node without morph weights).
  std::size_t weight_offset(std::size_t slot) const noexcept { return weight_offsets_[slot]; }
  std::size_t weight_count(std::size_t slot) const noexcept { return weight_offsets_[slot + 1] - weight_offsets_[slot]; }
  /// All the weights of a frame (the size of GltfPlayerFrame::weights).
  std::size_t weight_total() const noexcept { return rest_weights_.size(); }
  /// Animated cameras (slots of GltfPlayerFrame::cameras).
  std::size_t camera_count() const noexcept { return cameras_.size(); }
  /// The camera index of camera slot `slot` (< camera_count()).
  int camera(std::size_t slot) const noexcept { return cameras_[slot]; }
  /// The slot of camera `camera`, or -1 when the animation does not drive it. O(1).
  int camera_slot(int camera) const noexcept;
  /// The animation's clock: its largest input time, seconds.
  double duration() const noexcept { return duration_; }

  /// A frame sized for this player and holding the rest values (it allocates: call it once).
  GltfPlayerFrame make_frame() const;

  /// Samples every channel at `time` (seconds; each sampler clamps, NaN gives its first key, as
  /// sample_gltf_sampler) into `frame`: every slot gets its rest values, then the animated ones.
  /// Allocation-free. `frame` must have this player's sizes (make_frame): a frame of other sizes
  /// is an assert, and (asserts off) is left unchanged.
  void sample(double time, GltfPlayerFrame& frame) const noexcept;

  /// The same into raw storage: `transforms` has node_count() elements, `weights` weight_total()
  /// numbers, `cameras` camera_count() cameras (each may be null when its count is 0). The cameras'
  /// names are not written (only their numbers and projection kind).
  void sample(double time, Transform* transforms, double* weights, GltfCamera* cameras) const noexcept;

 private:
  // One channel, resolved: its sampler, and where its values go.
  struct Target {
    const GltfSampler* sampler = nullptr;
    GltfTargetPath path = GltfTargetPath::kTranslation;
    GltfCameraProperty property = GltfCameraProperty::kYfov;
    std::size_t slot = 0;            // node slot, or camera slot for kCameraProperty
    std::size_t weight_offset = 0;   // kWeights: first weight in the frame
  };
  friend GltfAnimationPose sample_gltf_animation(const GltfDocument& doc, std::size_t animation, double time);
  // The player without the O(1) tables by node and camera index (what one sample_gltf_animation
  // call needs: its cost stays independent of the document's node count).
  static GltfAnimationPlayer build(const GltfDocument& doc, std::size_t animation, bool index_tables);

  std::vector<Target> targets_;               // per channel, in the animation's order
  std::vector<int> nodes_, cameras_;          // slot -> node / camera index, ascending
  std::vector<int> node_slots_, camera_slots_;  // node / camera index -> slot or -1
  std::vector<Transform> rest_transforms_;    // per node slot
  std::vector<double> rest_weights_;          // every node slot's weights, slot after slot
  std::vector<std::size_t> weight_offsets_ = std::vector<std::size_t>(1, 0);  // node slots + 1
  std::vector<GltfCamera> rest_cameras_;      // per camera slot
  double duration_ = 0.0;
};

}  // namespace pathrail
