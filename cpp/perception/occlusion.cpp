#include "objsearch/perception/occlusion.hpp"

#include <chrono>

#include "../detail/parallel.hpp"
#include "objsearch/error.hpp"

namespace objsearch::perception {

Vec3 container_centre(const geometry::Scene& scene, int container) {
  geometry::Aabb b;
  for (const auto& r : scene.containers.at(container).regions) b.extend(r.bounds());
  return (b.lo + b.hi) / 2;
}

CameraPlacement camera_at(const geometry::Scene& scene, const KeyplaceCamera& kp) {
  if (kp.container < 0) return turning_camera(scene.camera, kp.x, kp.y);
  return aimed_camera(scene.camera, kp.x, kp.y, container_centre(scene, kp.container));
}

RayScene make_ray_scene(const geometry::Scene& scene) {
  std::vector<geometry::TriangleMesh> objects;
  objects.reserve(scene.objects.size());
  for (const auto& o : scene.objects) objects.push_back(o.shape.triangles().transformed(o.pose));
  geometry::TriangleMesh statics;
  for (const auto& s : scene.statics) statics.append(s.shape.triangles(), s.pose);
  return RayScene(objects, statics);
}

std::vector<std::vector<CellView>> compute_views(const geometry::Scene& scene, const CellSet& set,
                                                 const std::vector<KeyplaceCamera>& keyplaces,
                                                 const RayScene& rays, const OcclusionOptions& options,
                                                 OcclusionStats* stats) {
  const std::size_t n = set.cells.size();
  std::vector<std::vector<CellView>> views(n);
  std::vector<std::uint8_t> candidate(n);
  std::vector<std::uint32_t> first_segment(n + 1);
  std::vector<Vec3> ends;
  TraceResult traced;
  for (std::size_t k = 0; k < keyplaces.size(); ++k) {
    const KeyplaceCamera& kp = keyplaces[k];
    if (kp.container >= static_cast<int>(scene.containers.size()))
      throw Error("compute_views: key-place '" + kp.id + "' names container " + std::to_string(kp.container));
    const CameraPlacement cam = camera_at(scene, kp);
    // Which cells can this camera see at all (policy, field of view, range)?
    objsearch::detail::parallel_chunks(n, 2048, options.trace.threads, [] {}, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) {
        const Cell& c = set.cells[i];
        candidate[i] = 0;
        if (options.container_cells_from_own_keyplaces && c.container >= 0 && c.container != kp.container) continue;
        std::uint32_t facing = 0;
        bool all_in = true;
        for (std::uint32_t s = c.first_sample; s < c.first_sample + c.num_samples && all_in; ++s) {
          const Vec3& p = set.samples[s];
          const Vec3& nrm = set.normals[s];
          if (!nrm.isZero() && nrm.dot(cam.position - p) <= 0) continue;  // faces away: hidden by the target itself
          ++facing;
          all_in = in_view(scene.camera, cam, p);
        }
        candidate[i] = all_in && facing > 0 ? static_cast<std::uint8_t>(1) : 0;
      }
    });
    // Segments to the facing samples of every candidate, in cell order.
    ends.clear();
    for (std::size_t i = 0; i < n; ++i) {
      first_segment[i] = static_cast<std::uint32_t>(ends.size());
      if (!candidate[i]) continue;
      const Cell& c = set.cells[i];
      for (std::uint32_t s = c.first_sample; s < c.first_sample + c.num_samples; ++s) {
        const Vec3& nrm = set.normals[s];
        if (!nrm.isZero() && nrm.dot(cam.position - set.samples[s]) <= 0) continue;
        ends.push_back(set.samples[s]);
      }
    }
    first_segment[n] = static_cast<std::uint32_t>(ends.size());
    const auto t0 = std::chrono::steady_clock::now();
    rays.trace(&cam.position, 1, ends.data(), ends.size(), traced, options.trace);
    if (stats) {
      stats->segments += ends.size();
      stats->trace_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    std::vector<std::uint64_t> mask(traced.words);
    for (std::size_t i = 0; i < n; ++i) {
      if (!candidate[i]) continue;
      std::fill(mask.begin(), mask.end(), 0);
      bool blocked = false;
      for (std::uint32_t s = first_segment[i]; s < first_segment[i + 1] && !blocked; ++s) {
        blocked = traced.blocked[s] != 0;
        const std::uint64_t* m = traced.mask(s);
        for (int w = 0; w < traced.words; ++w) mask[w] |= m[w];
      }
      if (blocked) continue;
      CellView v;
      v.keyplace = static_cast<int>(k);
      for (int w = 0; w < traced.words; ++w)
        for (std::uint64_t bits = mask[w]; bits; bits &= bits - 1) v.occluders.push_back(w * 64 + __builtin_ctzll(bits));
      views[i].push_back(std::move(v));
    }
    if (options.progress) options.progress(k + 1, keyplaces.size());
  }
  return views;
}

}  // namespace objsearch::perception
