// Every validation rule of problem-format.md, one case each, from the shared
// table data/validation/cases.json (the CLI tests read the same table).
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <limits>
#include <thread>
#include <nlohmann/json.hpp>

#include "objsearch/objsearch.hpp"

using namespace objsearch;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

TEST_CASE("every validation rule has a case that names field, index and rule", "[validation]") {
  std::ifstream in(std::string(OBJSEARCH_DATA_DIR) + "/validation/cases.json");
  REQUIRE(in);
  nlohmann::json cases = nlohmann::json::parse(in);
  REQUIRE(cases.size() >= 40);
  for (const auto& c : cases) {
    const std::string rule = c.at("rule"), expect = c.at("expect");
    INFO(rule);
    const std::string text = c.at("problem").is_string() ? c.at("problem").get<std::string>() : c.at("problem").dump();
    try {
      problem_from_json(text, "case.json");
      FAIL("accepted: " << rule);
    } catch (const Error& e) {
      CHECK_THAT(e.what(), StartsWith("case.json: "));
      CHECK_THAT(e.what(), Contains(expect));
      CHECK(std::string(e.what()).find('\n') == std::string::npos);
    }
  }
}

TEST_CASE("validate() checks problems built in C++ too", "[validation]") {
  Problem p = read_problem_file(std::string(OBJSEARCH_DATA_DIR) + "/problems/two-shelves.json");
  validate(p);
  {
    Problem q = p;
    q.start = 7;
    CHECK_THROWS_WITH(validate(q), Contains("start: names no key-place (index 7)"));
  }
  {
    Problem q = p;
    q.objects[0].keyplace = -1;
    CHECK_THROWS_WITH(validate(q), Contains("objects[0].keyplace: names no key-place"));
  }
  {
    Problem q = p;
    q.cells[1].views[0].occluders.push_back(9);
    CHECK_THROWS_WITH(validate(q), Contains("cells[1].views[0].occluders[2]: names no object (index 9)"));
  }
  {
    Problem q = p;
    q.objects[0].grasps.clear();
    CHECK_THROWS_WITH(validate(q), Contains("objects[0].grasps: must list at least one grasp"));
  }
  {
    Problem q = p;
    q.cells[0].weight = std::nan("");
    CHECK_THROWS_WITH(validate(q), Contains("cells[0].weight: must be positive"));
  }
  {
    Problem q = p;
    q.travel_time[0][1] = std::numeric_limits<double>::infinity();
    CHECK_THROWS_WITH(validate(q), Contains("travel_time[0][1]: must be finite"));
  }
}

TEST_CASE("the triangle inequality has 1e-9 relative slack", "[validation]") {
  Problem p = read_problem_file(std::string(OBJSEARCH_DATA_DIR) + "/problems/two-shelves.json");
  // 0 -> 2 directly is 6.5; via shelf_a it is 4 + 3 = 7.
  p.travel_time[0][2] = p.travel_time[2][0] = 7.0 * (1 + 0.5e-9);
  CHECK_NOTHROW(validate(p));
  p.travel_time[0][2] = p.travel_time[2][0] = 7.0 * (1 + 2e-9);
  CHECK_THROWS_WITH(validate(p), Contains("triangle inequality"));
}

TEST_CASE("deep nesting is refused before the parser recurses, and a folder is not a file", "[validation]") {
  // 75,000 arrays inside meta crashed the parser (stack overflow).
  std::string deep = "{\"format\": \"objsearch.problem/1\", \"meta\": ";
  deep += std::string(75000, '[') + std::string(75000, ']') + "}";
  CHECK_THROWS_WITH(problem_from_json(deep, "deep.json"),
                    StartsWith("deep.json: line 1: nested deeper than 256 arrays and objects"));
  // Brackets inside strings do not count.
  std::string quoted = "{\"format\": \"" + std::string(1000, '[') + "\"}";
  CHECK_THROWS_WITH(problem_from_json(quoted, "q.json"), !Contains("nested deeper"));
  CHECK_THROWS_WITH(read_problem_file(OBJSEARCH_DATA_DIR), Contains(": is a folder, not a problem file"));
}

TEST_CASE("reading, validating and compiling stop at a StopScope's flag or clock, and only then", "[validation]") {
  const std::string file = std::string(OBJSEARCH_DATA_DIR) + "/problems/default.json";
  std::atomic<bool> cancel{false};
  Termination t;
  t.cancel = &cancel;
  const Problem p = read_problem_file(file);
  {
    const StopScope scope(&t);
    CHECK_NOTHROW(read_problem_file(file));  // flag down, no clock: as without a scope
    CHECK_NOTHROW(compile(p));
    cancel = true;
    try {
      validate(p, "F");
      FAIL("validate ran to the end with the flag up");
    } catch (const Stopped& e) {
      CHECK(e.reason() == StopReason::cancelled);
      CHECK_THAT(e.what(), StartsWith("F: cancelled"));
    }
    CHECK_THROWS_AS(read_problem_file(file), Stopped);
    CHECK_THROWS_AS(compile(p), Stopped);
  }
  CHECK_NOTHROW(validate(p));  // the scope is gone
  Termination clock;
  clock.time_limit_s = 0.0;
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const StopScope scope(&clock);
  try {
    (void)read_problem_file(file);
    FAIL("read past its time limit");
  } catch (const Stopped& e) {
    CHECK(e.reason() == StopReason::time);
  }
}

TEST_CASE("plan(): a stop while compiling is a plan that says so, not an exception", "[validation]") {
  const Problem p = read_problem_file(std::string(OBJSEARCH_DATA_DIR) + "/problems/default.json");
  RunContext ctx;
  ctx.termination.time_limit_s = 0.0;  // passed by the first poll, in compile
  const Plan timed_out = plan(p, "greedy", {}, ctx);
  CHECK(timed_out.status == Status::timeout);
  CHECK(timed_out.stop_reason == StopReason::time);
  CHECK(timed_out.steps.empty());
  CHECK_THAT(timed_out.message, StartsWith("compile: stopped at the time limit"));
  std::atomic<bool> cancel{true};
  ctx.termination.time_limit_s = 10.0;
  ctx.termination.cancel = &cancel;
  CHECK(plan(p, "greedy", {}, ctx).status == Status::cancelled);
  cancel = false;
  CHECK_FALSE(plan(p, "greedy", {}, ctx).steps.empty());
}
