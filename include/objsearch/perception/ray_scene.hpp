#pragma once
// All-hits segment queries with Embree 3. The Embree device and scene are
// owned here (RAII); no RTC type appears in this header. A query answers,
// for each segment, which movable objects it crosses before its end (every
// hit along it, not only the first) and whether static geometry crosses it.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "objsearch/geometry/mesh.hpp"

namespace objsearch::perception {

using geometry::Vec3;

enum class TraceMethod {
  /// Segments sorted along a space-filling curve of their direction and
  /// traced in packets of 16 with Embree's coherent flag; a static hit ends
  /// the segment (it is blocked whatever objects it also crosses).
  Coherent,
  /// The baseline: one rtcIntersect1 per segment in input order, a filter
  /// rejecting every hit, no early end.
  Plain,
};

struct TraceOptions {
  TraceMethod method = TraceMethod::Coherent;
};

/// Per segment: a bit per movable object hit before the end, and whether
/// static geometry is hit. When `blocked`, the object bits are cleared (a
/// blocked segment sees nothing, so which objects it crosses is moot).
struct TraceResult {
  int words = 0;  ///< 64-bit words per segment
  std::vector<std::uint64_t> masks;
  std::vector<std::uint8_t> blocked;

  std::size_t size() const { return blocked.size(); }
  bool hit(std::size_t segment, int object) const {
    return (masks[segment * words + object / 64] >> (object % 64)) & 1u;
  }
  const std::uint64_t* mask(std::size_t segment) const { return masks.data() + segment * words; }
};

class RayScene {
 public:
  /// One Embree geometry per movable object (its index is its id in the
  /// results) and one for all static triangles. Empty meshes are allowed.
  RayScene(const std::vector<geometry::TriangleMesh>& objects, const geometry::TriangleMesh& statics);
  ~RayScene();
  RayScene(RayScene&&) noexcept;
  RayScene& operator=(RayScene&&) noexcept;
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  int num_objects() const;

  /// Segments origins[i] -> ends[i]; `num_origins` is 1 (one origin for all,
  /// as at a key-place) or `num_ends`. On `threads` threads (0: all
  /// hardware threads); the result does not depend on it.
  void trace(const Vec3* origins, std::size_t num_origins, const Vec3* ends, std::size_t num_ends,
             TraceResult& out, const TraceOptions& options = {}, int threads = 0) const;
  TraceResult trace(const Vec3& origin, const std::vector<Vec3>& ends, const TraceOptions& options = {},
                    int threads = 0) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace objsearch::perception
