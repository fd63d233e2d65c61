#pragma once
// Every subcommand of the `seeground` executable: one function per command, one file per command
// (app/cmd_<name>.cpp). main.cpp lists them, catches sg::Error at the edge and sets the exit code.
#include <string>
#include <vector>

namespace sg::app {

using Argv = std::vector<std::string>; // the arguments after the subcommand name

int cmd_info(const Argv& args);
int cmd_render(const Argv& args);
int cmd_ground(const Argv& args);
int cmd_compare(const Argv& args);
int cmd_figure(const Argv& args);
int cmd_eval(const Argv& args);
int cmd_synth(const Argv& args);
int cmd_vlm_check(const Argv& args);
int cmd_gui(const Argv& args);
int cmd_demo(const Argv& args);
int cmd_sheet(const Argv& args);
int cmd_merge(const Argv& args);
int cmd_diff(const Argv& args);
int cmd_replay(const Argv& args);
int cmd_import_release(const Argv& args);

} // namespace sg::app
