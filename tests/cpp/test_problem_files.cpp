// Compact problem files: the cell_runs encoding and gzip, each checked
// against the plain cell list it must mean.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "objsearch/compressed_file.hpp"
#include "objsearch/generators/random_structured.hpp"
#include "objsearch/objsearch.hpp"

using namespace objsearch;
using Catch::Matchers::Contains;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Two key-places, two objects; cells given by hand in both encodings.
const char* kHead = R"({"format": "objsearch.problem/1", "name": "runs",
  "keyplaces": [{"id": "s", "kind": "start"}, {"id": "c", "kind": "container"}], "start": "s",
  "travel_time": [[0, 2], [2, 0]],
  "objects": [{"id": "a", "keyplace": "c", "pick_time": 1}, {"id": "b", "keyplace": "c", "pick_time": 3}],)";
const char* kA = R"([{"keyplace": "c", "occluders": ["a"]}])";
const char* kB = R"([{"keyplace": "c", "occluders": ["a", "b"]}])";

std::string list_form() {
  std::string cells;
  auto add = [&](const char* w, const char* v) {
    cells += (cells.empty() ? "" : ",") + std::string(R"({"weight": )") + w + R"(, "views": )" + v + "}";
  };
  add("0.5", kA); add("0.5", kA); add("0.5", kB); add("0.5", kA); add("0.25", kA);
  return std::string(kHead) + R"("cells": [)" + cells + "]}";
}

std::string runs_form(const std::string& runs) {
  return std::string(kHead) + R"("cell_views": [)" + kA + "," + kB + R"(], "cell_runs": )" + runs + "}";
}

}  // namespace

TEST_CASE("cell runs expand to the cells they stand for, in order", "[problem][json][runs]") {
  const Problem list = problem_from_json(list_form(), "list.json");
  const Problem runs = problem_from_json(runs_form("[[0, 0.5, 2], [1, 0.5, 1], [0, 0.5, 1], [0, 0.25, 1]]"), "runs.json");
  CHECK(problem_to_json(runs) == problem_to_json(list));
  // And the writer finds exactly those runs: same view list and weight, consecutive.
  const nlohmann::json j = nlohmann::json::parse(problem_to_json(list, 1, CellEncoding::Runs));
  CHECK_FALSE(j.contains("cells"));
  CHECK(j.at("cell_views").size() == 2);
  CHECK(j.at("cell_runs") == nlohmann::json::parse("[[0, 0.5, 2], [1, 0.5, 1], [0, 0.5, 1], [0, 0.25, 1]]"));
  CHECK(j.at("name") == "runs");
}

TEST_CASE("bundled and generated problems read back the same from the compact form", "[problem][json][runs]") {
  std::vector<Problem> problems;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(OBJSEARCH_DATA_DIR) + "/problems"))
    if (entry.path().extension() == ".json") problems.push_back(read_problem_file(entry.path().string()));
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    generators::RandomStructuredOptions o;
    o.num_objects = 4 + static_cast<int>(seed % 6);
    problems.push_back(generators::random_structured(seed, o));
  }
  for (const Problem& p : problems) {
    INFO(p.name);
    for (int indent : {-1, 0, 1, 2}) {
      const std::string compact = problem_to_json(p, indent, CellEncoding::Runs);
      CHECK(problem_to_json(problem_from_json(compact, "compact")) == problem_to_json(p));
    }
  }
}

TEST_CASE("bad cell runs are refused with the field named", "[problem][json][runs]") {
  auto err = [](const std::string& runs) { return problem_from_json(runs_form(runs), "r.json"); };
  CHECK_THROWS_WITH(err("[[2, 0.5, 1]]"), Contains("r.json: cell_runs[0][0]: must be from 0 to 1"));
  CHECK_THROWS_WITH(err("[[0, 0.5, 0]]"), Contains("r.json: cell_runs[0][2]: must be from 1 to"));
  CHECK_THROWS_WITH(err("[[0, 0.5, 2.0]]"), Contains("r.json: cell_runs[0][2]: must be a whole number"));
  CHECK_THROWS_WITH(err("[[0, 0.5]]"), Contains("r.json: cell_runs[0]: must be [view list index, weight, count]"));
  CHECK_THROWS_WITH(err("[[0, -1, 1]]"), Contains("r.json: cells[0].weight"));
  CHECK_THROWS_WITH(err("[[0, \"x\", 1]]"), Contains("r.json: cell_runs[0][1]: must be a number"));
  // Past the format's limit: refused by the count, before any cell exists.
  CHECK_THROWS_WITH(err("[[0, 1e-9, 18446744073709551615]]"), Contains("cell_runs[0][2]: must be from 1 to 20000000"));
  CHECK_THROWS_WITH(err("[[0, 1e-9, 19999999], [1, 1e-9, 2]]"), Contains("r.json: cell_runs: more than 20000000 cells"));
  std::string both = list_form();
  both.insert(both.rfind('}'), R"(, "cell_runs": [])");
  CHECK_THROWS_WITH(problem_from_json(both, "b.json"), Contains("b.json: cells: give cells, or cell_views with cell_runs"));
  std::string empty_list = std::string(kHead) + R"("cell_views": [[]], "cell_runs": [[0, 1, 1]]})";
  CHECK_THROWS_WITH(problem_from_json(empty_list, "e.json"), Contains("e.json: cell_views[0]: must list at least one view"));
  std::string bad_view = std::string(kHead) + R"("cell_views": [[{"keyplace": "x", "occluders": []}]], "cell_runs": []})";
  CHECK_THROWS_WITH(problem_from_json(bad_view, "v.json"), Contains("v.json: cell_views[0][0].keyplace: names no key-place ('x')"));
}

TEST_CASE("a problem file named .gz is written compressed and read back", "[problem][json][gzip]") {
  const Problem p = read_problem_file(std::string(OBJSEARCH_DATA_DIR) + "/problems/mobile-small.json");
  const auto dir = std::filesystem::temp_directory_path() / "objsearch-test-gz";
  std::filesystem::create_directories(dir);
  const std::string gz = (dir / "p.json.gz").string(), plain = (dir / "p.json").string();
  write_problem_file(p, gz);
  write_problem_file(p, plain, CellEncoding::List);
  const std::string bytes = slurp(gz);
  REQUIRE(is_gzip(bytes));
  CHECK(gunzip(bytes, "x") == problem_to_json(p, 1, CellEncoding::Runs) + "\n");
  CHECK(problem_to_json(read_problem_file(gz)) == problem_to_json(p));
  CHECK(slurp(plain) == problem_to_json(p) + "\n");
  // Two members, as `cat a.gz b.gz` makes, inflate to both texts (gunzip's rule).
  CHECK(gunzip(gzip("ab") + gzip("cd"), "two") == "abcd");
  // Damage: a truncated stream and a flipped byte name the file.
  std::ofstream(dir / "cut.json.gz", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  CHECK_THROWS_WITH(read_problem_file((dir / "cut.json.gz").string()), Contains("cut.json.gz: not a whole gzip stream"));
  std::string flipped = bytes;
  flipped[flipped.size() - 6] = static_cast<char>(flipped[flipped.size() - 6] ^ 0x55);  // inside the CRC/length trailer
  std::ofstream(dir / "flip.json.gz", std::ios::binary) << flipped;
  CHECK_THROWS_WITH(read_problem_file((dir / "flip.json.gz").string()), Contains("flip.json.gz: not a whole gzip stream"));
  std::filesystem::remove_all(dir);
}
