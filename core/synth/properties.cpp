#include "synth/properties.h"

#include "util/error.h"
#include "util/utf8.h"

#include <vector>

namespace sg::synth {

namespace {
bool is_blank(char c) {
    return c == ' ' || c == '\t' || c == '\f';
}

// A logical line: physical lines joined where one ends in an odd number of backslashes.
struct LogicalLine {
    std::string text;
    size_t line_number = 0;
};

std::vector<std::string> physical_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::string cur;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\r' || c == '\n') {
            if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
            lines.push_back(std::move(cur));
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) lines.push_back(std::move(cur));
    return lines;
}

std::vector<LogicalLine> logical_lines(const std::string& text) {
    std::vector<LogicalLine> out;
    bool continuing = false;
    const auto lines = physical_lines(text);
    for (size_t n = 0; n < lines.size(); ++n) {
        size_t lead = 0;
        while (lead < lines[n].size() && is_blank(lines[n][lead]))
            ++lead;
        const std::string line = lines[n].substr(lead);
        if (!continuing) {
            if (line.empty() || line[0] == '#' || line[0] == '!') continue;
            out.push_back({"", n + 1});
        }
        size_t slashes = 0;
        while (slashes < line.size() && line[line.size() - 1 - slashes] == '\\')
            ++slashes;
        continuing = slashes % 2 == 1;
        out.back().text += continuing ? line.substr(0, line.size() - 1) : line;
    }
    return out;
}

// Decode escapes of [from, to) of a logical line; Latin-1 bytes become UTF-8.
std::string unescape(const std::string& s, size_t from, size_t to, const std::string& ctx) {
    std::string out;
    for (size_t i = from; i < to; ++i) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (c != '\\') {
            append_utf8(out, c);
            continue;
        }
        if (++i >= to) break; // a lone trailing backslash is dropped, as Java does
        const char e = s[i];
        switch (e) {
        case 't':
            out += '\t';
            break;
        case 'n':
            out += '\n';
            break;
        case 'r':
            out += '\r';
            break;
        case 'f':
            out += '\f';
            break;
        case 'u': {
            if (i + 4 >= to) throw Error(ctx, "malformed \\uXXXX escape");
            uint32_t cp = 0;
            for (int k = 1; k <= 4; ++k) {
                const char h = s[i + size_t(k)];
                cp <<= 4;
                if (h >= '0' && h <= '9')
                    cp |= uint32_t(h - '0');
                else if (h >= 'a' && h <= 'f')
                    cp |= uint32_t(h - 'a' + 10);
                else if (h >= 'A' && h <= 'F')
                    cp |= uint32_t(h - 'A' + 10);
                else
                    throw Error(ctx, "malformed \\uXXXX escape");
            }
            i += 4;
            // A UTF-16 surrogate pair written as two escapes.
            if (cp >= 0xD800 && cp < 0xDC00 && i + 6 < to && s[i + 1] == '\\' && s[i + 2] == 'u') {
                uint32_t low = 0;
                bool hex = true;
                for (size_t k = i + 3; k < i + 7; ++k) {
                    const char h = s[k];
                    low <<= 4;
                    if (h >= '0' && h <= '9')
                        low |= uint32_t(h - '0');
                    else if (h >= 'a' && h <= 'f')
                        low |= uint32_t(h - 'a' + 10);
                    else if (h >= 'A' && h <= 'F')
                        low |= uint32_t(h - 'A' + 10);
                    else
                        hex = false;
                }
                if (hex && low >= 0xDC00 && low < 0xE000) {
                    cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
                    i += 6;
                }
            }
            append_utf8(out, cp);
            break;
        }
        default:
            append_utf8(out, static_cast<unsigned char>(e));
            break;
        }
    }
    return out;
}
} // namespace

Properties parse_properties(const std::string& text, const std::string& name) {
    Properties props;
    for (const auto& ll : logical_lines(text)) {
        const std::string& s = ll.text;
        const std::string ctx = name + ":" + std::to_string(ll.line_number);
        // The key ends at the first unescaped '=', ':' or blank.
        size_t k = 0;
        while (k < s.size() && s[k] != '=' && s[k] != ':' && !is_blank(s[k]))
            k += s[k] == '\\' ? 2 : 1;
        if (k > s.size()) k = s.size();
        size_t v = k;
        while (v < s.size() && is_blank(s[v]))
            ++v;
        if (v < s.size() && (s[v] == '=' || s[v] == ':')) ++v;
        while (v < s.size() && is_blank(s[v]))
            ++v;
        props[unescape(s, 0, k, ctx)] = unescape(s, v, s.size(), ctx);
    }
    return props;
}

} // namespace sg::synth
