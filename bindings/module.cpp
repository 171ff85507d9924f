// The private extension objsearch._core: one init_<module> per C++ module.
#include <cstring>

#include <pybind11/pybind11.h>

#include "objsearch/error.hpp"
#include "objsearch/search/termination.hpp"

namespace py = pybind11;

namespace {

/// Messages quote the user's bytes (a file name, an id) which need not be
/// UTF-8: undecodable bytes are shown as \xNN rather than turning the
/// error into a UnicodeDecodeError about the message itself.
py::object message(const char* what) {
  return py::reinterpret_steal<py::object>(
      PyUnicode_DecodeUTF8(what, static_cast<Py_ssize_t>(std::strlen(what)), "backslashreplace"));
}

}  // namespace

void init_problem(py::module_& m);
void init_planners(py::module_& m);
void init_generators(py::module_& m);
void init_perception(py::module_& m);
void init_scene(py::module_& m);
void init_robot(py::module_& m);
void init_builder(py::module_& m);
void init_evaluate(py::module_& m);
void init_session(py::module_& m);

PYBIND11_MODULE(_core, m) {
  m.doc() = "objsearch's C++ core (private: use the objsearch package)";
  m.attr("__version__") = OBJSEARCH_VERSION_STRING;
  // Bad input and misuse: a ValueError whose message names file, field, rule.
  static py::exception<objsearch::Error> error(m, "Error", PyExc_ValueError);
  // Work that was told to stop (a build's cancel flag or time limit).
  static py::exception<objsearch::Stopped> stopped(m, "Stopped", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const objsearch::Error& e) {
      py::set_error(error, message(e.what()));
    } catch (const objsearch::Stopped& e) {
      py::set_error(stopped, message(e.what()));
    }
  });
  init_problem(m);
  init_planners(m);
  init_evaluate(m);
  init_generators(m);
  init_perception(m);
  init_scene(m);
  init_robot(m);
  init_builder(m);
  init_session(m);
}
