// TEMPORARY (branch agent): dispatches only `eval` until main.cpp's real subcommand table lands;
// merge by hand into that table (an "eval" -> cmd_eval entry) and drop this body.
#include "commands.h"

#include "util/error.h"

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    if (argc < 2 || std::string(argv[1]) != "eval") {
        std::puts("seeground: under construction (this build knows: eval)");
        return argc < 2 ? 0 : 2;
    }
    try {
        return sg::app::cmd_eval(sg::app::Argv(argv + 2, argv + argc));
    } catch (const sg::Error& e) {
        std::fprintf(stderr, "seeground eval: %s\n", e.what());
        return 1;
    }
}
