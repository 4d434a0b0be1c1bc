#include "test_support.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "scenes/person.h"
#include "scenes/yaml_reader.h"
#include "sim/engine/frame_source.h"

namespace etasim::test {

ScenarioDetection DetectOnScenario(const std::string& yaml, double t, bool clean,
                                   const std::string& detector) {
  FrameSourceOptions o;
  o.frames = 1, o.start = t, o.clean = clean;
  const auto src = OpenScenarioSource(ParseScenario(yaml, "test.yaml"), o);
  const SourceFrame f = src->Get(0);
  auto det = MakeDetector(detector, nullptr, src->mounting());
  ScenarioDetection r;
  r.d = det->Detect(f.observed);
  r.e = Evaluate(r.d, *f.truth, *src->scene(), f.observed.intrinsics);
  return r;
}

std::shared_ptr<Scene> EmptyScene() {
  auto s = std::make_shared<Scene>();
  s->materials = MaterialLibrary::Default();
  s->instances.push_back({SemanticClass::kNone, "none", false});
  return s;
}

InstanceId AddBox(Scene& scene, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                  SemanticClass cls, const std::string& material) {
  const InstanceId id = scene.AddInstance(cls, std::string(ClassName(cls)));
  scene.AddMesh(MakeBox(lo, hi), id, cls, *scene.materials.Find(material));
  return id;
}

InstanceId AddWalkingPerson(Scene& scene, double y0, double y1, double speed) {
  PersonSpec spec;
  spec.path = {{0.0, y0}, {0.0, y1}};
  spec.speed = speed;
  const InstanceId id = scene.AddInstance(SemanticClass::kPerson, "person_0", true);
  const MaterialId m = *scene.materials.Find("skin");
  scene.actors.push_back(std::make_unique<Person>(id, spec, scene.floor, m, m, m));
  return id;
}

std::shared_ptr<Scene> WallScene(double distance, const std::string& material) {
  auto s = EmptyScene();
  const float y = static_cast<float>(distance);
  AddBox(*s, {-10, y, -5}, {10, y + 0.2f, 5}, SemanticClass::kWall, material);
  return s;
}

Eigen::Isometry3d CameraLookingForward(double height, double pitch) {
  BodyMountOptions m;
  m.height = height;
  m.pitch = pitch;
  m.forward = 0.0;
  return MountPose(m);
}

MountedCamera AtRest(const Eigen::Isometry3d& X_WC) {
  return {X_WC, Eigen::Vector3d::Zero()};
}

BufferPair RenderTwice(const RayCaster& caster, const Eigen::Isometry3d& X_WC,
                       const std::function<void(GeometryPassOptions&)>& reference,
                       const std::function<void(GeometryPassOptions&)>& candidate) {
  const KinectV1 sensor(KinectOptions{}, 1);
  GeometryPassOptions a = sensor.geometry_options(), b = a;
  reference(a);
  candidate(b);
  BufferPair out;
  RunGeometryPass(caster, sensor.rays(), X_WC, a, out.reference);
  RunGeometryPass(caster, sensor.rays(), X_WC, b, out.candidate);
  return out;
}

namespace {
template <class T>
bool SameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}
}  // namespace

void ExpectSameBuffers(const BufferPair& pair, const std::string& what) {
  const GeometryBuffer &a = pair.reference, &b = pair.candidate;
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
#define EXPECT_SAME_ARRAY(field) \
  EXPECT_TRUE(SameBytes(a.field, b.field)) << #field " differs " << what
  EXPECT_SAME_ARRAY(gt_depth);
  EXPECT_SAME_ARRAY(instance);
  EXPECT_SAME_ARRAY(cls);
  EXPECT_SAME_ARRAY(gt_material);
  EXPECT_SAME_ARRAY(normal_C);
  EXPECT_SAME_ARRAY(range);
  EXPECT_SAME_ARRAY(depth);
  EXPECT_SAME_ARRAY(cos_incidence);
  EXPECT_SAME_ARRAY(material);
  EXPECT_SAME_ARRAY(shadowed);
  EXPECT_SAME_ARRAY(sun);
  EXPECT_SAME_ARRAY(sensed_normal_W);
  EXPECT_SAME_ARRAY(sensed_instance);
#undef EXPECT_SAME_ARRAY
}

Frame Capture(const std::shared_ptr<Scene>& scene, const Eigen::Isometry3d& X_WC, uint64_t seed,
              double t, uint64_t frame, KinectOptions options) {
  auto geometry = std::make_shared<SceneGeometry>(scene);
  RayCaster caster(geometry);
  caster.SetTime(t);
  const KinectV1 sensor(options, seed);
  return sensor.Capture(caster, AtRest(X_WC), Eigen::Isometry3d::Identity(), t, frame);
}

namespace {
// Runs `cmd` with popen; its exit code, stdout in *output.
int Capture(const std::string& cmd, std::string* output) {
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> buf;
  std::string out;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  if (output) *output = out;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

int RunEtasim(const std::string& args, std::string* output) {
  return Capture(std::string(ETASIM_BINARY) + " " + args + " 2>&1", output);
}

int RunEtasimIn(const std::string& folder, const std::string& args, std::string* output) {
  return Capture("cd '" + folder + "' && " + ETASIM_BINARY + " " + args + " 2>&1", output);
}

int RunShell(const std::string& script, std::string* output) {
  return Capture("{ " + script + "\n} 2>&1", output);
}

std::string TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("etasim_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << "cannot read " << path;
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> List(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

::testing::AssertionResult IsOneLine(const std::string& text) {
  if (!text.empty() && text.back() == '\n' && std::count(text.begin(), text.end(), '\n') == 1)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "not exactly one line: '" << text << "'";
}

}  // namespace etasim::test
