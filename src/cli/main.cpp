// srp — the command-line tool over libsrp. Thin: parses flags, calls the library, writes files.
// Exit status: 0 success, 1 error, 2 usage error (cli/help.hpp lists every command and option).
#include "cli/commands.hpp"
#include "cli/help.hpp"
#include "core/error.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <string>

#ifndef SRP_PROJECT_VERSION
#define SRP_PROJECT_VERSION "unknown"
#endif

namespace {

bool is_help(const char* a) { return !std::strcmp(a, "--help") || !std::strcmp(a, "-h") || !std::strcmp(a, "help"); }

int cmd_version(int argc, char** argv) {
  srp::cli::parse_args(argc, argv, "version");
  std::printf("srp %s\n", SRP_PROJECT_VERSION);
  return 0;
}

int run(const std::string& cmd, int argc, char** argv) {
  using Command = int (*)(int, char**);
  static const std::map<std::string, Command> commands = {
      {"demo", srp::cli::cmd_demo},         {"tableware", srp::cli::cmd_tableware},
      {"catalog", srp::cli::cmd_catalog},   {"render", srp::cli::cmd_render},
      {"gen", srp::cli::cmd_gen},           {"eval", srp::cli::cmd_eval},
      {"graph", srp::cli::cmd_graph},       {"plan", srp::cli::cmd_plan},
      {"tray-demo", srp::cli::cmd_tray_demo}, {"estimate", srp::cli::cmd_estimate},
      {"bench", srp::cli::cmd_bench},       {"symmetries", srp::cli::cmd_symmetries},
      {"run", srp::cli::cmd_run},           {"version", cmd_version}};
  return commands.at(cmd)(argc, argv);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(srp::cli::format_usage().c_str(), stderr);
    return 2;
  }
  if (is_help(argv[1])) {
    std::fputs(srp::cli::format_usage().c_str(), stdout);
    return 0;
  }
  if (!std::strcmp(argv[1], "--version") || !std::strcmp(argv[1], "-V")) return cmd_version(2, argv);
  const std::string cmd = argv[1];
  const srp::cli::CommandDoc* doc = srp::cli::find_command_doc(cmd);
  if (!doc) {
    std::fprintf(stderr, "srp: unknown command '%s'\n\n%s", cmd.c_str(), srp::cli::format_usage().c_str());
    return 2;
  }
  // `srp COMMAND --help` (or -h) anywhere after the command: that command's help, not a parse error.
  for (int i = 2; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::fputs(srp::cli::format_command_help(*doc).c_str(), stdout);
      return 0;
    }
  try {
    return run(cmd, argc, argv);
  } catch (const srp::cli::UsageError& e) {
    std::fprintf(stderr, "srp %s: usage error: %s\n(srp %s --help lists the options)\n", cmd.c_str(), e.what(),
                 cmd.c_str());
    return 2;
  } catch (const srp::Error& e) {
    std::fprintf(stderr, "srp %s: error: %s\n", cmd.c_str(), e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "srp %s: internal error: %s\n", cmd.c_str(), e.what());
    return 1;
  }
}
