// The `lesplan._lesplan` extension module: the registries, lesplan.Error, modules() and the
// conversions every binding uses. python/lesplan/__init__.py re-exports it.
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.h"

#ifndef LESPLAN_VERSION
#define LESPLAN_VERSION "unknown"
#endif

namespace lesplan::python {

Registries& registries() {
  static Registries* r = [] {
    auto* created = new Registries();  // never destroyed: plugins' modules may outlive exit
    registerBuiltins(*created);
    return created;
  }();
  return *r;
}

Params toParams(const py::handle& mapping, const std::string& what) {
  Params params;
  if (mapping.is_none()) return params;
  if (!py::isinstance<py::dict>(mapping))
    throw Error(what + ": parameters must be a dict, got " +
                std::string(py::str(py::type::of(mapping).attr("__name__"))));
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(mapping)) {
    const std::string name = py::str(key);
    if (py::isinstance<py::bool_>(value)) {
      params.set(name, value.cast<bool>());
    } else if (PyIndex_Check(value.ptr()) && !PySequence_Check(value.ptr())) {
      params.set(name, value.cast<std::int64_t>());
    } else if (py::isinstance<py::float_>(value) || PyFloat_Check(value.ptr())) {
      params.set(name, value.cast<double>());
    } else if (py::isinstance<py::str>(value)) {
      params.set(name, value.cast<std::string>());
    } else {
      try {  // NumPy floating scalars and other objects with __float__
        params.set(name, py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>());
      } catch (const py::error_already_set&) {
        throw Error(what + ": parameter '" + name + "' must be a bool, int, float or str, got " +
                    std::string(py::str(py::type::of(value).attr("__name__"))));
      }
    }
  }
  return params;
}

State toState(const py::handle& value, Eigen::Index dimension, const std::string& what) {
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!array) {
    PyErr_Clear();
    throw Error(what + ": expected " + std::to_string(dimension) + " numbers, got " +
                std::string(py::str(py::type::of(value).attr("__name__"))));
  }
  if (array.ndim() != 1 || array.size() != dimension) {
    throw Error(what + ": expected a 1-D array of " + std::to_string(dimension) + " numbers, got " +
                std::to_string(array.size()) + " in " + std::to_string(array.ndim()) +
                " dimension(s)");
  }
  State x = Eigen::Map<const State>(array.data(), dimension);
  requireFiniteState(x, dimension, what);
  return x;
}

py::array_t<double> toArray(ConstStateRef x) {
  py::array_t<double> out(x.size());
  std::copy(x.data(), x.data() + x.size(), out.mutable_data());
  return out;
}

namespace {

py::object paramValue(const ParamValue& v) {
  return std::visit([](const auto& x) -> py::object { return py::cast(x); }, v);
}

py::dict paramInfo(const ParamSpec& p) {
  py::dict d;
  d["type"] = std::string(toString(p.type));
  d["default"] = paramValue(p.defaultValue);
  d["description"] = p.description;
  d["summary"] = p.typeSummary();
  if (!p.choices.empty()) d["choices"] = p.choices;
  if (p.type == ParamType::kInt || p.type == ParamType::kDouble) d["range"] = p.range.toString();
  if (!p.unit.empty()) d["unit"] = p.unit;
  return d;
}

template <class R>
py::dict registryInfo(const R& registry) {
  py::dict out;
  for (const auto& [name, entry] : registry.entries()) {
    py::dict params;
    for (const ParamSpec& p : entry.params) params[py::str(p.name)] = paramInfo(p);
    py::dict e;
    e["description"] = entry.description;
    e["params"] = params;
    out[py::str(name)] = e;
  }
  return out;
}

}  // namespace

void bindModules(py::module_& m) {
  m.def(
      "modules",
      [] {
        const Registries& r = registries();
        py::dict out;
        out["environments"] = registryInfo(r.environments);
        out["samplers"] = registryInfo(r.samplers);
        out["growth"] = registryInfo(r.growth);
        out["processing"] = registryInfo(r.processing);
        out["refinement"] = registryInfo(r.refinement);
        out["collision"] = registryInfo(r.collision);
        return out;
      },
      "every registered module, by kind, with its description and parameters (type, default, "
      "range or choices, unit, doc): what `lesplan list` prints");
  m.def(
      "load_plugin", [](const std::string& path) { loadPlugin(path, registries()); },
      py::arg("path"), "loads a plugin shared library: its modules join the registries");
}

}  // namespace lesplan::python

PYBIND11_MODULE(_lesplan, m) {
  namespace lp = lesplan::python;
  m.doc() = "lesplan: sampling-based motion planning (C++ core, pybind11 bindings)";
  m.attr("__version__") = LESPLAN_VERSION;
  pybind11::register_exception<lesplan::Error>(m, "Error", PyExc_RuntimeError);
  lp::bindModules(m);
  lp::bindSamplers(m);
  lp::bindEnvironment(m);
  lp::bindPlanner(m);
  lp::bindBench(m);
}
