// `lesplan completion bash`: a bash completion script generated from the commands' options and
// the registries (module and environment names, their parameter keys).
#include <algorithm>
#include <iostream>
#include <map>

#include "cli_common.h"

namespace lesplan::cli {
namespace {

/// An option whose value names a registered module (or environment), and the option of its
/// parameters ("--sampler" and "--sampler-param"); `separator` joins several names in one value
/// ('+' for a refinement chain, ',' for a list).
struct ModuleOption {
  std::string option;
  std::string paramOption;
  std::string kind;
  char separator = '\0';
};

const std::vector<ModuleOption> kModuleOptions = {
    {"--sampler", "--sampler-param", "sampler"},
    {"--growth", "--growth-param", "growth"},
    {"--processing", "--processing-param", "processing"},
    {"--collision", "--collision-param", "collision"},
    {"--refinement", "--refinement-param", "refinement", '+'},
    {"--env", "--env-param", "environment"},
    {"--samplers", "", "sampler", ','},  // reference-cost
};

/// Options (and positionals, by their name) whose value is a file or directory.
const std::vector<std::string> kPathOptions = {
    "--env-file",  "--urdf",       "--srdf",  "--scene", "--request", "--package-path",
    "-p",          "--plugin",     "--db",    "--out",   "-o",        "--output",
    "--three-dir", "--script-dir", "--python"};

/// Module names and the parameter keys of each, by kind ("sampler", ...).
using ModuleTable = std::map<std::string, std::map<std::string, std::vector<std::string>>>;

template <class R>
void addRegistry(ModuleTable& table, const R& registry) {
  auto& modules = table[registry.kind()];
  for (const auto& [name, entry] : registry.entries()) {
    auto& keys = modules[name];
    for (const ParamSpec& p : entry.params) keys.push_back(p.name);
  }
}

ModuleTable moduleTable(const Registries& r) {
  ModuleTable table;
  addRegistry(table, r.samplers);
  addRegistry(table, r.growth);
  addRegistry(table, r.processing);
  addRegistry(table, r.collision);
  addRegistry(table, r.refinement);
  addRegistry(table, r.environments);
  return table;
}

/// `words` joined by spaces, each suffixed with `suffix`.
std::string joined(const std::vector<std::string>& words, const std::string& suffix = "") {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : " ") + w + suffix;
  return s;
}

std::vector<std::string> namesOf(const ModuleTable& table, const std::string& kind) {
  std::vector<std::string> names;
  for (const auto& [name, keys] : table.at(kind)) names.push_back(name);
  return names;
}

/// The helpers of the script: _lesplan_words WORDS [SEP] completes $cur among WORDS (after the
/// last SEP of $cur), _lesplan_files completes paths, _lesplan_value OPTION DEFAULT is the value
/// of OPTION on the line (else DEFAULT).
const char* const kHelpers = R"(_lesplan_words() {
  local head=""
  if [[ -n $2 && $cur == *"$2"* ]]; then head=${cur%"$2"*}$2; fi
  COMPREPLY=($(compgen -P "$head" -W "$1" -- "${cur#"$head"}"))
}
_lesplan_files() {
  compopt -o filenames 2>/dev/null
  COMPREPLY=($(compgen -f -- "$cur"))
}
_lesplan_keys() {
  compopt -o nospace 2>/dev/null
  COMPREPLY=($(compgen -W "$1" -- "$cur"))
}
_lesplan_value() {
  local i value=$2
  for ((i = 1; i < COMP_CWORD; i++)); do
    if [[ ${COMP_WORDS[i]} == "$1" ]]; then
      value=${COMP_WORDS[i + 1]}
      [[ $value == "=" ]] && value=${COMP_WORDS[i + 2]}
    fi
  done
  printf '%s' "$value"
}
)";

/// The bash function _lesplan_params_KIND NAME: the "key=" words of module NAME of the kind.
std::string paramsFunction(const std::string& kind, const ModuleTable& table) {
  std::string f = "_lesplan_params_" + kind + "() {\n  case $1 in\n";
  for (const auto& [name, keys] : table.at(kind)) {
    if (!keys.empty()) f += "    '" + name + "') _lesplan_keys '" + joined(keys, "=") + "' ;;\n";
  }
  return f + "  esac\n}\n";
}

/// The names of `opt` as a bash case pattern ("-o|--out").
std::string casePattern(const CLI::Option& opt) {
  std::vector<std::string> names;
  for (const std::string& n : opt.get_snames()) names.push_back("-" + n);
  for (const std::string& n : opt.get_lnames()) names.push_back("--" + n);
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : "|") + n;
  return s;
}

