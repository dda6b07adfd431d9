#pragma once
/// @file conformance_case.h
/// What the conformance suites share: where a case's modules come from (a Registries provider)
/// and how a case is named. A case names a registered module plus its parameters; every module a
/// suite builds, the one under test and the ones driving it, is created through the registries.

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "lesplan/core/params.h"
#include "lesplan/core/registry.h"

namespace lesplan::testing {

/// Returns the registries a suite creates its modules from: typically a function-local static
/// Registries filled by registerBuiltins() and by the plugin under test (its register function or
/// loadPlugin()). Called when a test runs, never during static initialisation.
using RegistriesProvider = const Registries& (*)();

/// A GoogleTest name for module `module` with `params`: the module name, then each key and value,
/// joined by '_', every character other than a letter or digit replaced by '_'.
/// caseName("les", {{"depth", std::string("exact")}}) == "les_depth_exact".
[[nodiscard]] std::string caseName(std::string_view module, const Params& params);

/// "name {key=value, ...}": how GoogleTest prints a case.
void printCase(std::string_view module, const Params& params, std::ostream& os);

/// The cases bound to `registries` (what the LESPLAN_..._CONFORMANCE macros hand to GoogleTest).
/// Case is one of the suites' case structs; each has a `registries` member.
template <class Case>
[[nodiscard]] std::vector<Case> bindRegistries(RegistriesProvider registries,
                                               std::vector<Case> cases) {
  for (Case& c : cases) c.registries = registries;
  return cases;
}

/// The registries of a bound case; throws Error when the case was not bound.
[[nodiscard]] const Registries& registriesOf(RegistriesProvider provider);

}  // namespace lesplan::testing
