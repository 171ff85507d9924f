// Every validation rule of problem-format.md, one case each, from the shared
// table data/validation/cases.json (the CLI tests read the same table).
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <limits>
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
