#include "sim/cli/scene_command.h"

#include <cstdio>
#include <filesystem>
#include <map>

#include "scenes/gltf_io.h"
#include "scenes/input_error.h"
#include "scenes/scenario_loader.h"
#include "sim/cli/cli_checks.h"
#include "sim/output/output_dir.h"

namespace etasim {
namespace {

struct SceneArgs {
  std::string scenario, out;
  double time = 0.0;
};

Scenario Load(const std::string& path) {
  return path.empty() || path == "default" ? DefaultScenario() : LoadScenario(path);
}

void Export(const SceneArgs& a) {
  const OutputFile out(a.out, "OUT");
  const auto ext = std::filesystem::path(out.path()).extension();
  if (ext != ".glb" && ext != ".gltf")
    ThrowInputError("", 0, "OUT", "'" + a.out + "' must end in .glb or .gltf");
  const Scenario s = Load(a.scenario);
  const Scene scene = BuildScene(s);
  out.Replace([&](const std::string& temporary) { ExportGltf(scene, a.time, temporary); });
  std::printf("%s: %zu instances, %zu triangles at t = %.2f s -> %s\n", s.name.c_str(),
              scene.instances.size() - 1, scene.TriangleCount(), a.time, a.out.c_str());
}

void Info(const SceneArgs& a) {
  const Scenario s = Load(a.scenario);
  const Scene scene = BuildScene(s);
  std::printf("scenario %s (%s), sha256 %s\n", s.name.c_str(), s.file.c_str(), s.sha256.c_str());
  std::printf("%zu triangles, %zu static meshes, %zu moving actors\n", scene.TriangleCount(),
              scene.static_meshes.size(), scene.actors.size());
  std::map<InstanceId, size_t> tris;
  for (const auto& m : scene.static_meshes) tris[m.instance] += m.mesh.triangles.size();
  for (const auto& act : scene.actors)
    for (const auto& p : act->parts()) tris[act->instance()] += p.mesh.triangles.size();
  std::printf("%4s  %-18s %-22s %8s %s\n", "id", "class", "name", "tris", "moving");
  for (size_t i = 1; i < scene.instances.size(); ++i) {
    const auto& in = scene.instances[i];
    std::printf("%4zu  %-18s %-22s %8zu %s\n", i, std::string(ClassName(in.cls)).c_str(),
                in.name.c_str(), tris[InstanceId(i)], in.moving ? "yes" : "no");
  }
}

}  // namespace

void AddSceneCommand(CLI::App& app) {
  CLI::App* scene = app.add_subcommand("scene", "Inspect or export the scene a scenario builds");
  scene->require_subcommand(1);
  auto args = std::make_shared<SceneArgs>();
  CLI::App* exp = scene->add_subcommand(
      "export", "Write the built scene as glTF 2.0 (.glb or .gltf) for any viewer");
  exp->add_option("scenario", args->scenario, "Scenario YAML ('default' for the built-in one)")
      ->required();
  exp->add_option("out", args->out, "Output .glb or .gltf")->required();
  exp->add_option("--time,-t", args->time, "Pose moving people and doors at this time, s")
      ->check(FiniteRange(0.0, 1e6));
  exp->callback([args] { Export(*args); });
  CLI::App* info = scene->add_subcommand(
      "info", "List the instances, classes and triangle counts of a scenario");
  info->add_option("scenario", args->scenario, "Scenario YAML ('default' for the built-in one)")
      ->required();
  info->callback([args] { Info(*args); });
}

}  // namespace etasim
