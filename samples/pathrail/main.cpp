// pathrail: inspect, convert, evaluate and sample rail files (docs/cli.md).
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "cli_activity.hpp"
#include "cli_common.hpp"
#include "cli_output.hpp"
#include "cli_signals.hpp"
#include "commands.hpp"

namespace pathrail::cli {

const std::vector<Verb>& verbs() {
  static const std::vector<Verb> table = {
      {"inspect", "kinds, segments, lengths, continuity at every join",
       "pathrail inspect FILE [--json] [--tol T]\n"
       "  Prints each path's kind, segment count, parameter span and length per segment, and the\n"
       "  continuity (C^k, G^k with the numbers behind them) at every join; each rail's settings\n"
       "  and its markers (name, key when given, distance along the path).\n"
       "  --json   machine-readable output\n"
       "  --tol T  relative tolerance of the continuity test (default 1e-9)\n"
       "  --max-rail-segments N, --max-follow-work N  build budgets, as for sample\n"
       "pathrail inspect FILE.glb|FILE.gltf [--json]\n"
       "  A glTF file: its animations (duration; per channel its target, interpolation, key count\n"
       "  and time span), nodes (camera, mesh, the animations that drive them) and cameras.\n"
       "  Every other verb that takes a rail file reads a glTF file's animated nodes as rails\n"
       "  (and paths) named ANIMATION/NODE, as convert --to rail writes them.\n",
       run_inspect},
      {"convert", "convert a rail file's paths to bezier (and other formats)",
       "pathrail convert FILE --to bezier [-o OUT]\n"
       "  bezier: writes the same rail file with every path as exact cubic Bezier control points\n"
       "          (step paths stay step), the same times, and the rails kept.\n"
       "pathrail convert FILE.glb|FILE.gltf --to rail [-o OUT]\n"
       "  rail:   a glTF file's animated nodes as a rail file (version 2): per animation and node a\n"
       "          path from its translation keys (CUBICSPLINE as hermite, STEP as step) and a rail\n"
       "          whose time-keyed channels hold its rotation, scale and camera keys as they are.\n"
       "pathrail convert FILE --to gltf [-o OUT.glb|OUT.gltf] [--fps 60] [--max-keys N]\n"
       "                 [--keys cubic|sampled] [--up y|z] [--unit-scale S]\n"
       "  gltf:   every rail as a glTF 2.0 node (a perspective camera node when it has a camera) in\n"
       "          one animation: CUBICSPLINE translation (exact Bezier tangents on keys timing),\n"
       "          rotation, scale and yfov (via KHR_animation_pointer) with the rail's own rates as\n"
       "          tangents, keyed every 1/fps s, where the rail passes a knot or a key, and more\n"
       "          where needed to follow it within 1e-6 of its size, 1e-5 rad and 1e-6 rad of yfov;\n"
       "          time-keyed channels as they are. --max-keys N: most keys per rail (default\n"
       "          1000000; more is exit 1). .glb or .gltf (embedded buffer) by OUT's extension;\n"
       "          without -o the .gltf text goes to stdout.\n"
       "          --keys sampled  DCC-safe keys, for importers that drop the tangents and draw\n"
       "          auto-clamped handles (Blender 3.x): sampled translation, and keys added until\n"
       "          such a curve stays within 1e-4 of the path's size (default cubic).\n"
       "          --up z  the rails are Z-up: (x, y, z) is written as glTF's (x, z, -y) (default y)\n"
       "          --unit-scale S  rail units per glTF metre (> 0, default 1): lengths divided by S\n"
       "          --max-rail-segments N, --max-follow-work N  build budgets, as for sample\n"
       "pathrail convert FILE --to svg [-o OUT.svg] [--plane xy|xz|yz] [--layers LIST] [--path NAME]\n"
       "                 [--tolerance T] [--width PX]\n"
       "  svg:    a picture (SVG 1.1): every path as exact cubic Bezier commands, plus layers:\n"
       "          --layers a comma list of control (authored points), knots (joins by continuity\n"
       "          class), handles (Bezier tangent handles), flat (adaptive polyline, vertex count in\n"
       "          the legend), curvature (heat-map), legend, frames (each rail's local forward and up\n"
       "          axes at evenly spaced times), speed (rail speed heat-map); or all, or none.\n"
       "          Default knots,legend.\n"
       "          --plane  first axis right, second up (default xy)\n"
       "          --tolerance T  of the flat layer (default 1e-3 of the picture's extent)\n"
       "          --path NAME    draw only that path (default all); --width PX (default 960)\n"
       "          Step paths are drawn as their held values (dots and dashed jumps).\n",
       run_convert},
      {"eval", "evaluate a path at parameters, times or distances",
       "pathrail eval FILE [--path NAME] (--param P,... | --time T,... | --distance D,...)\n"
       "               [--derivatives] [--exact] [--format csv|json] [-o OUT]\n"
       "pathrail eval FILE [--path NAME] --nearest X,Y,Z[,X,Y,Z...] [--ambiguity T] [--max-work N]\n"
       "               [--format csv|json]\n"
       "               [-o OUT]\n"
       "  --param     global parameter: segment i covers [i, i+1]; outside [0, n] is bad input on\n"
       "              an open path and wraps on a closed one\n"
       "  --time      the path's own time (its times, or the global parameter), held at the ends\n"
       "  --distance  world units along the path; outside [0, length] is bad input on an open\n"
       "              path and wraps on a closed one; derivatives are the unit tangent and the\n"
       "              curvature vector; --exact refines the table by a Newton step (~1e-9)\n"
       "  columns: param|time|distance, px,py,pz [, dx,dy,dz, ddx,ddy,ddz with --derivatives]\n"
       "  --nearest   the closest point of the path to each point (global and exact): columns\n"
       "              qx,qy,qz (the point), distance (along the path), segment, u, px,py,pz (the\n"
       "              closest point), separation (from the point to it), ambiguous (1 when several\n"
       "              distinct minima are within T of the best: the center of a circle), minima\n"
       "              (how many); --ambiguity T in world units (default 1e-3 of the path length)\n"
       "  --max-work N  budget of --nearest: points x path segments (default 67108864; more is exit 1)\n",
       run_eval},
      {"flatten", "turn every path into a polyline within a tolerance (adaptive)",
       "pathrail flatten FILE --tolerance T [--max-length L] [--max-depth D] [--max-points N] [--stats]\n"
       "                 [-o OUT]\n"
       "  Writes a rail file whose paths are all kind linear, open or closed as the input, with the\n"
       "  same names: each path's adaptive polyline (recursive de Casteljau subdivision), every point\n"
       "  of which is within T of the curve and every point of the curve within T of it.\n"
       "  --tolerance T   largest distance between curve and polyline, world units (> 0)\n"
       "  --max-length L  also split until every polyline edge is at most L long (either may be given)\n"
       "  --max-depth D   most halvings of one Bezier segment (default 20, at most 40)\n"
       "  --max-points N  budget: the most vertices of all output paths together (default 4000000;\n"
       "                  more is exit 1)\n"
       "  --stats         print vertex counts (and uniform sampling's, for the same T) to stderr\n"
       "  A path with times keeps them (each vertex at its time). Rails that are no longer valid on\n"
       "  the polyline (e.g. rotation keys, one per knot) are dropped with a warning. Step paths are\n"
       "  bad input (exit 1): they jump, so they have no polyline.\n",
       run_flatten},
      {"subdivide", "refine every path's points as a subdivision-curve control polygon",
       "pathrail subdivide FILE --levels N [--scheme bspline|chaikin|custom --weights a,b,c] [--limit]\n"
       "                   [--max-points N] [-o OUT]\n"
       "  Treats each path's authored points as a control polygon (open or closed as the path) and\n"
       "  refines it N times; writes a rail file of kind linear paths with the same names.\n"
       "  --scheme bspline  midpoints, then smoothing (1/4, 1/2, 1/4): converges to the uniform cubic\n"
       "                    B-spline of the points (the runtime's bspline kind); default\n"
       "  --scheme chaikin  corner cutting at 1/4 and 3/4: the uniform quadratic B-spline\n"
       "  --scheme custom --weights a,b,c   midpoints, then v'[i] = a v[i-1] + b v[i] + c v[i+1];\n"
       "                    the weights must sum to 1 within 1e-12 (otherwise exit 2)\n"
       "  --levels N        0 .. 24\n"
       "  --limit           move the final points to their limit positions (on the limit curve)\n"
       "  --max-points N    budget: the most points of all output paths together, counted before\n"
       "                    any work (default 4000000; more is exit 1)\n"
       "  Open ends use a reflected phantom neighbour (ends stay fixed for symmetric weights). Times\n"
       "  are dropped (warning); rails no longer valid are dropped (warning); step paths are exit 1.\n",
       run_subdivide},
      {"edit", "move, insert or remove a path's points live (only the touched segments re-bake)",
       "pathrail edit FILE [--path NAME] (--move K X,Y,Z | --insert K X,Y,Z | --remove K | --insert-at D)...\n"
       "              [--stats] [--max-work N] -o OUT\n"
       "  Applies the edits in order to one path (the only one, or --path NAME) through the live\n"
       "  editing API, which re-bakes only the segments each edit touches, and writes the file with\n"
       "  the edited path (the other paths and the rails unchanged).\n"
       "  --move K X,Y,Z    point K moves there (a bezier path's control point K)\n"
       "  --insert K X,Y,Z  a new point at index K (0 .. points; bezier: a new anchor at knot K,\n"
       "                    1 .. knots - 1, splitting that segment); a path with times gets the time\n"
       "                    halfway between its neighbours', a hermite path the Catmull-Rom tangent\n"
       "  --remove K        point K removed (bezier: anchor K with its handles)\n"
       "  --insert-at D     a new point D along the path, keeping its shape as far as the kind\n"
       "                    allows (exactly for linear, bezier and timed hermite paths)\n"
       "  X,Y for a 2D path. Markers and keys placed at knots follow their knots; a rail keyed at a\n"
       "  removed knot, or no longer valid on the edited path, is dropped (a warning on stderr).\n"
       "  --stats           one stderr line per edit: how many segments it re-baked\n"
       "  --max-work N      budget: edits x (the path's points + 1) (default 1073741824; more is exit 1)\n"
       "  A bad edit (index out of range, non-finite, too few points left, times no longer\n"
       "  increasing, a repeated point the kind cannot take) is exit 1, naming the edit; nothing is\n"
       "  written.\n",
       run_edit},
      {"sample", "sample a rail frame by frame: time, distance, transform, camera",
       "pathrail sample FILE [--rail NAME] [--fps 60] [--start S] [--frames N | --duration S]\n"
       "                [--format csv|json] [--velocity | --crossings [--max-crossings N]]\n"
       "                [--max-rail-segments N] [--max-follow-work N] [-o OUT]\n"
       "  Frame k is at time start + k / fps. --frames N gives k = 0 .. N-1; --duration S gives\n"
       "  k = 0 .. floor(S fps + 1e-9); neither gives the rail's whole duration that way.\n"
       "  --start defaults to when the rail's motion begins (timing start; for keys timing the\n"
       "  path's first time plus start).\n"
       "  columns: frame,time,distance,px,py,pz,qx,qy,qz,qw,sx,sy,sz [,yfov with a camera]\n"
       "           [,vx,vy,vz,wx,wy,wz with --velocity: world units/s and rad/s]\n"
       "  --crossings  instead of the frames, the rail's marker crossings over the same frames:\n"
       "           columns frame,time,marker,name,direction,distance. A marker the rail arrives\n"
       "           at between frame k-1 and frame k (or exactly at frame k) is reported at frame k,\n"
       "           in travel order; frame 0 reports none. direction is 1 forward, -1 backward;\n"
       "           distance is the marker's along the path; marker its index in the rail's list.\n"
       "  --max-crossings N  budget for --crossings: refused (exit 1) before any crossing is listed\n"
       "           when markers x (laps travelled + 2 x stretches) passes N (default 10000000)\n"
       "  --max-rail-segments N  budget: rails built x their path's segments (default 4194304)\n"
       "  --max-follow-work N    budget: a follow rail's bake samples x its path's segments\n"
       "                         (default 134217728); over a budget is exit 1\n"
       "  Rows are written as they are computed: memory stays bounded whatever the frame count.\n"
       "pathrail sample FILE [--rail NAME] --at-distance D,... [--format csv|json] [-o OUT]\n"
       "  The rail placed at distances along its path instead of times (no timing: time 0): one\n"
       "  row per distance, the same columns without velocities. Open paths clamp to [0, L],\n"
       "  closed paths wrap. Not for a rail that looks at another rail (its target moves in time).\n"
       "pathrail sample FILE.glb|FILE.gltf [--animation NAME|INDEX] [--fps 60] [--start S]\n"
       "                [--frames N | --duration S] [--format csv|json] [--up y|z] [--unit-scale S]\n"
       "                [--camera] [--max-rows N] [-o OUT]\n"
       "  One row per frame and animated node (ascending node index), sampled per the glTF spec;\n"
       "  --up z gives Z-up values (glTF (x, y, z) as (x, -z, y)); --unit-scale S multiplies\n"
       "  translations by S (units per glTF metre, > 0, default 1).\n"
       "  --start defaults to 0, the duration to the animation's last key time; --animation may be\n"
       "  left out when the file has one animation; a name several animations share picks none\n"
       "  (exit 1, listing them: give the index).\n"
       "  --max-rows N  budget: frames x (animated nodes + animated cameras), refused (exit 1)\n"
       "           before any row is sampled when over N (default 50000000)\n"
       "  Rows are written as they are computed: memory stays bounded whatever the frame count.\n"
       "  columns: frame,time,node,px,py,pz,qx,qy,qz,qw,sx,sy,sz (rest values where not animated)\n"
       "           [,weights: the node's morph weights, with --format json]\n"
       "  With --rail ANIMATION/NODE the node is sampled as the rail it converts to (convert --to\n"
       "  rail), with the rail columns.\n"
       "  --camera appends yfov,znear,zfar: a camera node's values (animated or its camera's; zfar 0\n"
       "           = infinite), empty for other nodes; camera nodes that only zoom get rows too.\n",
       run_sample},
      {"compare", "compare two golden-frame files (CSV or JSON from sample)",
       "pathrail compare A B [--tol T]\n"
       "  Exit 0 when every value agrees within T (absolute, default 0; quaternions equal up to\n"
       "  sign), 1 when they differ (prints the first frame and column), 2 on trouble.\n",
       run_compare},
      {"demo", "run the main job on the shipped example",
       "pathrail demo [--out DIR] [--input FILE]\n"
       "  Builds the shipped camera rail, writes its Bezier form and inspection report into DIR\n"
       "  (default ./pathrail-demo) and prints where they are; also the rails as DIR/camera_rail.glb.\n",
       run_demo},
  };
  return table;
}

namespace {

// How every verb writes its output (docs/cli.md), appended to the usage of the verbs with -o.
constexpr const char* kOutputNote =
    "output:\n"
    "  -o OUT is written whole or not at all: a temporary .OUT.tmp.XXXXXX next to it (OUT's name cut\n"
    "  to 243 bytes in it), renamed over OUT; a symbolic link at OUT is replaced by the file, not\n"
    "  followed. A FIFO or a character device at OUT (/dev/null, a terminal) is written into\n"
    "  instead, not atomically (a FIFO only while a process reads it); a block device is refused.\n"
    "  A write error (full disk, -o /dev/full) is exit 1; on standard output too, where a reader\n"
    "  that goes away (| head) ends the command quietly with exit 141.\n";

}  // namespace

int print_usage(const char* verb_name, bool to_stderr) {
  for (const Verb& v : verbs())
    if (std::string(v.name) == verb_name) {
      std::string text = v.usage;
      if (text.find("-o ") != std::string::npos) text += kOutputNote;
      if (to_stderr) write_stderr(text);
      else write_stdout(text);
      return to_stderr ? kExitUsage : kExitOk;
    }
  return kExitUsage;
}

namespace {

std::string overview() {
  std::string text = "usage: pathrail VERB [options]   (pathrail VERB --help for details)\n\nverbs:\n";
  for (const Verb& v : verbs()) text += strprintf("  %-10s %s\n", v.name, v.summary);
  return text + "\nexit codes: 0 success, 1 bad input or output that cannot be written, 2 bad usage\n" + kOutputNote;
}

std::string prefix(const std::string& verb) { return verb.empty() ? "pathrail: " : "pathrail " + verb + ": "; }

// A CliExit's message, one escaped line: bad input as it is ("FILE: location: message", which
// names the file), anything else after the verb (docs/cli.md).
void report(const std::string& verb, const CliExit& e) {
  if (e.message.empty()) return;
  if (e.code == kExitBadInput && !e.name_verb) print_error_line(e.message);
  else print_error_line(prefix(verb) + e.message);
  if (e.code == kExitUsage) print_error_line("see 'pathrail " + verb + " --help'");
}

// Runs `body` (a verb, or the overview) with every way out turned into an exit status: the
// output checked as it is written and once more when closed, running out of memory reported with
// the file and the step (cli_activity.hpp), never an exception or a terminate.
template <typename Body>
int guarded(const std::string& verb, Body body) {
  try {
    const int code = body();
    finish_stdout();
    return code;
  } catch (const CliExit& e) {
    report(verb, e);
    return e.code;
  } catch (const std::bad_alloc&) {
    print_error_line(out_of_memory_message(verb));
    return kExitBadInput;
  } catch (const std::exception& e) {
    print_error_line(prefix(verb) + e.what());
    return kExitBadInput;
  }
}

}  // namespace

}  // namespace pathrail::cli

int main(int argc, char** argv) {
  using namespace pathrail::cli;
  install_signal_handlers();
  if (argc < 2) {
    write_stderr(overview());
    return kExitUsage;
  }
  const std::string verb = argv[1];
  if (verb == "--help" || verb == "-h" || verb == "help") {
    return guarded("", [] {
      write_stdout(overview());
      return kExitOk;
    });
  }
  const Argv args(argv + 2, argv + argc);
  for (const Verb& v : verbs()) {
    if (verb != v.name) continue;
    return guarded(verb, [&] {
      for (const std::string& a : args)
        if (a == "--help" || a == "-h") return print_usage(v.name, false);
      return v.run(args);
    });
  }
  print_error_line("pathrail: unknown verb '" + verb + "'");
  write_stderr(overview());
  return kExitUsage;
}
