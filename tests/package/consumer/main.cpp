// A program outside the pathrail tree, built against the installed package.
#include <cstdio>

#include "pathrail/json.hpp"
#include "pathrail/path/path_builder.hpp"

int main() {
  const char* text = R"({"pathrail": 1, "paths": [{"name": "line", "kind": "linear", "points": [[0, 0, 0], [3, 0, 0]]}]})";
  pathrail::Result<pathrail::RailFile> file = pathrail::read_rail_json(text);
  if (!file) {
    std::printf("error: %s\n", file.status().to_string().c_str());
    return 1;
  }
  pathrail::Result<pathrail::BakedPath> path = pathrail::build_path(file->paths[0]);
  if (!path) return 1;
  std::printf("length %g\n", path->length());
  return 0;
}
