// The glTF side of the `pathrail` command: convert --to gltf, sample a glTF file, demo's glTF.
#include <string>

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "../cli/cli_runner.hpp"
#include <nlohmann/json.hpp>

#include "bad_gltf_template.hpp"
#include "pathrail/gltf.hpp"
#include "pathrail/json.hpp"

namespace {
const std::string kSamples = std::string(PATHRAIL_SOURCE_DIR) + "/samples/data/";
const std::string kGltf = std::string(PATHRAIL_TEST_DATA) + "/gltf/";
}  // namespace

// One test case (subcases inside): cli_runner names its capture files by a per-process counter, so
// separate ctest processes in one output folder would race for them.
TEST_CASE("the pathrail command on glTF") {
SUBCASE("convert --to gltf writes a glb that samples back") {
  const std::string out = std::string(PATHRAIL_TEST_OUTPUT) + "/cli_rail.glb";
  const CliResult r = run_cli("convert '" + kSamples + "camera_rail.json' --to gltf -o '" + out + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(pathrail::read_gltf_file(out).ok());
  const CliResult s = run_cli("sample '" + out + "' --animation 0 --frames 3");
  INFO(s.err);
  REQUIRE(s.exit_code == 0);
  CHECK(s.out.rfind("frame,time,node,px,py,pz,qx,qy,qz,qw,sx,sy,sz\n", 0) == 0);
  CHECK(s.out.find("\n2,0.03333333333333333,1,") != std::string::npos);  // frame 2 of node 1
  const CliResult text = run_cli("convert '" + kSamples + "camera_rail.json' --to gltf");
  CHECK(text.exit_code == 0);
  CHECK(text.out.find("\"KHR_animation_pointer\"") != std::string::npos);
  CHECK(run_cli("convert '" + kSamples + "camera_rail.json' --to gltf -o out.txt").exit_code == 2);
}

SUBCASE("sample on glTF files: animation choice, weights, errors") {
  const std::string interp = kGltf + "InterpolationTest/glTF-Binary/InterpolationTest.glb";
  CHECK(run_cli("sample '" + interp + "'").exit_code == 1);  // 9 animations: must choose
  const CliResult byname = run_cli("sample '" + interp + "' --animation 'Linear Translation' --fps 1");
  REQUIRE(byname.exit_code == 0);
  CHECK(byname.out.find("\n0,0,10,") != std::string::npos);
  const CliResult missing = run_cli("sample '" + interp + "' --animation 42");
  CHECK(missing.exit_code == 1);
  CHECK(missing.err.find("animations: no animation") != std::string::npos);
  const CliResult morph = run_cli("sample '" + kGltf + "SimpleMorph/glTF-Embedded/SimpleMorph.gltf' --format json --frames 2");
  REQUIRE(morph.exit_code == 0);
  CHECK(morph.out.find("\"weights\"]") != std::string::npos);
  CHECK(morph.out.find("[0, 0]]") != std::string::npos);
  const std::string bad = write_temp_file("bad.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"animations\": 3}");
  const CliResult b = run_cli("sample '" + bad + "'");
  CHECK(b.exit_code == 1);
  CHECK(b.err.find("bad.gltf: animations: expected an array") != std::string::npos);
}

SUBCASE("--up and --unit-scale on convert --to gltf and sample") {
  const std::string interp = kGltf + "InterpolationTest/glTF-Binary/InterpolationTest.glb";
  const CliResult y = run_cli("sample '" + interp + "' --animation 'Linear Translation' --fps 1 --frames 1");
  const CliResult z = run_cli("sample '" + interp + "' --animation 'Linear Translation' --fps 1 --frames 1 --up z --unit-scale 100");
  INFO(z.err);
  REQUIRE(y.exit_code == 0);
  REQUIRE(z.exit_code == 0);
  CHECK(y.out != z.out);
  CHECK(run_cli("sample '" + interp + "' --animation 0 --up x").exit_code == 2);
  CHECK(run_cli("sample '" + interp + "' --animation 0 --unit-scale 0").exit_code == 2);
  CHECK(run_cli("sample '" + interp + "' --animation 0 --unit-scale abc").exit_code == 2);
  CHECK(run_cli("sample '" + kSamples + "camera_rail.json' --up z").exit_code == 2);
  const std::string out = std::string(PATHRAIL_TEST_OUTPUT) + "/cli_rail_zup.glb";
  const CliResult c = run_cli("convert '" + kSamples + "camera_rail.json' --to gltf --up z --unit-scale 100 -o '" + out + "'");
  INFO(c.err);
  REQUIRE(c.exit_code == 0);
  pathrail::GltfReadOptions options;
  options.up_axis = pathrail::GltfUpAxis::kZUp;
  options.unit_scale = 100.0;
  CHECK(pathrail::read_gltf_file(out, options).ok());
  CHECK(run_cli("convert '" + kSamples + "camera_rail.json' --to gltf --unit-scale -1").exit_code == 2);
  CHECK(run_cli("convert '" + kSamples + "camera_rail.json' --to gltf --up q").exit_code == 2);
  CHECK(run_cli("convert '" + kSamples + "camera_rail.json' --to bezier --up z").exit_code == 2);
}

SUBCASE("inspect, convert --to rail|bezier and the rail verbs read glTF files") {
  const std::string box = kGltf + "BoxAnimated/glTF-Binary/BoxAnimated.glb";
  const CliResult text = run_cli("inspect '" + box + "'");
  INFO(text.err);
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.find("1 animations") != std::string::npos);
  CHECK(text.out.find("channel 0: node 2 rotation, LINEAR, 2 keys, 1.25 .. 2.5 s") != std::string::npos);
  CHECK(text.out.find("node 0: animated by 0") != std::string::npos);
  const CliResult json = run_cli("inspect '" + box + "' --json");
  REQUIRE(json.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(json.out);
  CHECK(j["animations"][0]["channels"].size() == 2);
  CHECK(j["animations"][0]["channels"][1]["keys"] == 4);
  // Converted: a rail file (version 2) that reads back and samples as the file's animation does.
  const CliResult rails = run_cli("convert '" + box + "' --to rail");
  INFO(rails.err);
  REQUIRE(rails.exit_code == 0);
  pathrail::Result<pathrail::RailFile> file = pathrail::read_rail_json(rails.out);
  INFO(file.status().to_string());
  REQUIRE(file.ok());
  REQUIRE(file->rails.size() == 2);
  CHECK(file->rails[0].name == "animation 0/node 0");
  CHECK(file->rails[1].channels.rotation.times.size() == 2);
  const CliResult bezier = run_cli("convert '" + box + "' --to bezier");
  REQUIRE(bezier.exit_code == 0);
  CHECK(bezier.out.find("\"kind\": \"bezier\"") != std::string::npos);
  // A rail verb on a glTF file: its animated node as a rail, sampled at the file's times.
  const CliResult sampled = run_cli("sample '" + box + "' --rail 'animation 0/node 2' --fps 1 --frames 3");
  INFO(sampled.err);
  REQUIRE(sampled.exit_code == 0);
  CHECK(sampled.out.find("frame,time,distance,") == 0);
  CHECK(run_cli("eval '" + box + "' --path 'animation 0/node 0' --time 0.5").exit_code == 0);
  // Errors keep the rules: a bad glTF is exit 1 naming the file; an unknown target exit 2.
  const std::string missing = std::string(PATHRAIL_TEST_OUTPUT) + "/no-such-file.glb";
  const CliResult gone = run_cli("inspect '" + missing + "'");
  CHECK(gone.exit_code == 1);
  CHECK(gone.err.find("no-such-file.glb") != std::string::npos);
  CHECK(run_cli("convert '" + box + "' --to nonsense").exit_code == 2);
  CHECK(run_cli("convert '" + kSamples + "camera_rail.json' --to gltf --max-keys 10").exit_code == 1);
  CHECK(run_cli("convert '" + kSamples + "camera_rail.json' --to gltf --max-keys x").exit_code == 2);
  CHECK(run_cli("convert '" + kSamples + "camera_rail.json' --to gltf --keys sampled").exit_code == 0);
  CHECK(run_cli("convert '" + kSamples + "camera_rail.json' --to gltf --keys linear").exit_code == 2);
  CHECK(run_cli("convert '" + kSamples + "camera_rail.json' --to bezier --keys sampled").exit_code == 2);
  CHECK(run_cli("convert '" + kSamples + "camera_rail.json' --to bezier --max-keys 10").exit_code == 2);
}

SUBCASE("sample FILE.glb --camera appends yfov,znear,zfar for camera nodes") {
  // A rail file with a camera whose yfov is keyed, exported, then sampled as glTF with --camera.
  const std::string out = std::string(PATHRAIL_TEST_OUTPUT) + "/cli_camera.glb";
  REQUIRE(run_cli("convert '" + kSamples + "camera_rail.json' --to gltf -o '" + out + "'").exit_code == 0);
  const CliResult plain = run_cli("sample '" + out + "' --frames 2");
  const CliResult cam = run_cli("sample '" + out + "' --frames 2 --camera");
  INFO(cam.err);
  REQUIRE(plain.exit_code == 0);
  REQUIRE(cam.exit_code == 0);
  CHECK(cam.out.find("frame,time,node,px,py,pz,qx,qy,qz,qw,sx,sy,sz,yfov,znear,zfar\n") == 0);
  CHECK(plain.out.find("frame,time,node,px,py,pz,qx,qy,qz,qw,sx,sy,sz\n") == 0);
  CHECK(cam.out.find(",500\n") != std::string::npos);  // the demo camera's zfar, last
  CHECK(run_cli("sample '" + kSamples + "camera_rail.json' --camera").exit_code == 2);
}

SUBCASE("sample FILE.glb --max-rows: frames x (animated nodes + cameras), at the budget and one under") {
  // Nodes 0 and 2 moved, camera 0 (on node 2) zoomed: 3 per frame.
  nlohmann::json j = gltf_bad::base();
  j["cameras"] = nlohmann::json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}});
  j["nodes"][2]["camera"] = 0;
  j["animations"][0]["samplers"].push_back({{"input", 0}, {"output", 0}});
  j["animations"][0]["channels"].push_back({{"sampler", 0}, {"target", {{"node", 2}, {"path", "translation"}}}});
  j["animations"][0]["channels"].push_back(
      {{"sampler", 2},
       {"target", {{"path", "pointer"}, {"extensions", {{"KHR_animation_pointer", {{"pointer", "/cameras/0/perspective/yfov"}}}}}}}});
  const std::string file = write_temp_file("budget_rows.gltf", j.dump());
  const CliResult at = run_cli("sample '" + file + "' --frames 4 --max-rows 12 --camera");
  INFO(at.err);
  REQUIRE(at.exit_code == 0);
  CHECK(at.out.rfind("frame,time,node,px,py,pz,qx,qy,qz,qw,sx,sy,sz,yfov,znear,zfar\n", 0) == 0);
  std::size_t lines = 0;
  for (char c : at.out) lines += c == '\n';
  CHECK(lines == 1 + 4 * 2);  // the header, 2 node rows per frame
  const CliResult over = run_cli("sample '" + file + "' --frames 4 --max-rows 11");
  CHECK(over.exit_code == 1);
  CHECK(over.out.empty());
  CHECK(over.err.find("budget_rows.gltf: animations[0]: 4 frames x 3 animated nodes and cameras = 12 rows, more than the "
                      "budget of 11 (--max-rows N raises it)") != std::string::npos);
  CHECK(run_cli("sample '" + file + "' --frames 4 --max-rows 12 --format json").exit_code == 0);
  CHECK(run_cli("sample '" + file + "' --frames 4 --max-rows 11 --format json -o '" + std::string(PATHRAIL_TEST_OUTPUT) +
                "/rows.json'").exit_code == 1);
  for (const char* bad : {"abc", "-1", "1.5", ""})
    CHECK(run_cli("sample '" + file + "' --max-rows '" + std::string(bad) + "'").exit_code == 2);
  CHECK(run_cli("sample '" + kSamples + "camera_rail.json' --max-rows 10").exit_code == 2);  // rail files: no
  // The default (5e7) passes ordinary files.
  CHECK(run_cli("sample '" + file + "' --duration 100").exit_code == 0);
}

SUBCASE("sample --animation NAME shared by several animations is exit 1 naming them") {
  nlohmann::json j = gltf_bad::base();
  j["animations"][0]["name"] = "walk";
  j["animations"].push_back(j["animations"][0]);
  const std::string file = write_temp_file("same_names.gltf", j.dump());
  const CliResult r = run_cli("sample '" + file + "' --animation walk --frames 1");
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("animations: 2 animations are named 'walk' (animations[0], animations[1]); choose one with --animation "
                   "INDEX") != std::string::npos);
  const CliResult one = run_cli("sample '" + file + "' --animation 1 --frames 1");
  INFO(one.err);
  CHECK(one.exit_code == 0);
  CHECK(one.err.find("warning: animations[1].name: 'walk' is also the name of animations[0]") != std::string::npos);
}

SUBCASE("demo also writes the rails as glTF") {
  const std::string dir = std::string(PATHRAIL_TEST_OUTPUT) + "/demo-gltf";
  const CliResult r = run_cli("demo --out '" + dir + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("camera_rail.glb") != std::string::npos);
  CHECK(pathrail::read_gltf_file(dir + "/camera_rail.glb").ok());
}
}
