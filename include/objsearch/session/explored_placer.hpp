#pragma once
// Re-use of explored space when picking (docs/execution.md, "Re-use of
// explored space"): a SearchSession's Placer that asks the builder of its
// problem where the object goes in the session's state. In objsearch::scene.
#include <memory>

#include "objsearch/builder/problem_builder.hpp"
#include "objsearch/session/search_session.hpp"

namespace objsearch::session {

/// The builder's state of a session about to pick `planned.target`: the
/// cells seen (those the session has seen, those in view at the start and
/// those the look behind the object shows), the objects moved (this one
/// too) and where the moved ones stand (their recorded placed poses).
/// Error when the session's problem is not the builder's (objects by id,
/// cell count).
builder::ExploredState explored_state(builder::ProblemBuilder& builder, const SearchSession& session,
                                      const Action& planned);

/// A Placer calling builder.place_now(explored_state(...)); the same state
/// gives the same place (kept, so that a simulator's many runs of one plan
/// pay each placement once). The builder must stay the one whose problem
/// the session plans (rebuild both on a reveal or correction).
Placer explored_placer(std::shared_ptr<builder::ProblemBuilder> builder);

}  // namespace objsearch::session
