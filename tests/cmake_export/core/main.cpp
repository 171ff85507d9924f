// Consumer of objsearch::core alone: reads a problem, plans it with every
// registered planner that takes it, and prints each cost.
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
    const objsearch::Problem p = objsearch::read_problem_file(argv[1]);
    for (const objsearch::PlannerInfo& info : objsearch::planner_list()) {
      if (info.single_keyplace_only && !p.single_keyplace()) continue;
      const objsearch::Plan plan = objsearch::plan(p, info.name);
      std::cout << "planner " << plan.planner << " " << objsearch::to_string(plan.status) << " cost " << plan.cost
                << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "consumer: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