/// The completion of the value of `opt`, an option of `cmd`: module names, parameter keys of
/// the module the line names, paths, or nothing (a value to type).
std::string valueAction(const CLI::App& cmd, const CLI::Option& opt, const ModuleTable& table) {
  for (const ModuleOption& m : kModuleOptions) {
    if (opt.check_name(m.option)) {
      const std::string sep = m.separator ? std::string(" '") + m.separator + "'" : "";
      return "_lesplan_words '" + joined(namesOf(table, m.kind)) + "'" + sep;
    }
    if (!m.paramOption.empty() && opt.check_name(m.paramOption)) {
      const CLI::Option* module = cmd.get_option_no_throw(m.option);
      const std::string fallback = module ? module->get_default_str() : "";
      return "_lesplan_params_" + m.kind + " \"$(_lesplan_value " + m.option + " '" + fallback +
             "')\"";
    }
  }
  for (const std::string& p : kPathOptions) {
    if (opt.check_name(p)) return "_lesplan_files";
  }
  return ":";
}

/// The completion of a word that is no option's value: options after '-', else the positional
/// argument's values (environment names for `env`, paths for the others) or the options.
std::string wordAction(const CLI::App& cmd, const ModuleTable& table) {
  std::vector<std::string> options;
  std::string positional;
  for (const CLI::Option* opt : cmd.get_options()) {
    for (const std::string& n : opt->get_lnames()) options.push_back("--" + n);
    if (!opt->nonpositional()) positional = opt->get_name(true, false);
  }
  const std::string words = "_lesplan_words '" + joined(options) + "'";
  std::string other = words;
  if (positional == "env") {
    other = "_lesplan_words '" + joined(namesOf(table, "environment")) + "'";
  } else if (positional == "shell") {
    other = "_lesplan_words 'bash'";
  } else if (!positional.empty()) {
    other = "_lesplan_files";
  }
  return "      if [[ $cur == -* ]]; then " + words + "; else " + other + "; fi\n";
}

/// The `case $command` branch of sub-command `cmd`.
std::string commandBranch(const CLI::App& cmd, const ModuleTable& table) {
  std::string b = "    " + cmd.get_name() + ")\n      case $prev in\n";
  for (const CLI::Option* opt : cmd.get_options()) {
    if (!opt->nonpositional() || opt->get_expected_max() == 0) continue;  // positional or flag
    b += "        " + casePattern(*opt) + ") " + valueAction(cmd, *opt, table) + "; return ;;\n";
  }
  return b + "      esac\n" + wordAction(cmd, table) + "      ;;\n";
}

/// The whole script: helpers, the parameter functions, and _lesplan registered for `lesplan`.
std::string bashCompletion(const CLI::App& app, const Registries& registries) {
  const ModuleTable table = moduleTable(registries);
  std::string s = "# bash completion of lesplan (generated by `lesplan completion bash`)\n";
  s += kHelpers;
  for (const auto& [kind, modules] : table) s += paramsFunction(kind, table);
  std::vector<std::string> commands;
  for (const CLI::App* sub : app.get_subcommands({})) commands.push_back(sub->get_name());
  s += "_lesplan() {\n  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD - 1]}\n"
       "  if [[ $cur == = ]]; then cur=\"\"\n"
       "  elif [[ $prev == = && COMP_CWORD -ge 2 ]]; then prev=${COMP_WORDS[COMP_CWORD - 2]}; fi\n"
       "  local command=\"\" i\n"
       "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
       "    if [[ ${COMP_WORDS[i]} != -* ]]; then command=${COMP_WORDS[i]}; break; fi\n"
       "  done\n  case $command in\n";
  s += "    \"\") _lesplan_words '" + joined(commands) + " --help --version' ;;\n";
  for (const CLI::App* sub : app.get_subcommands({})) s += commandBranch(*sub, table);
  return s + "  esac\n}\ncomplete -F _lesplan lesplan\n";
}

}  // namespace

void addCompletionCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("completion",
                                 "print a shell completion script (commands, options, module "
                                 "and environment names, parameter keys); in bash: "
                                 "source <(lesplan completion bash)");
  auto shell = std::make_shared<std::string>();
  auto plugins = std::make_shared<std::vector<std::string>>();
  cmd->add_option("shell", *shell, "the shell: bash")->required()->check(CLI::IsMember({"bash"}));
  cmd->add_option("--plugin", *plugins, "plugin shared library whose modules to complete too");
  cmd->callback([&app, shell, plugins] {
    loadPlugins(*plugins);
    std::cout << bashCompletion(app, registries());
  });
}

}  // namespace lesplan::cli
