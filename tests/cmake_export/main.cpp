// Consumer of the installed/exported objsearch library: reads a problem,
// plans it with the connected-components planner and prints the result.
#include <objsearch/objsearch.hpp>
#include <objsearch/version.hpp>

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer PROBLEM.json\n";
    return 2;
  }
  try {
    std::cout << "objsearch " << OBJSEARCH_VERSION << "\n";
    objsearch::Problem p = objsearch::read_problem_file(argv[1]);
    objsearch::Plan plan = objsearch::plan(p, "connected-components");
    std::cout << "planner " << plan.planner << " cost " << plan.cost
              << " expected_time " << plan.expected_time << "\n";
  } catch (const objsearch::Error& e) {
    std::cerr << "consumer: objsearch::Error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "consumer: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
