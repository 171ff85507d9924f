#include "objsearch/problem/plan.hpp"

#include "objsearch/error.hpp"

namespace objsearch {

const char* to_string(Status status) {
  switch (status) {
    case Status::optimal: return "optimal";
    case Status::bounded: return "bounded";
    case Status::feasible: return "feasible";
    case Status::timeout: return "timeout";
    case Status::infeasible: return "infeasible";
    case Status::out_of_memory: return "out_of_memory";
    case Status::cancelled: return "cancelled";
  }
  return "?";
}

Status status_from_string(const std::string& text) {
  for (Status s : {Status::optimal, Status::bounded, Status::feasible, Status::timeout,
                   Status::infeasible, Status::out_of_memory, Status::cancelled})
    if (text == to_string(s)) return s;
  throw Error("unknown plan status '" + text + "'");
}

}  // namespace objsearch
