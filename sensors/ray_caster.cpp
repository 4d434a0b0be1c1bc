#include "sensors/ray_caster.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "sensors/ray_packet.h"

namespace etasim {
namespace {

// Uploads a mesh as an Embree triangle geometry into `scene`; returns its geomID.
unsigned AddTriangles(const EmbreeDevice& device, RTCScene scene, const TriangleMesh& mesh,
                      unsigned mask) {
  // Loaders refuse such meshes (scenes/gltf_io.cpp); this keeps a bug from reading memory in
  // Embree's build and in TriangleNormals, which both follow.
  if (!mesh.IndicesInRange())
    throw std::invalid_argument("a triangle index is beyond the mesh's vertices");
  RTCGeometry g = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertices.size()));
  auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.triangles.size()));
  device.Check("allocating geometry buffers");
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) v[3 * i + k] = mesh.vertices[i][k];
  for (size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) idx[3 * i + k] = static_cast<unsigned>(mesh.triangles[i][k]);
  rtcSetGeometryMask(g, mask);
  rtcCommitGeometry(g);
  const unsigned id = rtcAttachGeometry(scene, g);
  rtcReleaseGeometry(g);
  device.Check("attaching triangle geometry");
  return id;
}

std::vector<Eigen::Vector3f> FirstVertices(const TriangleMesh& m) {
  std::vector<Eigen::Vector3f> v(m.triangles.size());
  for (size_t i = 0; i < v.size(); ++i) v[i] = m.vertices[m.triangles[i][0]];
  return v;
}

std::vector<Eigen::Vector3f> TriangleNormals(const TriangleMesh& m) {
  std::vector<Eigen::Vector3f> n(m.triangles.size());
  for (size_t i = 0; i < n.size(); ++i) {
    const auto& t = m.triangles[i];
    const Eigen::Vector3f c =
        (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    const float len = c.norm();
    n[i] = len > 0 ? Eigen::Vector3f(c / len)
                   : Eigen::Vector3f::UnitZ();  // degenerate: any unit vector
  }
  return n;
}

unsigned MaskOf(const Scene& scene, MaterialId m) {
  return scene.materials.at(m).IsGlass() ? kMaskGlass : kMaskOpaque;
}

}  // namespace

SceneGeometry::SceneGeometry(std::shared_ptr<const Scene> scene, int threads)
    : scene_(std::move(scene)),
      device_(
          std::make_unique<EmbreeDevice>(threads > 0 ? "threads=" + std::to_string(threads) : "")) {
  static_scene_.reset(rtcNewScene(device_->get()));
  rtcSetSceneBuildQuality(static_scene_.get(), RTC_BUILD_QUALITY_HIGH);
  for (const auto& m : scene_->static_meshes) {
    const unsigned id =
        AddTriangles(*device_, static_scene_.get(), m.mesh, MaskOf(*scene_, m.material));
    if (id >= static_labels_.size()) static_labels_.resize(id + 1), static_first_.resize(id + 1, 0);
    static_labels_[id] = {m.instance, m.cls, m.material};
    if (id >= static_label_words_.size())
      static_label_words_.resize(id + 1, 0), static_material_words_.resize(id + 1, 0);
    const uint32_t glass = scene_->materials.at(m.material).IsGlass() ? 1u : 0u;
    static_label_words_[id] = uint32_t(m.instance) | uint32_t(m.cls) << 16 | glass << 24;
    static_material_words_[id] = m.material;
    static_first_[id] = static_cast<uint32_t>(static_normals_.size());
    const auto normals = TriangleNormals(m.mesh);
    static_normals_.insert(static_normals_.end(), normals.begin(), normals.end());
    const auto v0 = FirstVertices(m.mesh);
    static_vertex0_.insert(static_vertex0_.end(), v0.begin(), v0.end());
  }
  rtcCommitScene(static_scene_.get());
  device_->Check("building the static scene");

  for (size_t a = 0; a < scene_->actors.size(); ++a) {
    const Actor& actor = *scene_->actors[a];
    for (size_t p = 0; p < actor.parts().size(); ++p) {
      const ActorPart& part = actor.parts()[p];
      ScenePtr s(rtcNewScene(device_->get()));
      AddTriangles(*device_, s.get(), part.mesh, MaskOf(*scene_, part.material));
      rtcCommitScene(s.get());
      device_->Check("building an actor part");
      parts_.push_back({a,
                        p,
                        s.get(),
                        {actor.instance(), actor.cls(), part.material},
                        TriangleNormals(part.mesh),
                        FirstVertices(part.mesh)});
      part_scenes_.push_back(std::move(s));
    }
  }
}

SceneGeometry::~SceneGeometry() {
  parts_.clear();
  part_scenes_.clear();
  static_scene_.reset();
}

