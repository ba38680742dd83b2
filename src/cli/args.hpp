// A small flag parser for the srp tool: positionals plus --name value / --name=value / --flag.
#pragma once

#include "core/error.hpp"

#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace srp::cli {

// A command line the tool cannot run: an unknown option, a missing or malformed value, a wrong
// number of arguments. The tool exits with status 2 for it (1 for every other error).
class UsageError : public Error {
 public:
  explicit UsageError(const std::string& message) : Error(SRP_E_INVALID_ARG, message) {}
};
[[noreturn]] inline void usage_fail(const std::string& message) { throw UsageError(message); }

class Args {
 public:
  // `flags` are options that take no value; every other --name takes one. A non-empty `known` makes
  // any other --name a usage error as soon as it is met (before it could take the next argument).
  Args(int argc, char** argv, int first, const std::set<std::string>& flags = {},
       const std::set<std::string>& known = {}) {
    for (int i = first; i < argc; ++i) {
      std::string a = argv[i];
      if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
        std::string name = a.substr(2), value;
        const size_t eq = name.find('=');
        if (eq != std::string::npos) {
          value = name.substr(eq + 1);
          name = name.substr(0, eq);
        }
        if (!known.empty() && !known.count(name)) usage_fail("unknown option --" + name);
        if (eq == std::string::npos && flags.count(name)) {
          value = "1";
        } else if (eq == std::string::npos) {
          if (i + 1 >= argc) usage_fail("--" + name + " needs a value");
          value = argv[++i];
        }
        options_[name] = value;
      } else {
        positional_.push_back(a);
      }
    }
  }
  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const { return options_.count(name) != 0; }
  std::string get(const std::string& name, const std::string& fallback = "") const {
    auto it = options_.find(name);
    return it == options_.end() ? fallback : it->second;
  }
  int get_int(const std::string& name, int fallback) const {
    if (!has(name)) return fallback;
    try {
      size_t used = 0;
      const int v = std::stoi(get(name), &used);
      if (used == get(name).size()) return v;
    } catch (...) {
    }
    usage_fail("--" + name + " expects an integer, got '" + get(name) + "'");
  }
  double get_double(const std::string& name, double fallback) const {
    if (!has(name)) return fallback;
    const std::string v = get(name);
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0') usage_fail("--" + name + " expects a number, got '" + v + "'");
    return d;
  }
  // Fails on any option not in `known`, so a typo is an error rather than silently ignored.
  void allow_only(const std::set<std::string>& known) const {
    for (const auto& kv : options_)
      if (!known.count(kv.first)) usage_fail("unknown option --" + kv.first);
  }

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> options_;
};

}  // namespace srp::cli
