// The `bamboo` command's subcommands register themselves here; main.cpp dispatches.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace bamboo::cli {

/// Parsed command line: positionals, `--name value` options and declared bare `--flag`s.
class Args {
 public:
  Args(std::vector<std::string> positional, std::map<std::string, std::string> options);
  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const;
  /// The option's text; throws InputError "--name: missing" when absent and no default.
  std::string text(const std::string& name) const;
  std::string text(const std::string& name, const std::string& fallback) const;
  /// A finite number; throws InputError "--name: not a number: 'abc'".
  double number(const std::string& name, double fallback) const;
  /// "x,y,z" as three finite numbers.
  Eigen::Vector3d vector3(const std::string& name, const Eigen::Vector3d& fallback) const;
  /// The one positional input path; throws InputError naming what is expected.
  const std::string& input(const std::string& what) const;
  /// Throws InputError for any option not in `known` (catches typos like --durration).
  void allow_only(const std::vector<std::string>& known) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> options_;  // flags map to ""
};

/// Writes `text` to the file given by -o/--output (whole or not at all: output_file.h), or
/// to stdout; a failed write throws InputError.
void emit(const Args& args, const std::string& text);

struct Command {
  std::string name;
  std::string usage;               // one line: "massprops DESIGN"
  std::string summary;             // one sentence for --help
  std::vector<std::string> flags;  // options that take no value, e.g. "no-aero"
  std::function<int(const Args&)> run;
};

std::map<std::string, Command>& registry();

/// Defining `static const Registration r{{...}};` in a subcommand's file registers it.
struct Registration {
  explicit Registration(Command command);
};

}  // namespace bamboo::cli
