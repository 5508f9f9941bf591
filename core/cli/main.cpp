// The `bamboo` command: a thin layer over the core library (docs/cli.md).
// Exit 0 on success; 2 on bad input with one line on stderr naming the file and the problem.
#include <cmath>
#include <csignal>
#include <iostream>
#include <set>
#include <sstream>

#include "bamboo/error.h"
#include "command.h"

namespace bamboo::cli {

Args::Args(std::vector<std::string> positional, std::map<std::string, std::string> options)
    : positional_(std::move(positional)), options_(std::move(options)) {}

bool Args::has(const std::string& name) const { return options_.count(name) > 0; }

std::string Args::text(const std::string& name) const {
  auto it = options_.find(name);
  if (it == options_.end()) throw InputError("--" + name + ": missing");
  return it->second;
}

std::string Args::text(const std::string& name, const std::string& fallback) const {
  return has(name) ? text(name) : fallback;
}

static double parse_number(const std::string& name, const std::string& value) {
  std::size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size() || !std::isfinite(x)) {
    throw InputError("--" + name + ": not a finite number: '" + value + "'");
  }
  return x;
}

double Args::number(const std::string& name, double fallback) const {
  return has(name) ? parse_number(name, text(name)) : fallback;
}

Eigen::Vector3d Args::vector3(const std::string& name, const Eigen::Vector3d& fallback) const {
  if (!has(name)) return fallback;
  std::vector<std::string> parts;
  std::stringstream stream(text(name));
  for (std::string part; std::getline(stream, part, ',');) parts.push_back(part);
  if (parts.size() != 3)
    throw InputError("--" + name + ": expected x,y,z, got '" + text(name) + "'");
  return {parse_number(name, parts[0]), parse_number(name, parts[1]), parse_number(name, parts[2])};
}

const std::string& Args::input(const std::string& what) const {
  if (positional_.size() != 1) throw InputError("expected one " + what + " argument");
  return positional_[0];
}

void Args::allow_only(const std::vector<std::string>& known) const {
  const std::set<std::string> allowed(known.begin(), known.end());
  for (const auto& [name, value] : options_) {
    if (name != "o" && name != "output" && !allowed.count(name)) {
      throw InputError("--" + name + ": unknown option");
    }
  }
}

std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> commands;
  return commands;
}

Registration::Registration(Command command) {
  const std::string name = command.name;
  registry().emplace(name, std::move(command));
}

}  // namespace bamboo::cli

namespace {

void print_help() {
  std::cout << "bamboo: design, simulate and fabricate free-form bamboo-copters.\n\n"
               "usage: bamboo COMMAND [ARGS] [-o OUT]\n\ncommands:\n";
  for (const auto& [name, command] : bamboo::cli::registry()) {
    std::cout << "  " << command.usage << "\n      " << command.summary << "\n";
  }
  std::cout << "\nDesigns are *.bamboo.json files (millimetres, degrees). Output is JSON.\n"
               "Exit status: 0 success, 2 bad input (one line on stderr).\n";
}

// --name value, --name=value, -o value; the command's declared flags take no value.
bamboo::cli::Args parse(int argc, char** argv, const std::vector<std::string>& flags) {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  const std::set<std::string> flag_set(flags.begin(), flags.end());
  for (int i = 2; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "-o" || (word.rfind("--", 0) == 0 && word.size() > 2)) {
      std::string name = word == "-o" ? "o" : word.substr(2);
      const auto eq = name.find('=');
      std::string value;
      if (eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
      } else if (!flag_set.count(name) && name != "help") {
        if (i + 1 >= argc) throw bamboo::InputError(word + ": missing value");
        value = argv[++i];
      }
      // a second value would silently win over the first (-o a -o b)
      if (!options.emplace(name, value).second) {
        throw bamboo::InputError((name == "o" ? "-o" : "--" + name) + ": given twice");
      }
    } else {
      positional.push_back(word);
    }
  }
  return {positional, options};
}

}  // namespace

int main(int argc, char** argv) {
  // past a file size limit a write fails with EFBIG (reported) instead of killing the process
  std::signal(SIGXFSZ, SIG_IGN);
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" ||
      std::string(argv[1]) == "help") {
    print_help();
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  auto& commands = bamboo::cli::registry();
  auto it = commands.find(name);
  if (it == commands.end()) {
    std::cerr << "bamboo: unknown command '" << name << "' (see bamboo --help)\n";
    return 2;
  }
  try {
    const bamboo::cli::Args args = parse(argc, argv, it->second.flags);
    if (args.has("help")) {
      std::cout << "usage: bamboo " << it->second.usage << "\n" << it->second.summary << "\n";
      return 0;
    }
    return it->second.run(args);
  } catch (const bamboo::InputError& e) {
    std::cerr << "bamboo " << name << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bamboo " << name << ": internal error: " << e.what() << "\n";
    return 1;
  }
}
