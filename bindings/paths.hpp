#pragma once
// File names from Python: str or any os.PathLike.
#include <pybind11/pybind11.h>

#include <string>

#include "objsearch/error.hpp"

namespace objsearch::bindings {

/// The check of object types that only label a signature: any object is one.
inline bool any_object(PyObject*) { return true; }

/// A file-name argument: any object, converted by path_of. Not
/// std::filesystem::path (pybind11/stl/filesystem.h): its caster turns a
/// NUL into a TypeError about the overload rather than our one-line Error;
/// this type exists only so that signatures and stubs say what is accepted.
class PathLike : public pybind11::object {
  PYBIND11_OBJECT_DEFAULT(PathLike, object, any_object)
  using object::object;
};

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

namespace pybind11::detail {
template <>
struct handle_type_name<objsearch::bindings::PathLike> {
  static constexpr auto name = const_name("str | os.PathLike[str]");
};
}  // namespace pybind11::detail
