#pragma once
/// @file environment_file.h
/// Environments defined in a YAML file, loaded at run time (no recompilation).
///
/// Format (type "potential", the potential cost-maps of the LES paper's experiments):
/// @code{.yaml}
/// name: my-costmap          # optional; default: the file name without extension
/// type: potential
/// dimension: 3
/// bounds: {lower: [0, 0, 0], upper: [10, 10, 10]}
/// start: [1, 1, 1]
/// goal: {state: [9, 9, 9], tolerance: 0.0}   # tolerance optional (0); or {lower: [...], upper:
/// [...]} eta: 0.5                  # the range (maximum edge length) of the experiment cost:
/// {amplitude: 9, width: 1, centres: [[2, 3, 5], [5, 5, 5]], closed_form: true}
/// @endcode
/// In `cost`, amplitude (default 9) and closed_form (default true) are optional; centres may be
/// an empty list. Centres may lie outside the bounds; start and goal must lie inside them.
/// Other `type`s (robot scenes) are dispatched by the loader's table of types.

#include <memory>
#include <string>
#include <vector>

#include "lesplan/core/problem.h"

namespace lesplan {

/// Loads the environment described by the YAML file at `path`. Throws a one-line Error naming the
/// file, the line and the key for: a missing or unreadable file, a YAML syntax error, an unknown
/// `type`, unknown or missing keys, ill-typed values, vectors of the wrong length, NaN or infinite
/// numbers, bounds with lower >= upper, a start or goal outside the bounds.
[[nodiscard]] std::unique_ptr<Environment> loadEnvironmentFile(const std::string& path);

/// The same for YAML text; `source` names the text in error messages and gives the default name
/// (its file name without extension).
[[nodiscard]] std::unique_ptr<Environment> parseEnvironmentYaml(const std::string& text,
                                                                const std::string& source);

/// The `type:` values the loader accepts ("potential").
[[nodiscard]] std::vector<std::string> environmentFileTypes();

}  // namespace lesplan
