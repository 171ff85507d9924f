#pragma once
// File names from Python: str or any os.PathLike.
#include <pybind11/pybind11.h>

#include <string>

#include "objsearch/error.hpp"

namespace objsearch::bindings {

/// The file name's bytes as the OS sees them (os.fsencode: a name that is
/// not UTF-8, as argv gives it with surrogate escapes, round-trips). A NUL
/// would cut the name short in the C library: refused.
inline std::string path_of(const pybind11::handle& path) {
  const auto os = pybind11::module_::import("os");
  std::string out = pybind11::bytes(os.attr("fsencode")(os.attr("fspath")(path))).cast<std::string>();
  if (out.find('\0') != std::string::npos)
    throw Error("file name " + pybind11::repr(path).cast<std::string>() + " contains a NUL character");
  return out;
}

}  // namespace objsearch::bindings
