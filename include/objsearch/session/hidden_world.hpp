#pragma once
// A 3D scene with hidden objects as the simulator sees it (Dogar et al.
// Sec. 9, docs/execution.md): the robot's problem is what it knows (the
// builder sets hidden objects aside), the world is the scene with every
// object. Perfect perception is the perception code's own rule on the
// whole scene: the target is seen when its cell is (the truth problem's
// views), a hidden object is revealed when its surface samples are all in
// view with nothing in front (ProblemBuilder::object_views). In
// objsearch::scene.
#include <map>
#include <string>
#include <vector>

#include "objsearch/builder/problem_builder.hpp"
#include "objsearch/problem/problem.hpp"

namespace objsearch::session {

class HiddenWorld {
 public:
  /// Builds the truth (every hidden object revealed) and where each hidden
  /// object is seen from; the robot's problems are built when first asked.
  HiddenWorld(geometry::Scene scene, builder::BuildOptions options = {}, RunContext ctx = {});

  /// Hidden objects, in the scene file's order.
  std::size_t hidden() const { return hidden_ids_.size(); }
  const std::string& hidden_id(std::size_t h) const { return hidden_ids_.at(h); }
  /// The robot's problem once the hidden objects flagged in `revealed` are
  /// known: the builder with them revealed (only the stages that read the
  /// objects rebuilt), kept per set.
  const Problem& known(const std::vector<bool>& revealed);
  /// The problem with every object: where the target may really be.
  const Problem& truth() const { return truth_; }
  /// The hidden objects in plain view from where the robot starts (a scene
  /// that calls them hidden is wrong about those; the simulator reveals
  /// them before the first plan).
  std::vector<bool> revealed_at_start() const;
  /// Is hidden object h entirely in view from (problem) key-place `at` with
  /// the objects `removed` (ids) gone, every other object in place?
  bool visible(std::size_t h, int at, const std::vector<std::string>& removed) const;
  /// Is truth cell `cell` seen from `at` with `removed` (ids) gone?
  bool target_seen(int cell, int at, const std::vector<std::string>& removed) const;

  /// Builds so far (one per revealed set), their seconds, and the stages
  /// each ran (ProblemBuilder::stages_run after its set_revealed).
  int builds() const { return builds_; }
  double build_seconds() const { return build_seconds_; }
  const std::vector<std::vector<std::string>>& build_stages() const { return build_stages_; }

 private:
  std::vector<bool> removed_in_truth(const std::vector<std::string>& removed) const;

  builder::ProblemBuilder builder_;
  std::vector<std::string> hidden_ids_;
  Problem truth_;
  /// Per hidden object: its views, occluders as truth problem object indices
  /// (views needing an object the truth problem lacks, one that can never
  /// be picked, dropped).
  std::vector<std::vector<View>> hidden_views_;
  std::map<std::vector<bool>, Problem> known_;
  int builds_ = 0;
  double build_seconds_ = 0.0;
  std::vector<std::vector<std::string>> build_stages_;
};

}  // namespace objsearch::session
