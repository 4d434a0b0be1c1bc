#include "sim/report/trial_outputs.h"

#include <algorithm>
#include <map>

#include "scenes/person.h"
#include "trials/trial_summary.h"

namespace etasim {

ReportScene ReportSceneOf(const Scenario& s, const Scene& scene) {
  ReportScene r;
  auto side = [](CorridorSpec::Side x) {
    return x == CorridorSpec::Side::kWindows ? "windows"
           : x == CorridorSpec::Side::kOpen  ? "open"
                                             : "wall";
  };
  if (s.corridor) {
    r.length = s.corridor->length, r.width = s.corridor->width;
    r.left_side = side(s.corridor->left_side), r.right_side = side(s.corridor->right_side);
    r.end = s.corridor->end == CorridorSpec::End::kOpen ? "open" : "wall";
  }
  std::map<InstanceId, Aabb> boxes;
  for (const auto& m : scene.static_meshes)
    if (IsObstacle(m.cls)) boxes[m.instance].Extend(m.mesh.Bounds());
  for (const auto& a : scene.actors) {
    if (a->cls() == SemanticClass::kPerson) continue;
    std::vector<Eigen::Isometry3f> poses;
    a->PartPoses(0, poses);
    for (size_t i = 0; i < a->parts().size(); ++i) {
      TriangleMesh m = a->parts()[i].mesh;
      boxes[a->instance()].Extend(m.Transform(poses[i]).Bounds());
    }
  }
  for (const auto& [id, b] : boxes) {
    const InstanceInfo& info = scene.instances.at(id);
    const double floor = scene.floor.HeightAt(0.5 * (b.min.y() + b.max.y()));
    r.obstacles.push_back({info.name, std::string(ClassName(info.cls)), b.min.x(), b.min.y(),
                           b.max.x(), b.max.y(), b.min.z() - floor, b.max.z() - floor,
                           info.moving});
  }
  for (const auto& st : s.stairs)
    r.stairs.push_back({st.at, st.at + std::max(0.05, (st.steps - 1) * st.run),
                        st.direction == StairsSpec::Direction::kDown});
  for (const auto& p : s.people) {
    ReportPerson rp;
    for (const auto& q : p.path) rp.path.push_back({q[0], q[1]});
    r.people.push_back(rp);
  }
  r.start = {s.walker.start[0], s.walker.start[1]};
  r.goal = {s.walker.goal[0], s.walker.goal[1]};
  return r;
}

ActuatorPicture ActuatorPictureOf(const Encoding& e, int max_codes) {
  ActuatorPicture pic;
  pic.title = e.name();
  for (const auto& a : e.actuators())
    pic.actuators.push_back({a.x, a.y}), pic.actuator_names.push_back(a.name);
  int n = 0;
  for (const auto& code : e.Codes()) {
    if (n++ >= max_codes) break;
    ActuatorPicture::Code c;
    c.name = code;
    c.duration_s = e.DeliveryTime(code);
    c.intensity.assign(e.actuators().size(), 0.0);
    for (const auto& p : e.EncodeCode(code).pulses)
      if (p.actuator >= 0 && size_t(p.actuator) < c.intensity.size())
        c.intensity[size_t(p.actuator)] =
            std::max(c.intensity[size_t(p.actuator)], std::max(p.intensity, 1e-3));
    pic.codes.push_back(c);
  }
  return pic;
}

nlohmann::json WriteTrialOutputs(const TrialPlan& plan, const std::vector<TrialOutcome>& outcomes,
                                 double wall_s, const OutputDir& out) {
  std::string lines;
  for (const auto& o : outcomes) lines += TrialJson(o.record).dump() + "\n";
  WriteFileAtomic(out.Path("trials.jsonl"), lines);
  const nlohmann::json results = ResultsJson(plan, outcomes, wall_s);
  WriteFileAtomic(out.Path("results.json"), results.dump(2) + "\n");
  ReportInput in;
  in.title = plan.scenario.name + ": " + std::to_string(plan.walkers) + " walkers";
  in.scenario_name = plan.scenario.name;
  in.device_summary =
      plan.device_name == "none" ? "no device (" + plan.setup.profile.name + ")" : plan.device_name;
  in.summary = TrialSummary::FromJson(results["summary"], "results.json");
  in.results = results;
  in.scene = ReportSceneOf(plan.scenario, *plan.setup.scene);
  for (const auto& o : outcomes) in.trials.push_back(o.record);
  if (plan.setup.device) in.actuators = ActuatorPictureOf(*plan.setup.encoding);
  WriteTrialReport(in, out.Path("report.html"));
  return results;
}

}  // namespace etasim
