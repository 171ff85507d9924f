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

namespace {

/// Index ranges of each container's cells and of the open space, checking
/// that cells come grouped that way (make_cells writes them so).
struct CellRanges {
  std::vector<std::pair<std::size_t, std::size_t>> container;
  std::pair<std::size_t, std::size_t> open;
  CellRanges(const geometry::Scene& scene, const CellSet& set) : container(scene.containers.size(), {0, 0}) {
    const std::size_t n = set.cells.size();
    open = {n, n};
    for (std::size_t i = 0; i < n;) {
      std::size_t j = i;
      const int c = set.cells[i].container;
      while (j < n && set.cells[j].container == c) ++j;
      auto& r = c < 0 ? open : container.at(c);
      if (r.second != r.first) throw Error("compute_views: cells of a container are not contiguous");
      r = {i, j};
      i = j;
    }
  }
};

/// The views one camera placement at key-place k gives: for each cell it
/// sees (`seen`), its occluders (`occluders`, scene object indices).
class PlacementTracer {
 public:
  PlacementTracer(const geometry::Scene& scene, const CellSet& set, const RayScene& rays,
                  const OcclusionOptions& options, const RunContext& ctx, const CellRanges& ranges)
      : scene_(scene), set_(set), rays_(rays), options_(options), ctx_(ctx), ranges_(ranges),
        candidate_(set.cells.size()), first_segment_(set.cells.size() + 1) {}

  /// Calls add(cell, occluders) for every cell the placement sees.
  template <class Add>
  void trace(const KeyplaceCamera& kp, const CameraPlacement& cam, OcclusionStats* stats, Add&& add) {
    const std::size_t n = set_.cells.size();
    // Which cells can this camera see at all (policy, field of view, range)?
    // Under the own-key-place policy only its container's cells and the open
    // space are tested (cells come grouped by container, open space last).
    std::fill(candidate_.begin(), candidate_.end(), 0);
    std::vector<std::pair<std::size_t, std::size_t>> tested;
    if (options_.container_cells_from_own_keyplaces) {
      if (kp.container >= 0) tested.push_back(ranges_.container[kp.container]);
      tested.push_back(ranges_.open);
    } else {
      tested.push_back({0, n});
    }
    for (const auto& range : tested)
      objsearch::detail::parallel_chunks(range.second - range.first, 2048, ctx_.threads, [] {},
                                         [&](std::size_t b, std::size_t e) {
        for (std::size_t i = range.first + b; i < range.first + e; ++i)
          candidate_[i] = cell_in_view(scene_.camera, cam, set_, set_.cells[i]) ? 1 : 0;
      });
    // Segments to the facing samples of every candidate, in cell order.
    ends_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      first_segment_[i] = static_cast<std::uint32_t>(ends_.size());
      if (candidate_[i]) append_facing_samples(set_, set_.cells[i], cam.position, ends_);
    }
    first_segment_[n] = static_cast<std::uint32_t>(ends_.size());
    const auto t0 = std::chrono::steady_clock::now();
    rays_.trace(&cam.position, 1, ends_.data(), ends_.size(), traced_, options_.trace, ctx_.threads);
    if (stats) {
      stats->segments += ends_.size();
      stats->trace_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    std::vector<std::uint64_t> mask(traced_.words);
    std::vector<int> occluders;
    for (std::size_t i = 0; i < n; ++i) {
      if (!candidate_[i]) continue;
      std::fill(mask.begin(), mask.end(), 0);
      bool blocked = false;
      for (std::uint32_t s = first_segment_[i]; s < first_segment_[i + 1] && !blocked; ++s) {
        blocked = traced_.blocked[s] != 0;
        const std::uint64_t* m = traced_.mask(s);
        for (int w = 0; w < traced_.words; ++w) mask[w] |= m[w];
      }
      if (blocked) continue;
      if (options_.open_cells_unoccluded_only && set_.cells[i].container < 0 &&
          std::any_of(mask.begin(), mask.end(), [](std::uint64_t w) { return w != 0; }))
        continue;
      occluders.clear();
      for (int w = 0; w < traced_.words; ++w)
        for (std::uint64_t bits = mask[w]; bits; bits &= bits - 1) occluders.push_back(w * 64 + __builtin_ctzll(bits));
      add(i, occluders);
    }
  }

 private:
  const geometry::Scene& scene_;
  const CellSet& set_;
  const RayScene& rays_;
  const OcclusionOptions& options_;
  const RunContext& ctx_;
  const CellRanges& ranges_;
  std::vector<std::uint8_t> candidate_;
  std::vector<std::uint32_t> first_segment_;
  std::vector<Vec3> ends_;
  TraceResult traced_;
};

/// Adds a view of key-place k unless one at k needs a subset of its
/// occluders (that one is never revealed later); drops the views at k it
/// makes redundant.
void add_view(std::vector<CellView>& views, int k, const std::vector<int>& occluders) {
  for (const CellView& v : views)
    if (v.keyplace == k && std::includes(occluders.begin(), occluders.end(), v.occluders.begin(), v.occluders.end()))
      return;
  views.erase(std::remove_if(views.begin(), views.end(),
                             [&](const CellView& v) {
                               return v.keyplace == k && std::includes(v.occluders.begin(), v.occluders.end(),
                                                                       occluders.begin(), occluders.end());
                             }),
              views.end());
  views.push_back({k, occluders});
}

}  // namespace

std::vector<std::vector<CellView>> compute_views(const geometry::Scene& scene, const CellSet& set,
                                                 const std::vector<KeyplaceCamera>& keyplaces,
                                                 const RayScene& rays, const OcclusionOptions& options,
                                                 const RunContext& ctx, OcclusionStats* stats) {
  std::vector<std::vector<CellView>> views(set.cells.size());
  const CellRanges ranges(scene, set);
  PlacementTracer tracer(scene, set, rays, options, ctx, ranges);
  for (std::size_t k = 0; k < keyplaces.size(); ++k) {
    const KeyplaceCamera& kp = keyplaces[k];
    ctx.throw_if_stopped("occlusion");
    if (kp.container >= static_cast<int>(scene.containers.size()))
      throw Error("compute_views: key-place '" + kp.id + "' names container " + std::to_string(kp.container));
    for (const CameraPlacement& cam : scan_placements(scene, kp, options.rig))
      tracer.trace(kp, cam, stats, [&](std::size_t cell, const std::vector<int>& occluders) {
        add_view(views[cell], static_cast<int>(k), occluders);
      });
    ctx.report("occlusion", k + 1, keyplaces.size());
  }
  return views;
}

}  // namespace objsearch::perception
