// The srp tool's help: one CommandDoc per command (every option with its value, default and unit),
// `srp --help` (the command list) and `srp COMMAND --help` (that command's page). Each command parses
// its arguments with parse_args, which accepts exactly the options its CommandDoc lists, so the help
// names every option there is.
#pragma once

#include "cli/args.hpp"

#include <string>
#include <utility>
#include <vector>

namespace srp::cli {

struct OptionDoc {
  std::string name;      // without the leading "--"
  std::string value;     // the value's placeholder (PATH, N, ...); empty for a flag
  std::string fallback;  // the default, with its unit ("625", "0 s: no limit", "off", "required")
  std::string text;      // what it does
};

struct CommandDoc {
  std::string name;
  std::string synopsis;  // after "srp NAME "
  std::string summary;   // one line for `srp --help`
  std::vector<std::pair<std::string, std::string>> arguments;  // positional: name, meaning
  std::vector<OptionDoc> options;
  std::string notes;     // printed after the options (may be empty)
};

// Every command, in `srp --help` order.
const std::vector<CommandDoc>& command_docs();
// nullptr for an unknown command.
const CommandDoc* find_command_doc(const std::string& name);
// `srp COMMAND --help`.
std::string format_command_help(const CommandDoc& doc);
// `srp --help`: the commands, the global options, the exit status.
std::string format_usage();
// argv[2...] of `srp COMMAND`: its CommandDoc's options only (UsageError otherwise); flags take no value.
Args parse_args(int argc, char** argv, const std::string& command);

// A default for the help: %g of v.
std::string num(double v);

// The options of `srp estimate` and `srp bench` (estimate_args.cpp, detector_args.cpp); `mode_default`
// says how --mode defaults.
std::vector<OptionDoc> estimate_option_docs(const std::string& mode_default);
std::vector<OptionDoc> detector_option_docs();

}  // namespace srp::cli