RayCaster::RayCaster(std::shared_ptr<const SceneGeometry> geometry)
    : geometry_(std::move(geometry)),
      static_labels_(geometry_->static_labels_.data()),
      static_normals_(geometry_->static_normals_.data()),
      static_first_(geometry_->static_first_.data()),
      static_vertex0_(geometry_->static_vertex0_.data()),
      static_(geometry_->static_scene_.get()) {
  const EmbreeDevice& dev = geometry_->device();
  if (geometry_->parts_.empty()) {
    SetTime(0.0);
    return;
  }
  people_.reset(rtcNewScene(dev.get()));
  // It holds only a few instances; rebuilding it per tick is microseconds.
  rtcSetSceneFlags(people_.get(), RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(people_.get(), RTC_BUILD_QUALITY_LOW);
  for (size_t i = 0; i < geometry_->parts_.size(); ++i) {
    RTCGeometry g = rtcNewGeometry(dev.get(), RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(g, geometry_->parts_[i].scene);
    const float identity[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, identity);
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(people_.get(), g);
    instances_.emplace_back(g);
    dev.Check("creating an instance");
    part_instance_ids_.push_back(id);
    if (id >= part_of_instance_.size()) part_of_instance_.resize(id + 1, -1);
    part_of_instance_[id] = static_cast<int>(i);
  }
  part_rotation_.assign(geometry_->parts_.size(), Eigen::Matrix3f::Identity());
  part_normals_W_.resize(geometry_->parts_.size()),
      part_vertex0_W_.resize(geometry_->parts_.size());
  SetTime(0.0);
}

RayCaster::~RayCaster() {
  instances_.clear();
  people_.reset();
}

void RayCaster::SetTime(double t) {
  time_ = t;
  if (!people_) return;
  const Scene& scene = geometry_->scene();
  std::vector<Eigen::Isometry3f> poses;
  size_t next = 0;
  for (size_t a = 0; a < scene.actors.size(); ++a) {
    scene.actors[a]->PartPoses(t, poses);
    for (size_t p = 0; p < poses.size(); ++p, ++next) {
      const Eigen::Matrix4f M =
          poses[p].matrix();  // column-major: exactly Embree's 3x4 layout + row 4
      RTCGeometry g = rtcGetGeometry(people_.get(), part_instance_ids_[next]);
      rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, M.data());
      rtcCommitGeometry(g);
      part_rotation_[next] = poses[p].linear();
      // The part's planes in the world, for the hit distances (a person is a few thousand
      // triangles: microseconds per tick).
      const SceneGeometry::Part& part = geometry_->parts_[next];
      const Eigen::Vector3f p_W = poses[p].translation();
      auto& n_W = part_normals_W_[next];
      auto& v_W = part_vertex0_W_[next];
      n_W.resize(part.normals.size()), v_W.resize(part.vertex0.size());
      for (size_t k = 0; k < n_W.size(); ++k) {
        n_W[k] = Rotate3(part_rotation_[next], part.normals[k]);
        v_W[k] = Rotate3(part_rotation_[next], part.vertex0[k]) + p_W;
      }
    }
  }
  rtcCommitScene(people_.get());
  geometry_->device().Check("updating actor poses");
  RTCBounds b;
  rtcGetSceneBounds(people_.get(), &b);
  const Eigen::Vector3f margin = Eigen::Vector3f::Constant(0.01f);
  people_bounds_ = Eigen::AlignedBox3f(Eigen::Vector3f(b.lower_x, b.lower_y, b.lower_z) - margin,
                                       Eigen::Vector3f(b.upper_x, b.upper_y, b.upper_z) + margin);
}

// Every query: the static BVH first, then the people, bounded by the static answer (Embree
// only reports hits nearer than tfar, so the nearer of the two wins).
namespace {
// With packet checking on (sensors/ray_packet.h), a malformed packet is a bug in its fill
// site: it throws before Embree sees it, on every CPU.
void CheckPacket(const char* query, const int* valid, const RTCRay16& r) {
  if (!PacketChecksOn()) return;
  const std::string problem = PacketProblem(valid, r);
  if (!problem.empty()) throw std::logic_error(std::string("RayCaster::") + query + ": " + problem);
}

// Embree's packets are arrays of 32-bit words, field after field (RTCRay16: 12 fields, RTCHit16:
// 8 at one instance level), 16 or 8 lanes wide: half h of a 16-wide packet is lanes 8h..8h+7
// of every field.
template <class Wide, class Narrow>
void TakeHalf(const Wide& w, int half, Narrow& n) {
  static_assert(sizeof(Wide) == 2 * sizeof(Narrow) && sizeof(Narrow) % 32 == 0);
  const auto* src = reinterpret_cast<const unsigned char*>(&w);
  auto* dst = reinterpret_cast<unsigned char*>(&n);
  for (size_t f = 0; f < sizeof(Narrow) / 32; ++f)
    std::memcpy(dst + 32 * f, src + 64 * f + 32 * half, 32);
}
template <class Wide, class Narrow>
void PutHalf(const Narrow& n, int half, Wide& w) {
  const auto* src = reinterpret_cast<const unsigned char*>(&n);
  auto* dst = reinterpret_cast<unsigned char*>(&w);
  for (size_t f = 0; f < sizeof(Narrow) / 32; ++f)
    std::memcpy(dst + 64 * f + 32 * half, src + 32 * f, 32);
}
static_assert(RTC_MAX_INSTANCE_LEVEL_COUNT == 1, "TakeHalf assumes one instance level");

bool AnyActive(const int* valid, int n) {
  int any = 0;
  for (int i = 0; i < n; ++i) any |= valid[i];
  return any != 0;
}

// A 16-wide query in Embree's native 8-wide packets: each half with an active lane is copied
// out, traced by `query(valid, half_packet)` and copied back.
template <class Narrow, class Wide, class Query>
void Trace8x2(const int* valid, Wide& packet, Query query) {
  for (int half = 0; half < 2; ++half) {
    if (!AnyActive(valid + 8 * half, 8)) continue;
    alignas(32) Narrow h;
    TakeHalf(packet, half, h);
    query(valid + 8 * half, &h);
    PutHalf(h, half, packet);
  }
}

}  // namespace

void RayCaster::Trace(const int* valid, RTCScene scene, RTCIntersectContext* ctx,
                      RTCRayHit16& rh) const {
  if (split8_)
    Trace8x2<RTCRayHit8>(valid, rh,
                         [&](const int* v, RTCRayHit8* h) { rtcIntersect8(v, scene, ctx, h); });
  else
    rtcIntersect16(valid, scene, ctx, &rh);
}
void RayCaster::Trace(const int* valid, RTCScene scene, RTCIntersectContext* ctx,
                      RTCRay16& r) const {
  if (split8_)
    Trace8x2<RTCRay8>(valid, r, [&](const int* v, RTCRay8* h) { rtcOccluded8(v, scene, ctx, h); });
  else
    rtcOccluded16(valid, scene, ctx, &r);
}

void RayCaster::Intersect16(const int* valid, RTCRayHit16& rayhit, bool may_hit_people) const {
  CheckPacket("Intersect16", valid, rayhit.ray);
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  Trace(valid, static_, &ctx, rayhit);
  const bool people = people_ && may_hit_people;
  if (people) Trace(valid, people_.get(), &ctx, rayhit);
}

void RayCaster::Occluded16(const int* valid, RTCRay16& ray) const {
  CheckPacket("Occluded16", valid, ray);
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  // Keep the default (incoherent) traversal here: Embree 3.13.5's coherent packet path never
  // returned on shadow packets from a wall towards the projector (seen on the default
  // scenario; the same rays as single rays or incoherent packets finish in microseconds).
  Trace(valid, static_, &ctx, ray);
  if (!people_) return;
  alignas(64) int open[16];
  bool any = false;
  for (int i = 0; i < 16; ++i) any |= (open[i] = valid[i] && ray.tfar[i] >= 0 ? -1 : 0) != 0;
  if (any) Trace(open, people_.get(), &ctx, ray);
}

HitRecord RayCaster::Cast(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float tnear,
                          float tfar, unsigned mask) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  rh.ray.org_x = o.x(), rh.ray.org_y = o.y(), rh.ray.org_z = o.z();
  rh.ray.dir_x = d.x(), rh.ray.dir_y = d.y(), rh.ray.dir_z = d.z();
  rh.ray.tnear = tnear, rh.ray.tfar = tfar;
  rh.ray.mask = mask, rh.ray.flags = 0, rh.ray.time = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(static_, &ctx, &rh);
  if (people_) rtcIntersect1(people_.get(), &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {};
  const Eigen::Vector3f* v0 = nullptr;
  HitRecord h = Label(rh.hit.instID[0], rh.hit.geomID, rh.hit.primID, &v0);
  h.t = v0 ? PlaneDistance(h.normal_W, *v0, o, d, rh.ray.tfar) : rh.ray.tfar;
  return h;
}

bool RayCaster::Occluded(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float tnear,
                         float tfar, unsigned mask) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r;
  r.org_x = o.x(), r.org_y = o.y(), r.org_z = o.z();
  r.dir_x = d.x(), r.dir_y = d.y(), r.dir_z = d.z();
  r.tnear = tnear, r.tfar = tfar;
  r.mask = mask, r.flags = 0, r.time = 0;
  rtcOccluded1(static_, &ctx, &r);
  if (r.tfar >= 0 && people_) rtcOccluded1(people_.get(), &ctx, &r);
  return r.tfar < 0;  // Embree sets tfar = -inf on occlusion
}

}  // namespace etasim
