#pragma once
// A 3D scene with hidden objects, or a map the world differs from, as the
// simulator sees it (Dogar et al. Sec. 9, docs/execution.md): the robot's
// problem is what it knows (the builder sets hidden objects aside, the
// map has every object where the scene file puts it), the world is the
// scene with every object, where the world's corrections put them.
// Perfect perception is the perception code's own rule on the world: the
// target is seen when its cell is (the truth problem's views), an object
// is seen when its surface samples are all in view with nothing in front
// (ProblemBuilder::object_views), and a mapped place is seen empty when
// the object's surface there would be. In objsearch::scene.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "objsearch/builder/problem_builder.hpp"
#include "objsearch/problem/problem.hpp"

namespace objsearch::session {

class HiddenWorld {
 public:
  /// Builds the truth (every hidden object revealed, the known objects
  /// where `world` puts them: moved, or missing) and where each hidden or
  /// moved object, and each mapped place `world` empties, is seen from; the
  /// robot's problems are built when first asked. Error naming the entry
  /// for a correction of a hidden object (the world corrects the map; a
  /// hidden object is where the scene has it) and for what
  /// ProblemBuilder::set_corrections refuses.
  HiddenWorld(geometry::Scene scene, builder::BuildOptions options = {}, RunContext ctx = {},
              std::vector<geometry::ObjectCorrection> world = {});

  /// Hidden objects, in the scene file's order.
  std::size_t hidden() const { return hidden_ids_.size(); }
  const std::string& hidden_id(std::size_t h) const { return hidden_ids_.at(h); }
  /// The robot's problem once the hidden objects flagged in `revealed` are
  /// known: the builder with them revealed (only the stages that read the
  /// objects rebuilt), kept per set.
  const Problem& known(const std::vector<bool>& revealed);
  /// The same with these corrections of the map too (entries of world()).
  const Problem& known(const std::vector<bool>& revealed, const std::vector<geometry::ObjectCorrection>& corrected);
  /// Where the world differs from the map, as given.
  const std::vector<geometry::ObjectCorrection>& world() const { return world_; }
  /// The problem with every object: where the target may really be.
  const Problem& truth() const { return truth_; }
  /// The hidden objects in plain view from where the robot starts (a scene
  /// that calls them hidden is wrong about those; the simulator reveals
  /// them before the first plan).
  std::vector<bool> revealed_at_start() const;
  /// Is hidden object h entirely in view from (problem) key-place `at` with
  /// the objects `removed` (ids) gone, every other object in place?
  bool visible(std::size_t h, int at, const std::vector<std::string>& removed) const;
  /// What the camera at `at` (with `removed`, ids, gone) shows of world()
  /// entry c: kSeen, the object where the world has it (a moved one, entirely
  /// in view); kEmpty, its mapped place seen empty; kNothing.
  enum Sight { kNothing, kEmpty, kSeen };
  Sight sight(std::size_t c, int at, const std::vector<std::string>& removed) const;
  /// The corrections the robot makes of world() entry c given what it
  /// shows: the entry itself once seen (or for a missing object once its
  /// place is seen empty), `{id, missing}` for a moved object whose place is
  /// seen empty.
  geometry::ObjectCorrection correction(std::size_t c, Sight seen) const;
  /// The world() entries whose mapped place entry c's object fills where
  /// the world has it: seeing it there, the robot knows they are not there.
  const std::vector<std::size_t>& displaces(std::size_t c) const { return displaces_.at(c); }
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
  std::vector<geometry::ObjectCorrection> world_;
  /// Per world() entry: where the object is seen at its world pose (a moved
  /// one), where its mapped place is seen empty; occluders as ids.
  std::vector<std::vector<std::pair<int, std::vector<std::string>>>> seen_views_, empty_views_;
  std::vector<std::vector<std::size_t>> displaces_;
  std::map<std::pair<std::vector<bool>, std::string>, Problem> known_;
  int builds_ = 0;
  double build_seconds_ = 0.0;
  std::vector<std::vector<std::string>> build_stages_;
};

}  // namespace objsearch::session
