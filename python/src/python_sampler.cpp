#include "python_sampler.h"

#include "graph_handle.h"

namespace lesplan::python {
namespace {

/// Binds the handles to the planner's objects for one call and unbinds them when it returns or
/// throws, so that nothing the Python code kept refers to them afterwards.
class CallScope {
 public:
  CallScope(ViewHandle* view, const PlannerView* target, RngHandle* rng = nullptr,
            Rng* rngTarget = nullptr, ChangesHandle* changes = nullptr,
            const ChangeLog* log = nullptr)
      : view_(view), rng_(rng), changes_(changes) {
    view_->bind(target);
    if (rng_) rng_->bind(rngTarget);
    if (changes_) changes_->bind(log);
  }
  ~CallScope() {
    view_->bind(nullptr);
    if (rng_) rng_->bind(nullptr);
    if (changes_) changes_->bind(nullptr);
  }
  CallScope(const CallScope&) = delete;
  CallScope& operator=(const CallScope&) = delete;

 private:
  ViewHandle* view_;
  RngHandle* rng_;
  ChangesHandle* changes_;
};

/// True when `method` is lesplan.Sampler's own (no-op) method, not an override.
bool isDefaultMethod(const py::object& method) { return py::hasattr(method, "_lesplan_default"); }

std::string formatState(const double* x, py::ssize_t n) {
  std::string s = "[";
  for (py::ssize_t i = 0; i < n && i < 8; ++i) s += (i ? ", " : "") + std::to_string(x[i]);
  return s + (n > 8 ? ", ...]" : "]");
}

}  // namespace

VertexId ViewHandle::vertex(std::int64_t id) const { return checkedVertex(get().graph, id); }

const ChangeLog& ChangesHandle::get() const {
  if (log_ == nullptr) {
    throw Error("the changes are valid only during the update() call that received them");
  }
  return *log_;
}

PythonSampler::PythonSampler(py::object sampler)
    : sampler_(std::move(sampler)),
      sample_(sampler_.attr("sample")),
      update_(sampler_.attr("update")),
      setup_(sampler_.attr("setup")),
      view_(py::cast(std::make_unique<ViewHandle>())),
      rng_(py::cast(std::make_unique<RngHandle>())),
      changes_(py::cast(std::make_unique<ChangesHandle>())),
      viewHandle_(view_.cast<ViewHandle*>()),
      rngHandle_(rng_.cast<RngHandle*>()),
      changesHandle_(changes_.cast<ChangesHandle*>()),
      name_(py::str(py::type::of(sampler_).attr("__name__"))) {
  changesHandle_->view = view_;
  callsUpdate_ = !isDefaultMethod(update_);
  callsSetup_ = !isDefaultMethod(setup_);
}

PythonSampler::~PythonSampler() {
  if (!Py_IsInitialized()) {  // the interpreter is gone: nothing left to release
    for (py::object* o : {&sampler_, &sample_, &update_, &setup_, &view_, &rng_, &changes_})
      o->release();
    return;
  }
  py::gil_scoped_acquire gil;
  changesHandle_->view = py::object();
  for (py::object* o : {&sampler_, &sample_, &update_, &setup_, &view_, &rng_, &changes_})
    *o = py::object();
}

void PythonSampler::doSetup(const PlannerView& view) {
  if (!callsSetup_) return;
  py::gil_scoped_acquire gil;
  CallScope scope(viewHandle_, &view);
  setup_(view_);
}

void PythonSampler::doSample(const PlannerView& view, Rng& rng, StateRef out) {
  py::gil_scoped_acquire gil;
  try {
    sampleWithGil(view, rng, out);
  } catch (...) {
    raised_ = true;
    throw;
  }
}

void PythonSampler::sampleWithGil(const PlannerView& view, Rng& rng, StateRef out) {
  py::object result;
  {
    CallScope scope(viewHandle_, &view, rngHandle_, &rng);
    result = sample_(view_, rng_);
  }
  if (result.is_none()) {
    throw Error("Python sampler " + name_ + ": sample() returned None, expected an array of " +
                std::to_string(out.size()) + " floats");
  }
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(result);
  if (!array) {
    PyErr_Clear();
    throw Error("Python sampler " + name_ + ": sample() must return an array of " +
                std::to_string(out.size()) + " floats, got " +
                std::string(py::str(py::type::of(result).attr("__name__"))));
  }
  if (array.ndim() != 1 || array.size() != out.size()) {
    throw Error("Python sampler " + name_ + ": sample() returned " + std::to_string(array.size()) +
                " values in " + std::to_string(array.ndim()) +
                " dimension(s), expected a 1-D array of " + std::to_string(out.size()));
  }
  const double* x = array.data();
  for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = x[i];
  if (!out.allFinite() || !view.space.contains(out)) {
    throw Error("Python sampler " + name_ + ": sample() returned a state " +
                (out.allFinite() ? "outside the bounds " : "that is not finite ") +
                formatState(x, array.size()));
  }
}

void PythonSampler::doUpdate(const PlannerView& view, const ChangeLog& changes) {
  if (!callsUpdate_) return;
  py::gil_scoped_acquire gil;
  CallScope scope(viewHandle_, &view, nullptr, nullptr, changesHandle_, &changes);
  try {
    update_(changes_);
  } catch (...) {
    raised_ = true;
    throw;
  }
}

void PythonSampler::doCounters(CounterList& out) const {
  py::gil_scoped_acquire gil;
  if (!py::hasattr(sampler_, "counters")) return;
  const py::object counters = sampler_.attr("counters")();
  if (counters.is_none()) return;
  for (const auto& [key, value] : py::cast<py::dict>(counters)) {
    out.emplace_back(py::cast<std::string>(key), py::cast<std::int64_t>(value));
  }
}

}  // namespace lesplan::python
