#include "vlm/python_source.h"

#include "util/error.h"
#include "util/utf8.h"

#include <cctype>
#include <fstream>
#include <sstream>

namespace sg {

namespace {

bool is_prefix_letter(char c) {
    const char l = char(std::tolower(static_cast<unsigned char>(c)));
    return l == 'f' || l == 'r' || l == 'b' || l == 'u';
}

// Python's escapes; an unknown one keeps its backslash, as Python does.
std::string decode_escapes(const std::string& s) {
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '\\' || i + 1 >= s.size()) {
            out += s[i];
            continue;
        }
        const char e = s[++i];
        auto hex = [&](size_t digits) {
            const std::string h = s.substr(i + 1, digits);
            if (h.size() != digits || h.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
                return false;
            append_utf8(out, std::stoul(h, nullptr, 16));
            i += digits;
            return true;
        };
        switch (e) {
        case '\n':
            break; // a backslash at the end of a line continues the literal
        case '\\':
            out += '\\';
            break;
        case '\'':
            out += '\'';
            break;
        case '"':
            out += '"';
            break;
        case 'n':
            out += '\n';
            break;
        case 't':
            out += '\t';
            break;
        case 'r':
            out += '\r';
            break;
        case 'a':
            out += '\a';
            break;
        case 'b':
            out += '\b';
            break;
        case 'f':
            out += '\f';
            break;
        case 'v':
            out += '\v';
            break;
        case 'x':
            if (!hex(2)) out += "\\x";
            break;
        case 'u':
            if (!hex(4)) out += "\\u";
            break;
        case 'U':
            if (!hex(8)) out += "\\U";
            break;
        default:
            out += '\\';
            out += e;
        }
    }
    return out;
}

// Skips a comment or string so that markers and brackets inside them are not taken for code.
size_t skip_comment(const std::string& t, size_t i) {
    while (i < t.size() && t[i] != '\n')
        ++i;
    return i;
}

} // namespace

PyString read_py_string(const std::string& text, size_t pos, const std::string& origin) {
    PyString s;
    size_t i = pos;
    while (i < text.size() && i - pos < 2 && is_prefix_letter(text[i]))
        ++i;
    if (i >= text.size() || (text[i] != '"' && text[i] != '\'')) return {};
    for (size_t k = pos; k < i; ++k)
        s.prefix += char(std::tolower(static_cast<unsigned char>(text[k])));
    const char q = text[i];
    const bool triple = text.compare(i, 3, std::string(3, q)) == 0;
    const std::string close = triple ? std::string(3, q) : std::string(1, q);
    size_t j = i + close.size();
    std::string raw;
    for (;; ++j) {
        if (j >= text.size() || (!triple && text[j] == '\n'))
            throw Error(origin, "a string literal is not closed (at offset " + std::to_string(pos) + ")");
        if (text[j] == '\\' && j + 1 < text.size()) {
            raw += text[j];
            raw += text[++j];
            continue;
        }
        if (text.compare(j, close.size(), close) == 0) break;
        raw += text[j];
    }
    s.value = s.prefix.find('r') != std::string::npos ? raw : decode_escapes(raw);
    s.end = j + close.size();
    return s;
}

std::vector<FStringPiece> split_fstring(const std::string& v, const std::string& origin) {
    std::vector<FStringPiece> out;
    std::string literal;
    auto flush = [&] {
        if (!literal.empty()) out.push_back({false, literal, ""});
        literal.clear();
    };
    for (size_t i = 0; i < v.size(); ++i) {
        if (v[i] == '}') {
            if (i + 1 < v.size() && v[i + 1] == '}') {
                literal += '}';
                ++i;
                continue;
            }
            throw Error(origin, "an f-string has a single '}'");
        }
        if (v[i] != '{') {
            literal += v[i];
            continue;
        }
        if (i + 1 < v.size() && v[i + 1] == '{') {
            literal += '{';
            ++i;
            continue;
        }
        // The field runs to its matching brace; brackets and quotes inside (bbox['x'][3]) are skipped.
        size_t j = i + 1;
        int depth = 0;
        char quote = 0;
        size_t colon = std::string::npos;
        for (; j < v.size(); ++j) {
            const char c = v[j];
            if (quote) {
                if (c == quote) quote = 0;
            } else if (c == '\'' || c == '"') {
                quote = c;
            } else if (c == '[' || c == '(') {
                ++depth;
            } else if (c == ']' || c == ')') {
                --depth;
            } else if (c == ':' && depth == 0 && colon == std::string::npos) {
                colon = j;
            } else if (c == '}' && depth == 0) {
                break;
            }
        }
        if (j >= v.size()) throw Error(origin, "an f-string field is not closed");
        flush();
        std::string expr = v.substr(i + 1, (colon == std::string::npos ? j : colon) - i - 1);
        const std::string spec = colon == std::string::npos ? "" : v.substr(colon + 1, j - colon - 1);
        const auto b = expr.find_first_not_of(" \t");
        const auto e = expr.find_last_not_of(" \t");
        expr = b == std::string::npos ? "" : expr.substr(b, e - b + 1);
        out.push_back({true, expr, spec});
        i = j;
    }
    flush();
    return out;
}

