#pragma once
// JSON in and out for objsearch.problem/1 and objsearch.plan/1.
// Reading validates: a problem that loads is a problem every planner accepts.
#include <cstdint>
#include <string>

#include "objsearch/atomic_file.hpp"

#include "objsearch/problem/plan.hpp"
#include "objsearch/problem/problem.hpp"

namespace objsearch {

inline constexpr const char* kProblemFormat = "objsearch.problem/1";
inline constexpr const char* kPlanFormat = "objsearch.plan/1";

/// A compact file may not expand to more cells than this (about 2 GB).
inline constexpr std::int64_t kMaxCells = 20'000'000;

/// How a problem's cells are written (both read back to the same problem):
/// List, one `cells` entry per cell; Runs, each distinct view list once in
/// `cell_views` and the cells as runs [view list, weight, count] in
/// `cell_runs` (docs/problem-format.md). Merom0's 810k cells: 123 MB -> 1 MB.
enum class CellEncoding { List, Runs };

/// Parses and validates; `source` names the input in error messages.
Problem problem_from_json(const std::string& text, const std::string& source = "<problem>");
/// Reads a problem file; gzip-compressed content (any name) is inflated.
Problem read_problem_file(const std::string& path);
std::string problem_to_json(const Problem& problem, int indent = 1, CellEncoding cells = CellEncoding::List);
/// Writes through a temporary file and a rename: never a half-written file.
/// A name ending in ".gz" is written gzip-compressed.
void write_problem_file(const Problem& problem, const std::string& path, CellEncoding cells = CellEncoding::Runs);

/// Plans name key-places and objects by id; reading resolves them against
/// `problem` (durations and revealed weights in the file are not trusted:
/// evaluate the plan to recompute them).
std::string plan_to_json(const Problem& problem, const Plan& plan, int indent = 1);
Plan plan_from_json(const Problem& problem, const std::string& text,
                    const std::string& source = "<plan>");
Plan read_plan_file(const Problem& problem, const std::string& path);

}  // namespace objsearch
