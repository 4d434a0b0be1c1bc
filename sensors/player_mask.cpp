#include "sensors/player_mask.h"

#include <cmath>
#include <vector>

namespace etasim {

void ComputePlayerMask(const GeometryBuffer& g, const Scene& scene, const cv::Mat& depth,
                       const PlayerMaskOptions& o, const CounterRng& rng, cv::Mat& player) {
  constexpr uint32_t kChannel = 21;
  const int w = g.width, h = g.height;
  player = cv::Mat::zeros(h, w, CV_8U);
  // Player index by order of the people in the scene: 1..6 as the SDK's six slots. Flat
  // tables by instance id: this runs on every pixel of every frame.
  std::vector<uint8_t> slot(scene.instances.size(), 0);
  bool any = false;
  for (size_t i = 0, k = 0; i < scene.instances.size(); ++i)
    if (scene.instances[i].cls == SemanticClass::kPerson)
      slot[i] = uint8_t(k++ % 6 + 1), any = true;
  if (!any) return;
  std::vector<int> count(slot.size(), 0);
  std::vector<InstanceId> ids(size_t(w) * h, 0);
  for (int v = 0; v < h; ++v) {
    const float* z = depth.ptr<float>(v);
    const InstanceId* sensed = &g.sensed_instance[size_t(v) * w];
    InstanceId* out = &ids[size_t(v) * w];
    for (int u = 0; u < w; ++u) {
      const InstanceId id = sensed[u];
      // The comparison fails for NaN (no depth) as well.
      if (id < slot.size() && slot[id] && double(z[u]) <= o.max_range) out[u] = id, ++count[id];
    }
  }
  const int min_pixels = static_cast<int>(o.min_pixels * double(w) * h / (640.0 * 480.0));
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const size_t p = size_t(v) * w + u;
      const InstanceId id = ids[p];
      if (!id || count[id] < min_pixels) continue;
      const bool outline = (u == 0 || ids[p - 1] != id) || (u + 1 == w || ids[p + 1] != id) ||
                           (v == 0 || ids[p - w] != id) || (v + 1 == h || ids[p + w] != id);
      if (outline && rng.Uniform(p, kChannel) < o.edge_miss) continue;
      player.at<uint8_t>(v, u) = slot[id];
    }
}

}  // namespace etasim
