// pathrail: inspect, convert, evaluate and sample rail files (DESIGN.md §7).
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"

namespace pathrail::cli {

const std::vector<Verb>& verbs() {
  static const std::vector<Verb> table = {
      {"inspect", "kinds, segments, lengths, continuity at every join",
       "pathrail inspect FILE [--json] [--tol T]\n"
       "  Prints each path's kind, segment count, parameter span and length per segment, and the\n"
       "  continuity (C^k, G^k with the numbers behind them) at every join; each rail's settings.\n"
       "  --json   machine-readable output\n"
       "  --tol T  relative tolerance of the continuity test (default 1e-9)\n",
       run_inspect},
      {"convert", "convert a rail file's paths to bezier (and other formats)",
       "pathrail convert FILE --to bezier [-o OUT]\n"
       "  bezier: writes the same rail file with every path as exact cubic Bezier control points\n"
       "          (step paths stay step), the same times, and the rails kept.\n",
       run_convert},
      {"eval", "evaluate a path at parameters or times",
       "pathrail eval FILE [--path NAME] (--param P,... | --time T,...) [--derivatives]\n"
       "               [--format csv|json] [-o OUT]\n"
       "  --param  global parameter: segment i covers [i, i+1]; outside [0, n] is bad input on an\n"
       "           open path and wraps on a closed one\n"
       "  --time   the path's own time (its times, or the global parameter), held at the ends\n"
       "  columns: param|time, px,py,pz [, dx,dy,dz, ddx,ddy,ddz with --derivatives]\n",
       run_eval},
      {"demo", "run the main job on the shipped example",
       "pathrail demo [--out DIR] [--input FILE]\n"
       "  Builds the shipped camera rail, writes its Bezier form and inspection report into DIR\n"
       "  (default ./pathrail-demo) and prints where they are.\n",
       run_demo},
  };
  return table;
}

int print_usage(const char* verb_name, bool to_stderr) {
  for (const Verb& v : verbs())
    if (std::string(v.name) == verb_name) {
      std::fputs(v.usage, to_stderr ? stderr : stdout);
      return to_stderr ? kExitUsage : kExitOk;
    }
  return kExitUsage;
}

namespace {
void print_overview(std::FILE* out) {
  std::fputs("usage: pathrail VERB [options]   (pathrail VERB --help for details)\n\nverbs:\n", out);
  for (const Verb& v : verbs()) std::fprintf(out, "  %-10s %s\n", v.name, v.summary);
  std::fputs("\nexit codes: 0 success, 1 bad input, 2 bad usage\n", out);
}
}  // namespace

}  // namespace pathrail::cli

int main(int argc, char** argv) {
  using namespace pathrail::cli;
  if (argc < 2) {
    print_overview(stderr);
    return kExitUsage;
  }
  const std::string verb = argv[1];
  if (verb == "--help" || verb == "-h" || verb == "help") {
    print_overview(stdout);
    return kExitOk;
  }
  const Argv args(argv + 2, argv + argc);
  for (const Verb& v : verbs()) {
    if (verb != v.name) continue;
    try {
      for (const std::string& a : args)
        if (a == "--help" || a == "-h") return print_usage(v.name, false);
      return v.run(args);
    } catch (const CliExit& e) {
      // Bad input is one line, "FILE: location: message" (DESIGN.md §7); usage errors name the verb.
      if (e.code == kExitBadInput && !e.message.empty()) std::cerr << e.message << "\n";
      if (e.code != kExitBadInput && !e.message.empty()) std::cerr << "pathrail " << verb << ": " << e.message << "\n";
      if (e.code == kExitUsage) std::cerr << "see 'pathrail " << verb << " --help'\n";
      return e.code;
    } catch (const std::exception& e) {
      std::cerr << "pathrail " << verb << ": " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  std::cerr << "pathrail: unknown verb '" << verb << "'\n";
  print_overview(stderr);
  return kExitUsage;
}