std::string read_release_file(const std::filesystem::path& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f)
        throw Error(path.string(), std::filesystem::exists(path)
                                       ? "cannot open the file"
                                       : "no such file (is --release-dir a clone of "
                                         "SeeGround's release?)");
    std::stringstream text;
    text << f.rdbuf();
    return text.str();
}

PythonSource PythonSource::load(const std::filesystem::path& path) {
    return from_text(read_release_file(path), path.string());
}

PythonSource PythonSource::from_text(std::string text, std::string origin) {
    PythonSource s;
    s.text_ = std::move(text);
    s.origin_ = std::move(origin);
    return s;
}

std::string PythonSource::constant(const std::string& name) const {
    for (size_t line = 0; line < text_.size();) {
        const size_t next = text_.find('\n', line);
        const size_t end = next == std::string::npos ? text_.size() : next;
        if (text_.compare(line, name.size(), name) == 0) {
            size_t i = line + name.size();
            while (i < end && text_[i] == ' ')
                ++i;
            if (i < end && text_[i] == '=' && (i + 1 >= end || text_[i + 1] != '=')) {
                ++i;
                std::string value;
                bool any = false;
                for (;;) {
                    while (i < text_.size() && (text_[i] == ' ' || text_[i] == '\t'))
                        ++i;
                    const PyString s = read_py_string(text_, i, origin_);
                    if (s.end == 0) break;
                    if (s.prefix.find('f') != std::string::npos)
                        throw Error(origin_, "constant " + name + " is an f-string, expected a plain string");
                    value += s.value;
                    any = true;
                    i = s.end;
                }
                if (!any) throw Error(origin_, "constant " + name + " is not a string literal");
                return value;
            }
        }
        line = end + 1;
    }
    throw Error(origin_, "no top-level string constant " + name + " (is it the release's script?)");
}

std::pair<size_t, size_t> PythonSource::function_body(const std::string& function) const {
    const std::string head = "def " + function + "(";
    size_t at = 0;
    if (text_.compare(0, head.size(), head) != 0) {
        at = text_.find("\n" + head);
        if (at == std::string::npos)
            throw Error(origin_, "no function " + function + " (is it the release's script?)");
        ++at;
    }
    // The body ends where a line starts at column 0 with code again (the next def, class or statement).
    size_t end = at + head.size();
    for (;;) {
        end = text_.find('\n', end);
        if (end == std::string::npos) {
            end = text_.size();
            break;
        }
        const size_t n = end + 1;
        if (n < text_.size() && text_[n] != ' ' && text_[n] != '\t' && text_[n] != '\n' && text_[n] != '\r' &&
            text_[n] != '#' && text_[n] != ')')
            break;
        ++end;
    }
    return {at, end};
}

size_t PythonSource::find_in_body(const std::string& function, const std::string& marker) const {
    const auto [begin, end] = function_body(function);
    const size_t at = text_.find(marker, begin);
    if (at == std::string::npos || at >= end)
        throw Error(origin_,
                    "function " + function + " has no '" + marker + "' (is it the release's script?)");
    return at + marker.size();
}

PyString PythonSource::fstring_after(const std::string& function, const std::string& marker) const {
    const size_t end = function_body(function).second;
    for (size_t i = find_in_body(function, marker); i < end; ++i) {
        if (text_[i] == '#') {
            i = skip_comment(text_, i);
            continue;
        }
        if ((text_[i] == '"' || text_[i] == '\'' || is_prefix_letter(text_[i])) &&
            (i == 0 || !(std::isalnum(static_cast<unsigned char>(text_[i - 1])) || text_[i - 1] == '_'))) {
            const PyString s = read_py_string(text_, i, origin_);
            if (s.end == 0) continue;
            if (s.prefix.find('f') != std::string::npos) return s;
            i = s.end - 1;
        }
    }
    throw Error(origin_, "function " + function + " has no f-string after '" + marker + "'");
}

std::vector<std::string> PythonSource::string_list_after(const std::string& function,
                                                         const std::string& marker) const {
    const size_t end = function_body(function).second;
    size_t i = text_.find('[', find_in_body(function, marker));
    if (i == std::string::npos || i >= end)
        throw Error(origin_, "function " + function + " has no list after '" + marker + "'");
    std::vector<std::string> out;
    for (++i; i < end && text_[i] != ']';) {
        if (text_[i] == ' ' || text_[i] == ',' || text_[i] == '\n' || text_[i] == '\t' || text_[i] == '\r') {
            ++i;
            continue;
        }
        const PyString s = read_py_string(text_, i, origin_);
        if (s.end == 0)
            throw Error(origin_, "the list after '" + marker + "' in " + function +
                                     " holds something other than strings");
        out.push_back(s.value);
        i = s.end;
    }
    return out;
}

} // namespace sg
