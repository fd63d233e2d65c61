#include "util/terminal_text.h"

#include "util/utf8.h"

#include <cstdint>
#include <cstdio>

namespace sg {

namespace {
void append_hex(std::string& out, uint8_t b) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", b);
    out += buf;
}

std::string escape(std::string_view text, bool keep_newlines) {
    std::string out;
    out.reserve(text.size());
    for (size_t i = 0; i < text.size();) {
        const auto b = uint8_t(text[i]);
        if (b < 0x80) {
            switch (b) {
            case '\n':
                out += keep_newlines ? "\n" : "\\n";
                break;
            case '\r':
                out += "\\r";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                if (b < 0x20 || b == 0x7f)
                    append_hex(out, b);
                else
                    out += char(b);
            }
            ++i;
            continue;
        }
        // One whole UTF-8 sequence, or one invalid byte.
        size_t n = 1;
        while (n < 4 && i + n < text.size() && (uint8_t(text[i + n]) & 0xC0) == 0x80)
            ++n;
        for (; n > 1 && !is_valid_utf8(text.substr(i, n)); --n) {
        }
        const std::string_view seq = text.substr(i, n);
        if (!is_valid_utf8(seq)) {
            append_hex(out, b);
        } else if (seq.size() == 2 && b == 0xC2 && uint8_t(seq[1]) < 0xA0) {
            char buf[8]; // C1 controls (U+0080..U+009F): U+009B is a CSI, like ESC [
            std::snprintf(buf, sizeof buf, "\\u%04x", unsigned(uint8_t(seq[1])));
            out += buf;
        } else {
            out += seq;
        }
        i += n;
    }
    return out;
}
} // namespace

std::string printable(std::string_view text) {
    return escape(text, false);
}

std::string printable_lines(std::string_view text) {
    return escape(text, true);
}

} // namespace sg
