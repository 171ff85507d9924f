#pragma once
// Long C++ work (planning, building) from Python: it runs on a worker
// thread with the GIL released while this thread looks for signals every
// 20 ms. Ctrl-C sets the run's cancel flag, waits for the work to stop and
// raises KeyboardInterrupt. A Python callback the work calls (progress,
// improvements) takes the GIL; if it raises, the run is cancelled and its
// exception is raised here afterwards.
#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <limits>
#include <future>
#include <memory>
#include <thread>
#include <utility>

#include "objsearch/error.hpp"
#include "objsearch/search/termination.hpp"

namespace objsearch::bindings {

namespace py = pybind11;

class Interruptible {
 public:
  std::atomic<bool>& cancel() { return cancel_; }

  /// Wraps a Python callable for calls from the worker thread.
  /// The std::function may be copied on any thread: it holds the callable
  /// through a shared pointer whose deleter takes the GIL.
  template <class... Args>
  std::function<void(Args...)> callback(const py::object& fn) {
    if (fn.is_none()) return {};
    std::shared_ptr<py::object> held(new py::object(fn), [](py::object* o) {
      py::gil_scoped_acquire gil;
      delete o;
    });
    return [this, held](Args... args) {
      py::gil_scoped_acquire gil;
      if (error_) return;
      try {
        (*held)(args...);
      } catch (py::error_already_set& e) {
        error_ = std::make_unique<py::error_already_set>(std::move(e));
        cancel_ = true;
      }
    };
  }

  template <class Work>
  auto run(Work&& work) -> decltype(work()) {
    using R = decltype(work());
    std::promise<R> promise;
    std::future<R> result = promise.get_future();
    std::thread worker([&] {
      try {
        promise.set_value(work());
      } catch (...) {
        promise.set_exception(std::current_exception());
      }
    });
    bool interrupted = false;
    for (;;) {
      bool ready;
      {
        py::gil_scoped_release release;
        ready = result.wait_for(std::chrono::milliseconds(20)) == std::future_status::ready;
      }
      if (ready) break;
      if (PyErr_CheckSignals() != 0) {
        interrupted = true;
        cancel_ = true;
        py::gil_scoped_release release;
        result.wait();
        break;
      }
    }
    worker.join();
    if (interrupted) throw py::error_already_set();
    if (error_) {
      auto e = std::move(error_);
      throw std::move(*e);
    }
    return result.get();  // rethrows the work's exception
  }

 private:
  std::atomic<bool> cancel_{false};
  std::unique_ptr<py::error_already_set> error_;
};

/// A Python time limit in seconds: None is no limit; negative is an error.
inline double time_limit_seconds(const py::object& time_limit) {
  if (time_limit.is_none()) return std::numeric_limits<double>::infinity();
  const double s = time_limit.cast<double>();
  if (!(s >= 0)) throw Error("time_limit must be a non-negative number of seconds");
  return s;
}

/// Work with no Termination of its own (reading, validating a problem) on
/// a worker thread: its loops poll a StopScope, so Ctrl-C stops it within
/// milliseconds (KeyboardInterrupt), and so does `time_limit_s` (Stopped).
template <class Work>
auto run_polled(Work&& work, double time_limit_s = std::numeric_limits<double>::infinity()) -> decltype(work()) {
  Interruptible run;
  Termination termination;
  termination.cancel = &run.cancel();
  termination.time_limit_s = time_limit_s;
  return run.run([&] {
    const StopScope scope(&termination);
    return work();
  });
}

}  // namespace objsearch::bindings
