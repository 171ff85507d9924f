#pragma once
// Which thread of a search is running: 0 the caller's, 1 the parallel
// best-first search's worker (best_first.hpp). A domain whose bound keeps a
// memo keeps one per slot, so no memo is ever written by one thread while
// another reads it.
namespace objsearch {

constexpr int kSearchSlots = 2;
inline thread_local int search_slot = 0;

}  // namespace objsearch
