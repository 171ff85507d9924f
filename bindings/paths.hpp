#pragma once
// File names from Python: str or any os.PathLike.
#include <pybind11/pybind11.h>

#include <string>

namespace objsearch::bindings {

inline std::string path_of(const pybind11::handle& path) {
  return pybind11::str(pybind11::module_::import("os").attr("fspath")(path)).cast<std::string>();
}

}  // namespace objsearch::bindings
