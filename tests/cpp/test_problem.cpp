// The problem type: JSON round trips, cell grouping, plan evaluation.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "objsearch/objsearch.hpp"

using namespace objsearch;
using Catch::Matchers::Contains;

namespace {
std::string data(const std::string& name) { return std::string(OBJSEARCH_DATA_DIR) + "/problems/" + name; }
}  // namespace

TEST_CASE("every bundled problem survives a JSON round trip", "[problem][json]") {
  for (const auto& entry : std::filesystem::directory_iterator(std::string(OBJSEARCH_DATA_DIR) + "/problems")) {
    if (entry.path().extension() != ".json") continue;
    INFO(entry.path());
    Problem p = read_problem_file(entry.path().string());
    std::string once = problem_to_json(p);
    Problem q = problem_from_json(once, "round-trip");
    CHECK(problem_to_json(q) == once);
    // Unknown top-level keys (meta) are kept.
    nlohmann::json original = nlohmann::json::parse(std::ifstream(entry.path()));
    if (original.contains("meta")) CHECK(nlohmann::json::parse(once).at("meta") == original.at("meta"));
  }
}

TEST_CASE("grasps and pick_time forms are kept as written", "[problem][json]") {
  Problem p = read_problem_file(data("grasp-alternatives.json"));
  REQUIRE(p.objects[1].has_grasp_list);
  REQUIRE(p.objects[1].grasps.size() == 2);
  CHECK(p.objects[1].min_time() == 3.0);
  nlohmann::json j = nlohmann::json::parse(problem_to_json(p));
  CHECK(j["objects"][0].contains("pick_time"));
  CHECK(j["objects"][1].contains("grasps"));
  CHECK_FALSE(j["objects"][1].contains("pick_time"));
}

TEST_CASE("cells with the same views merge into weighted groups", "[problem][groups]") {
  Problem p = read_problem_file(data("mobile-small.json"));
  CompiledProblem cp = compile(p);
  CHECK(cp.groups.size() < p.cells.size());
  double w = 0.0;
  std::size_t cells = 0;
  for (const CellGroup& g : cp.groups) {
    w += g.weight;
    cells += g.cells.size();
    // Every merged cell has the group's views (as sets).
    for (int c : g.cells) CHECK(p.cells[c].views.size() >= g.views.size());
  }
  CHECK(std::fabs(w - p.total_weight()) < 1e-12);
  CHECK(cells == p.cells.size());

  // A view needing a superset of another view's occluders at the same
  // key-place is dropped; order and duplicates do not matter.
  Problem q = read_problem_file(data("two-shelves.json"));
  q.cells[0].views = {{1, {0, 1}}, {1, {0}}};  // box+bottle, or box alone
  q.cells[1].views = {{1, {0}}};
  CompiledProblem cq = compile(q);
  CHECK(cq.groups.size() == 2);  // cells 0 and 1 merge
  CHECK(cq.groups[0].views.size() == 1);
  CHECK(cq.groups[0].cells == std::vector<int>{0, 1});
}

TEST_CASE("evaluation of problem-format.md's example plan", "[problem][evaluate]") {
  Problem p = read_problem_file(data("two-shelves.json"));
  std::vector<Step> steps = {Step::move(1), Step::pick(1), Step::pick(0)};
  Evaluation ev = evaluate(p, steps);
  CHECK(ev.cost == Approx(6.75).epsilon(1e-12));
  CHECK(ev.expected_time == Approx(18.75).epsilon(1e-12));
  REQUIRE(ev.steps.size() == 3);
  CHECK(ev.steps[0].duration == 4.0);
  CHECK(ev.steps[0].revealed == 0.0);
  CHECK(ev.steps[1].revealed == Approx(0.01));
  CHECK(ev.steps[2].revealed == Approx(0.35));
  CHECK(ev.reveal_time == std::vector<double>{19.0, 19.0, 10.0});
  CHECK(ev.complete_after == 2);

  // Via the door: the third cell is seen on arrival there.
  Evaluation door = evaluate(p, {Step::move(2), Step::move(1), Step::pick(1), Step::pick(0)});
  CHECK(door.reveal_time[2] == 6.5);
  CHECK(door.cost == Approx(0.36 * 6.5 + 0.35 * 3 + 0.35 * 6 + 0.35 * 9));
}

TEST_CASE("illegal and incomplete plans are errors that name the step", "[problem][evaluate]") {
  Problem p = read_problem_file(data("two-shelves.json"));
  CHECK_THROWS_WITH(evaluate(p, {Step::move(0)}), Contains("steps[0]: cannot move to 'start': the robot is already there"));
  CHECK_THROWS_WITH(evaluate(p, {Step::pick(1)}), Contains("steps[0]: cannot pick 'bottle' at 'start': it is picked from 'shelf_a'"));
  CHECK_THROWS_WITH(evaluate(p, {Step::move(1), Step::pick(0)}), Contains("steps[1]: cannot pick 'box': blocked by 'bottle'"));
  CHECK_THROWS_WITH(evaluate(p, {Step::move(1), Step::pick(1), Step::pick(1)}), Contains("steps[2]: cannot pick 'bottle': it was already removed"));
  CHECK_THROWS_WITH(evaluate(p, {Step::move(1), Step::pick(1)}), Contains("the plan is incomplete: 2 of 3 cells are never revealed (first: cells[0])"));
  // Steps after completion are legal and free.
  Evaluation ev = evaluate(p, {Step::move(1), Step::pick(1), Step::pick(0), Step::move(2)});
  CHECK(ev.cost == Approx(6.75));
  CHECK(ev.complete_after == 2);
}

TEST_CASE("an error quoting control characters is one line", "[problem][json]") {
  // An id with a newline made the message two lines, a NUL cut it short.
  const Error e(std::string("F.json: objects[0].blocked_by[0]: names no object ('a\nb") + '\0' + "c\td\x7f')");
  CHECK(std::string(e.what()) == "F.json: objects[0].blocked_by[0]: names no object ('a\\nb\\x00c\\td\\x7f')");
}

TEST_CASE("plans round-trip through objsearch.plan/1", "[problem][json]") {
  Problem p = read_problem_file(data("two-shelves.json"));
  Plan plan = objsearch::plan(p, "exact");
  std::string text = plan_to_json(p, plan);
  nlohmann::json j = nlohmann::json::parse(text);
  CHECK(j["format"] == "objsearch.plan/1");
  CHECK(j["stats"]["lower_bound"].get<double>() == Approx(6.75));
  Plan back = plan_from_json(p, text);
  CHECK(evaluate(p, back.steps).cost == Approx(plan.cost));
  CHECK_THROWS_WITH(plan_from_json(p, R"({"format":"objsearch.plan/1","steps":[{"action":"pick","object":"cup"}]})", "x.json"),
                    Contains("x.json: steps[0].object: names no object ('cup')"));
}

TEST_CASE("files are written whole or not at all", "[problem][json]") {
  Problem p = read_problem_file(data("two-shelves.json"));
  auto dir = std::filesystem::temp_directory_path() / "objsearch-test-write";
  std::filesystem::create_directories(dir);
  std::string path = (dir / "p.json").string();
  write_problem_file(p, path);
  CHECK(problem_to_json(read_problem_file(path)) == problem_to_json(p));
  CHECK_THROWS_WITH(write_problem_file(p, (dir / "missing" / "p.json").string()), Contains("cannot write"));
  int files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  CHECK(files == 1);  // no temporary left behind
  std::filesystem::remove_all(dir);
  CHECK_THROWS_WITH(read_problem_file("/nonexistent/p.json"), Contains("/nonexistent/p.json: cannot open problem file"));
}
