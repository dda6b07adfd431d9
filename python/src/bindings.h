#pragma once
/// @file bindings.h
/// Pieces shared by the files of the `lesplan` Python module (pybind11).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "lesplan/lesplan.h"

namespace lesplan::python {

namespace py = pybind11;

/// The registries of the process: the built-in modules plus the plugins load_plugin() loaded.
Registries& registries();

/// Python keyword arguments (or a dict) as module parameters: bool, int, float and str values;
/// anything else is an Error naming the key. `what` names the owner in the error.
Params toParams(const py::handle& mapping, const std::string& what);

/// A Python value as a state of dimension `dimension` (a sequence or array of floats); throws
/// Error naming `what` for another length, another shape or a value that is not finite.
State toState(const py::handle& value, Eigen::Index dimension, const std::string& what);

/// A copy of a state as a 1-D float64 array.
py::array_t<double> toArray(ConstStateRef x);

void bindModules(py::module_& m);
void bindSamplers(py::module_& m);
void bindEnvironment(py::module_& m);
void bindPlanner(py::module_& m);
void bindBench(py::module_& m);

}  // namespace lesplan::python
