#pragma once
// Just enough of Python's syntax to take string constants out of a script without running it: the
// release profile reads its prompt texts from the user's own clone of SeeGround's release, whose
// scripts import torch and open3d at the top. Top-level `NAME = "..."` assignments, a function's body,
// and string literals (plain, raw and f-strings, with Python's escapes) are understood; nothing else.
#include <filesystem>
#include <string>
#include <vector>

namespace sg {

struct PyString {
    std::string prefix; // lower-case prefix letters: "", "f", "r", "rf", ...
    std::string value;  // escapes decoded (none in raw strings); f-string fields left as written
    size_t end = 0;     // offset just past the closing quote
};

// One piece of an f-string: literal text ({{ and }} undoubled) or a {expression[!conv][:spec]} field.
struct FStringPiece {
    bool field = false;
    std::string text; // the literal text, or the field's expression (trimmed)
    std::string spec; // a field's format spec after ':' (empty when none)
};

// A file of the user's clone of the release, whole; a missing one is an error that names it and asks
// whether --release-dir is a clone.
std::string read_release_file(const std::filesystem::path& path);

class PythonSource {
  public:
    // Throws sg::Error naming the file when it is missing or unreadable.
    static PythonSource load(const std::filesystem::path& path);
    static PythonSource from_text(std::string text, std::string origin);

    [[nodiscard]] const std::string& origin() const { return origin_; }
    // The value of a top-level `name = "..."` (adjacent literals joined); sg::Error naming the file and
    // the constant when there is none or its value is not a string literal.
    [[nodiscard]] std::string constant(const std::string& name) const;
    // The first string literal whose prefix contains f after the first occurrence of `marker` in the
    // body of the top-level function `function`; sg::Error naming the file, function and marker.
    [[nodiscard]] PyString fstring_after(const std::string& function, const std::string& marker) const;
    // The string literals of the first [...] list after `marker` in the function's body.
    [[nodiscard]] std::vector<std::string> string_list_after(const std::string& function,
                                                             const std::string& marker) const;

  private:
    [[nodiscard]] std::pair<size_t, size_t> function_body(const std::string& function) const;
    [[nodiscard]] size_t find_in_body(const std::string& function, const std::string& marker) const;

    std::string text_;
    std::string origin_;
};

// The string literal starting at pos (prefix letters included), or an empty prefix and end 0 when
// there is none. Throws sg::Error (naming origin) for a literal that is never closed.
PyString read_py_string(const std::string& text, size_t pos, const std::string& origin);

// Splits an f-string's value into literal text and fields; sg::Error naming origin for an unbalanced brace.
std::vector<FStringPiece> split_fstring(const std::string& value, const std::string& origin);

} // namespace sg
