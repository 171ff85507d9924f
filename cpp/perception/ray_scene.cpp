#include "objsearch/perception/ray_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "../detail/parallel.hpp"
#include "embree_device.hpp"
#include "objsearch/error.hpp"

namespace objsearch::perception {
namespace {

/// What the filter needs: the owner of each geometry (object index, or -1
/// for static) and where to record hits. Embree hands the filter the
/// context pointer, so ours extends RTCIntersectContext.
struct HitContext {
  RTCIntersectContext base;
  const int* owner;
  std::uint64_t* masks;
  std::uint8_t* blocked;
  int words;
  bool stop_at_static;
};

void record_hits(const RTCFilterFunctionNArguments* args) {
  const auto* c = reinterpret_cast<const HitContext*>(args->context);
  const unsigned n = args->N;
  for (unsigned i = 0; i < n; ++i) {
    if (args->valid[i] == 0) continue;
    const unsigned geom = RTCHitN_geomID(args->hit, n, i);
    const unsigned id = RTCRayN_id(args->ray, n, i);
    const int owner = c->owner[geom];
    if (owner < 0) {
      c->blocked[id] = 1;
      // Accepting the hit shortens the segment to it; nothing behind a
      // static hit matters for a blocked segment.
      if (!c->stop_at_static) args->valid[i] = 0;
      continue;
    }
    c->masks[static_cast<std::size_t>(id) * c->words + owner / 64] |= std::uint64_t{1} << (owner % 64);
    args->valid[i] = 0;  // reject: keep going to the hits behind
  }
}

/// Interleaves the low 16 bits of x and y.
std::uint32_t interleave16(std::uint32_t x, std::uint32_t y) {
  auto spread = [](std::uint32_t v) {
    v &= 0xffff;
    v = (v | (v << 8)) & 0x00ff00ff;
    v = (v | (v << 4)) & 0x0f0f0f0f;
    v = (v | (v << 2)) & 0x33333333;
    v = (v | (v << 1)) & 0x55555555;
    return v;
  };
  return spread(x) | (spread(y) << 1);
}

/// A direction's octahedral map: nearby directions get nearby (u, v).
Eigen::Vector2d octahedral(const Vec3& d) {
  const double l1 = std::abs(d.x()) + std::abs(d.y()) + std::abs(d.z());
  if (l1 == 0) return {0, 0};
  double u = d.x() / l1, v = d.y() / l1;
  if (d.z() < 0) {
    const double pu = u, pv = v;
    u = (1 - std::abs(pv)) * (pu >= 0 ? 1 : -1);
    v = (1 - std::abs(pu)) * (pv >= 0 ? 1 : -1);
  }
  return {u, v};
}

/// Indices 0..n-1 ordered by 32-bit key (LSD radix sort, stable, 4 passes).
std::vector<std::uint32_t> sort_by_key(const std::vector<std::uint32_t>& keys) {
  const std::size_t n = keys.size();
  std::vector<std::uint32_t> order(n), tmp(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  for (int shift = 0; shift < 32; shift += 8) {
    std::size_t count[257] = {};
    for (std::size_t i = 0; i < n; ++i) ++count[((keys[order[i]] >> shift) & 0xff) + 1];
    for (int b = 0; b < 256; ++b) count[b + 1] += count[b];
    for (std::size_t i = 0; i < n; ++i) tmp[count[(keys[order[i]] >> shift) & 0xff]++] = order[i];
    order.swap(tmp);
  }
  return order;
}

}  // namespace

struct RayScene::Impl {
  detail::DevicePtr device;
  detail::ScenePtr scene;
  std::vector<int> owner;  // by geometry id
  int num_objects = 0;
};

namespace {

void attach_mesh(RTCDevice device, RTCScene scene, const geometry::TriangleMesh& mesh, std::vector<int>& owner,
                 int who) {
  if (mesh.empty()) return;
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) v[3 * i + k] = static_cast<float>(mesh.vertices[i][k]);
  auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                           3 * sizeof(unsigned), mesh.triangles.size()));
  const int nv = static_cast<int>(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const int idx = mesh.triangles[i][k];
      if (idx < 0 || idx >= nv) {
        rtcReleaseGeometry(geom);
        throw Error("RayScene: triangle " + std::to_string(i) + " names vertex " + std::to_string(idx) +
                    " of a mesh with " + std::to_string(nv));
      }
      t[3 * i + k] = static_cast<unsigned>(idx);
    }
  rtcCommitGeometry(geom);
  const unsigned id = rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  if (owner.size() <= id) owner.resize(id + 1, -1);
  owner[id] = who;
}

}  // namespace

