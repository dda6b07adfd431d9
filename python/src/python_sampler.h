#pragma once
/// @file python_sampler.h
/// Samplers written in Python: the objects a Python sampler receives (the planner view, the
/// planner's generator, an iteration's changes) and the C++ Sampler that calls it.

#include <memory>
#include <string>
#include <utility>

#include "bindings.h"

namespace lesplan::python {

/// The name of the capsules lesplan._lesplan._sampler_capsule(sampler) returns: a
/// std::unique_ptr<Sampler>* holding the Python sampler as a C++ Sampler.
inline constexpr const char* kSamplerCapsuleName = "lesplan.Sampler";

/// The read-only planner view as Python sees it. It refers to the planner's view only while the
/// planner calls the sampler (setup, sample, update); any use after the call is an Error, never a
/// dangling read. Every accessor copies what it returns.
class ViewHandle {
 public:
  [[nodiscard]] const PlannerView& get() const {
    if (view_ == nullptr) {
      throw Error("the planner view is valid only during the sampler call that received it");
    }
    return *view_;
  }
  void bind(const PlannerView* view) { view_ = view; }
  /// A vertex id given from Python, checked against the graph.
  [[nodiscard]] VertexId vertex(std::int64_t id) const;

 private:
  const PlannerView* view_ = nullptr;
};

/// The planner's generator during a sampler call, or a generator of its own (lesplan.Rng(seed)).
class RngHandle {
 public:
  RngHandle() = default;
  explicit RngHandle(std::uint64_t seed) : own_(std::make_unique<Rng>(seed)), rng_(own_.get()) {}
  [[nodiscard]] Rng& get() const {
    if (rng_ == nullptr) {
      throw Error("the planner's generator is valid only during the sampler call that received it");
    }
    return *rng_;
  }
  void bind(Rng* rng) { rng_ = rng; }

 private:
  std::unique_ptr<Rng> own_;
  Rng* rng_ = nullptr;
};

/// One iteration's graph changes, valid during update() (each accessor copies), with the view.
class ChangesHandle {
 public:
  [[nodiscard]] const ChangeLog& get() const;
  void bind(const ChangeLog* log) { log_ = log; }
  /// The ViewHandle of the same call.
  py::object view;

 private:
  const ChangeLog* log_ = nullptr;
};

/// A Sampler whose setup(), sample() and update() call a Python object's methods (the object
/// derives from lesplan.Sampler). Each call takes the GIL. sample() must return `dimension`
/// finite values inside the bounds, else the planner stops with an Error naming the problem.
class PythonSampler final : public Sampler {
 public:
  /// Precondition: the GIL is held.
  explicit PythonSampler(py::object sampler);
  ~PythonSampler() override;

  /// True when the exception that last left sample() or update() was raised there (by the Python
  /// code, KeyboardInterrupt included, or by the check of its result); resets the flag. Such an
  /// exception leaves the planner consistent: sample() runs before the iteration changes the
  /// graph, update() after, and the changes an update() that raised missed are delivered again
  /// with the next iteration's.
  [[nodiscard]] bool takeRaised() { return std::exchange(raised_, false); }

 protected:
  void doSetup(const PlannerView& view) override;
  void doSample(const PlannerView& view, Rng& rng, StateRef out) override;
  void doUpdate(const PlannerView& view, const ChangeLog& changes) override;
  void doCounters(CounterList& out) const override;

 private:
  /// sample() with the GIL held: calls the Python method and checks its result.
  void sampleWithGil(const PlannerView& view, Rng& rng, StateRef out);

  py::object sampler_, sample_, update_, setup_;
  py::object view_, rng_, changes_;
  ViewHandle* viewHandle_;
  RngHandle* rngHandle_;
  ChangesHandle* changesHandle_;
  std::string name_;
  /// False when the Python class keeps lesplan.Sampler's no-op update() / setup().
  bool callsUpdate_ = true;
  bool callsSetup_ = true;
  bool raised_ = false;
};

/// A registered module created from Python (lesplan.sampler("les", p_les=0.5),
/// lesplan.growth("extend"), ...): plugged into a planner, which then owns it, or (a sampler)
/// driven from a Python sampler through setup, sample and update.
template <class T>
class OwnedModule {
 public:
  OwnedModule(std::string kind, std::string name, std::unique_ptr<T> module)
      : kind_(std::move(kind)), name_(std::move(name)), module_(std::move(module)) {}
  [[nodiscard]] T& get() const {
    if (!module_) {
      throw Error(kind_ + " '" + name_ + "' belongs to a planner already (create another one)");
    }
    return *module_;
  }
  /// Hands the module over to a planner; this object is then spent.
  [[nodiscard]] std::unique_ptr<T> take() {
    get();
    return std::move(module_);
  }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::string& kind() const { return kind_; }

 private:
  std::string kind_;
  std::string name_;
  std::unique_ptr<T> module_;
};

using SamplerModule = OwnedModule<Sampler>;
using GrowthModule = OwnedModule<Growth>;
using ProcessingModule = OwnedModule<Processing>;
using RefinementModule = OwnedModule<Refinement>;

}  // namespace lesplan::python
