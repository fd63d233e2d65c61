#pragma once
// Text from data files and servers printed to a terminal: a label holding "\x1b]0;..." or "\r" must not
// retitle the window, move the cursor or overwrite the line before it, and a NUL must not cut the
// output short. Control characters are shown as C-style escapes (\n, \t, \x1b), invalid UTF-8 bytes as
// \xNN; printable UTF-8 passes unchanged.
#include <string>
#include <string_view>

namespace sg {

[[nodiscard]] std::string printable(std::string_view text);
// The same, but keeps '\n' as a line break: for multi-line messages the program composed itself, whose
// pieces from outside were already passed through printable().
[[nodiscard]] std::string printable_lines(std::string_view text);

} // namespace sg
