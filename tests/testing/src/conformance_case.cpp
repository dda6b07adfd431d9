#include "lesplan/testing/conformance_case.h"

#include <cctype>
#include <cstdio>
#include <variant>

#include "lesplan/core/types.h"

namespace lesplan::testing {
namespace {

std::string valueText(const ParamValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::string>) {
          return v;
        } else if constexpr (std::is_same_v<T, double>) {
          char buffer[32];
          std::snprintf(buffer, sizeof buffer, "%g", v);
          return buffer;
        } else {
          return std::to_string(v);
        }
      },
      value);
}

}  // namespace

std::string caseName(std::string_view module, const Params& params) {
  std::string name(module);
  for (const auto& [key, value] : params.values()) name += "_" + key + "_" + valueText(value);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

void printCase(std::string_view module, const Params& params, std::ostream& os) {
  os << module << " {";
  const char* separator = "";
  for (const auto& [key, value] : params.values()) {
    os << separator << key << "=" << valueText(value);
    separator = ", ";
  }
  os << "}";
}

const Registries& registriesOf(RegistriesProvider provider) {
  if (provider == nullptr) {
    throw Error("conformance case without registries: instantiate the suite with its macro");
  }
  return provider();
}

}  // namespace lesplan::testing