RayScene::RayScene(const std::vector<geometry::TriangleMesh>& objects, const geometry::TriangleMesh& statics)
    : impl_(std::make_unique<Impl>()) {
  impl_->device = detail::make_device();
  RTCDevice device = impl_->device.get();
  impl_->scene.reset(rtcNewScene(device));
  RTCScene scene = impl_->scene.get();
  // Robust: watertight traversal, so segments grazing an edge still report
  // the hit. Context filter: one callback records every hit.
  rtcSetSceneFlags(scene, static_cast<RTCSceneFlags>(RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION));
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  impl_->num_objects = static_cast<int>(objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) attach_mesh(device, scene, objects[i], impl_->owner, static_cast<int>(i));
  attach_mesh(device, scene, statics, impl_->owner, -1);
  rtcCommitScene(scene);
  detail::check_device(device, "building the ray-casting scene");
}

RayScene::~RayScene() = default;
RayScene::RayScene(RayScene&&) noexcept = default;
RayScene& RayScene::operator=(RayScene&&) noexcept = default;

int RayScene::num_objects() const { return impl_->num_objects; }

TraceResult RayScene::trace(const Vec3& origin, const std::vector<Vec3>& ends, const TraceOptions& options,
                            int threads) const {
  TraceResult out;
  trace(&origin, 1, ends.data(), ends.size(), out, options, threads);
  return out;
}

