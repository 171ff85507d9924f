#include "objsearch/perception/occlusion.hpp"

#include <algorithm>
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

bool faces_camera(const CellSet& set, std::uint32_t s, const Vec3& camera) {
  const Vec3& nrm = set.normals[s];
  return nrm.isZero() || nrm.dot(camera - set.samples[s]) > 0;
}

bool cell_in_view(const geometry::Camera& camera, const CameraPlacement& placement, const CellSet& set,
                  const Cell& c) {
  bool any = false;
  for (std::uint32_t s = c.first_sample; s < c.first_sample + c.num_samples; ++s) {
    if (!faces_camera(set, s, placement.position)) continue;
    if (!in_view(camera, placement, set.samples[s])) return false;
    any = true;
  }
  return any;
}

void append_facing_samples(const CellSet& set, const Cell& c, const Vec3& camera, std::vector<Vec3>& ends) {
  for (std::uint32_t s = c.first_sample; s < c.first_sample + c.num_samples; ++s)
    if (faces_camera(set, s, camera)) ends.push_back(set.samples[s]);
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
                                                 const RunContext& ctx, OcclusionStats* stats) {
  const std::size_t n = set.cells.size();
  std::vector<std::vector<CellView>> views(n);
  std::vector<std::uint8_t> candidate(n);
  std::vector<std::uint32_t> first_segment(n + 1);
  std::vector<Vec3> ends;
  TraceResult traced;
  // Index ranges of each container's cells and of the open space, checking
  // that cells come grouped that way (make_cells writes them so).
  std::vector<std::pair<std::size_t, std::size_t>> container_range(scene.containers.size(), {0, 0});
  std::pair<std::size_t, std::size_t> open_range{n, n};
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    const int c = set.cells[i].container;
    while (j < n && set.cells[j].container == c) ++j;
    auto& r = c < 0 ? open_range : container_range.at(c);
    if (r.second != r.first) throw Error("compute_views: cells of a container are not contiguous");
    r = {i, j};
    i = j;
  }
  for (std::size_t k = 0; k < keyplaces.size(); ++k) {
    const KeyplaceCamera& kp = keyplaces[k];
    ctx.throw_if_stopped("occlusion");
    if (kp.container >= static_cast<int>(scene.containers.size()))
      throw Error("compute_views: key-place '" + kp.id + "' names container " + std::to_string(kp.container));
    const CameraPlacement cam = camera_at(scene, kp);
    // Which cells can this camera see at all (policy, field of view, range)?
    // Under the own-key-place policy only its container's cells and the open
    // space are tested (cells come grouped by container, open space last).
    std::fill(candidate.begin(), candidate.end(), 0);
    std::vector<std::pair<std::size_t, std::size_t>> ranges;
    if (options.container_cells_from_own_keyplaces) {
      if (kp.container >= 0) ranges.push_back(container_range[kp.container]);
      ranges.push_back(open_range);
    } else {
      ranges.push_back({0, n});
    }
    for (const auto& range : ranges)
      objsearch::detail::parallel_chunks(range.second - range.first, 2048, ctx.threads, [] {},
                                         [&](std::size_t b, std::size_t e) {
        for (std::size_t i = range.first + b; i < range.first + e; ++i)
          candidate[i] = cell_in_view(scene.camera, cam, set, set.cells[i]) ? 1 : 0;
      });
    // Segments to the facing samples of every candidate, in cell order.
    ends.clear();
    for (std::size_t i = 0; i < n; ++i) {
      first_segment[i] = static_cast<std::uint32_t>(ends.size());
      if (candidate[i]) append_facing_samples(set, set.cells[i], cam.position, ends);
    }
    first_segment[n] = static_cast<std::uint32_t>(ends.size());
    const auto t0 = std::chrono::steady_clock::now();
    rays.trace(&cam.position, 1, ends.data(), ends.size(), traced, options.trace, ctx.threads);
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
      if (options.open_cells_unoccluded_only && set.cells[i].container < 0 &&
          std::any_of(mask.begin(), mask.end(), [](std::uint64_t w) { return w != 0; }))
        continue;
      CellView v;
      v.keyplace = static_cast<int>(k);
      for (int w = 0; w < traced.words; ++w)
        for (std::uint64_t bits = mask[w]; bits; bits &= bits - 1) v.occluders.push_back(w * 64 + __builtin_ctzll(bits));
      views[i].push_back(std::move(v));
    }
    ctx.report("occlusion", k + 1, keyplaces.size());
  }
  return views;
}

}  // namespace objsearch::perception
