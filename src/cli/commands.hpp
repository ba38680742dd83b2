// The srp tool's subcommands. Each returns the process exit code; errors are srp::Error.
#pragma once

namespace srp::cli {

int cmd_tableware(int argc, char** argv);
int cmd_catalog(int argc, char** argv);
int cmd_render(int argc, char** argv);
int cmd_demo(int argc, char** argv);
int cmd_gen(int argc, char** argv);
int cmd_gen_tasks(int argc, char** argv);  // srp gen tasks
int cmd_run(int argc, char** argv);
int cmd_eval(int argc, char** argv);
int cmd_graph(int argc, char** argv);
int cmd_plan(int argc, char** argv);
int cmd_tray_demo(int argc, char** argv);
int cmd_estimate(int argc, char** argv);
int cmd_bench(int argc, char** argv);
int cmd_symmetries(int argc, char** argv);

}  // namespace srp::cli
