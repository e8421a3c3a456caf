// The glTF side of the `pathrail` verbs: `convert --to gltf`, `sample FILE.glb|.gltf`, and the demo's
// glTF output (docs/cli.md).
#pragma once

#include <optional>
#include <string>

#include "cli_common.hpp"
#include "pathrail/json.hpp"
#include "pathrail/rail/rail_builder.hpp"

namespace pathrail::cli {

/// True when `filename` ends in .glb or .gltf (case-insensitive).
bool is_gltf_filename(const std::string& filename);

/// `convert RAILS.json --to gltf [-o OUT.glb|OUT.gltf] [--fps F]`: every rail of the file as one
/// glTF asset; without -o the embedded .gltf text goes to stdout. Bad input exits 1.
int convert_to_gltf(const Args& args, const std::string& filename);

/// The default of `sample FILE.glb --max-rows N`: frames x (animated nodes + animated cameras).
inline constexpr unsigned long long kDefaultMaxGltfRows = 50000000;

/// `sample FILE.glb|.gltf [--animation NAME|INDEX] [--fps] [--start] [--frames|--duration]
/// [--format csv|json] [--max-rows N] [-o OUT]`: one row per frame and animated node (ascending
/// node index), columns frame,time,node,px,py,pz,qx,qy,qz,qw,sx,sy,sz; json adds each node's
/// morph `weights`. Refused (exit 1) before any work when frames x (animated nodes + animated
/// cameras) passes --max-rows; a name shared by several animations is exit 1 listing them. Rows
/// are written as they are sampled.
int sample_gltf(const Args& args, const std::string& filename, double fps, std::optional<double> start,
                long long frames, std::optional<double> duration, const std::string& format);

/// A glTF file as a rail file: every animation's animated nodes (moved, or whose camera it animates)
/// as paths and rails named "<animation>/<node>" (gltf_node_to_rail: translation keys as the path,
/// the rest as time-keyed channels). `args` may give --up and --unit-scale. Bad input exits 1.
RailFile load_gltf_rail_file(const std::string& filename, const Args* args = nullptr);

/// `inspect FILE.glb|.gltf [--json]`: the asset's animations (channels, targets, interpolation,
/// key counts, time spans, duration), its nodes (what animates them, camera) and cameras.
int inspect_gltf(const Args& args, const std::string& filename);

/// Writes every rail of `set` to `filename` (.glb or .gltf); bad input (exit 1) on failure.
void write_rails_gltf(const RailSet& set, const std::string& filename);

}  // namespace pathrail::cli
