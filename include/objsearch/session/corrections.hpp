#pragma once
// Known objects found elsewhere than the problem had them, or not there at
// all (docs/execution.md, "Moved and missing objects"): what Python's
// Search.moved and Search.missing do, for a robot loop in C++. In
// objsearch::scene (it rebuilds with the builder); the session is in core.
#include <string>

#include "objsearch/builder/problem_builder.hpp"
#include "objsearch/session/search_session.hpp"

namespace objsearch::session {

/// After observe() of the step that showed them: `entries` is a JSON list
/// of corrections (geometry::corrections_from_yaml's: `{"id", "pose",
/// "container"?}` or `{"id", "missing": true}`). They are merged by id
/// into those the session holds (corrected_objects(): a later entry for an
/// object replaces its earlier one), `builder` (the session's scene, with
/// the session's revealed objects) is given the merged list
/// (set_corrections) and its rebuilt problem, with the report's motions,
/// goes to update_problem; the session then keeps the merged list (saved
/// as "corrected"). Error naming the object and why for an object the
/// search has picked (it is no longer where any pose of the scene puts
/// it) and for what set_corrections refuses; on error the session and the
/// builder are as they were. `moved_during_search`: the objects may have
/// moved at any moment (SearchSession::update_problem_moved, the cells of
/// the two builds matched by pose); else the map was wrong from the start
/// (update_problem: the history replayed).
void apply_corrections(SearchSession& session, builder::ProblemBuilder& builder, const std::string& entries,
                       bool moved_during_search = false);

/// The corrections a saved session file holds, for its builder before
/// load(): set_corrections(corrections_from_yaml(saved_corrected_objects)).
void restore_corrections(builder::ProblemBuilder& builder, const std::string& session_path);

}  // namespace objsearch::session