void RayScene::trace(const Vec3* origins, std::size_t num_origins, const Vec3* ends, std::size_t n,
                     TraceResult& out, const TraceOptions& options, int threads) const {
  if (num_origins != 1 && num_origins != n)
    throw Error("RayScene::trace: " + std::to_string(num_origins) + " origins for " + std::to_string(n) +
                " segment ends (give one origin, or one per end)");
  if (n > std::numeric_limits<unsigned>::max()) throw Error("RayScene::trace: too many segments in one call");
  out.words = std::max(1, (impl_->num_objects + 63) / 64);
  out.masks.assign(n * out.words, 0);
  out.blocked.assign(n, 0);
  if (n == 0 || impl_->owner.empty()) return;
  auto origin = [&](std::size_t i) -> const Vec3& { return num_origins == 1 ? origins[0] : origins[i]; };

  HitContext proto;
  rtcInitIntersectContext(&proto.base);
  proto.base.filter = record_hits;
  proto.owner = impl_->owner.data();
  proto.masks = out.masks.data();
  proto.blocked = out.blocked.data();
  proto.words = out.words;
  RTCScene scene = impl_->scene.get();

  if (options.method == TraceMethod::Plain) {
    proto.stop_at_static = false;
    objsearch::detail::parallel_chunks(n, 4096, threads, detail::set_flush_to_zero, [&](std::size_t b, std::size_t e) {
      HitContext ctx = proto;
      for (std::size_t i = b; i < e; ++i) {
        const Vec3& o = origin(i);
        const Vec3 d = ends[i] - o;
        RTCRayHit rh;
        rh.ray.org_x = static_cast<float>(o.x());
        rh.ray.org_y = static_cast<float>(o.y());
        rh.ray.org_z = static_cast<float>(o.z());
        rh.ray.dir_x = static_cast<float>(d.x());
        rh.ray.dir_y = static_cast<float>(d.y());
        rh.ray.dir_z = static_cast<float>(d.z());
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = 1.0f;
        rh.ray.time = 0.0f;
        rh.ray.mask = 0xffffffffu;
        rh.ray.id = static_cast<unsigned>(i);
        rh.ray.flags = 0;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &ctx.base, &rh);
      }
    });
  } else {
    proto.stop_at_static = true;
    proto.base.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    // Morton order of the directions, 16 bits per axis over the range the
    // segments actually span (from one key-place that is a small patch of
    // the sphere; coarse bins there would leave packets incoherent).
    std::vector<Eigen::Vector2d> uv(n);
    objsearch::detail::parallel_chunks(n, 1 << 16, threads, [] {}, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) uv[i] = octahedral(ends[i] - origin(i));
    });
    Eigen::Vector2d lo = uv[0], hi = uv[0];
    for (const auto& q : uv) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    const Eigen::Vector2d scale = (hi - lo).cwiseMax(Eigen::Vector2d::Constant(1e-300)).cwiseInverse() * 65535.0;
    std::vector<std::uint32_t> keys(n);
    objsearch::detail::parallel_chunks(n, 1 << 16, threads, [] {}, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) {
        const Eigen::Vector2d q = (uv[i] - lo).cwiseProduct(scale);
        keys[i] = interleave16(static_cast<std::uint32_t>(q.x()), static_cast<std::uint32_t>(q.y()));
      }
    });
    const std::vector<std::uint32_t> order = sort_by_key(keys);
    // Chunks are whole packets of the global order, so packets (and thus
    // results) are the same for every thread count.
    objsearch::detail::parallel_chunks(n, 16 * 256, threads, detail::set_flush_to_zero, [&](std::size_t b, std::size_t e) {
      HitContext ctx = proto;
      alignas(64) RTCRayHit16 rh;
      alignas(64) int valid[16];
      for (std::size_t p = b; p < e; p += 16) {
        const unsigned lanes = static_cast<unsigned>(std::min<std::size_t>(16, e - p));
        for (unsigned l = 0; l < 16; ++l) {
          if (l >= lanes) {
            // An unused lane is still written in full: a lane left as it
            // was on the stack (every lane of a chunk's first packet shorter
            // than 16) made Embree assert on its fields and report hits with
            // a garbage ray id, which record_hits wrote past the end of
            // masks (ASan, issue 17). Empty (tfar < tnear) and masked out.
            valid[l] = 0;
            rh.ray.org_x[l] = rh.ray.org_y[l] = rh.ray.org_z[l] = 0.0f;
            rh.ray.dir_x[l] = rh.ray.dir_y[l] = rh.ray.dir_z[l] = 0.0f;
            rh.ray.tnear[l] = 0.0f;
            rh.ray.tfar[l] = -std::numeric_limits<float>::infinity();
            rh.ray.time[l] = 0.0f;
            rh.ray.mask[l] = 0u;
            rh.ray.id[l] = 0u;
            rh.ray.flags[l] = 0;
            rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0][l] = RTC_INVALID_GEOMETRY_ID;
            continue;
          }
          valid[l] = -1;
          const std::uint32_t i = order[p + l];
          const Vec3& o = origin(i);
          const Vec3 d = ends[i] - o;
          rh.ray.org_x[l] = static_cast<float>(o.x());
          rh.ray.org_y[l] = static_cast<float>(o.y());
          rh.ray.org_z[l] = static_cast<float>(o.z());
          rh.ray.dir_x[l] = static_cast<float>(d.x());
          rh.ray.dir_y[l] = static_cast<float>(d.y());
          rh.ray.dir_z[l] = static_cast<float>(d.z());
          rh.ray.tnear[l] = 0.0f;
          rh.ray.tfar[l] = 1.0f;
          rh.ray.time[l] = 0.0f;
          rh.ray.mask[l] = 0xffffffffu;
          rh.ray.id[l] = i;
          rh.ray.flags[l] = 0;
          rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
          rh.hit.instID[0][l] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, scene, &ctx.base, &rh);
      }
    });
    // A blocked segment's object bits depend on traversal order; clear them.
    for (std::size_t i = 0; i < n; ++i)
      if (out.blocked[i]) std::fill_n(out.masks.begin() + i * out.words, out.words, 0);
  }
}

}  // namespace objsearch::perception
