#include "vlm/answer_parse.h"

#include "util/json_file.h"

#include <algorithm>
#include <cctype>
#include <regex>
#include <sstream>

namespace sg {

namespace {

bool is_space(char c) {
    return std::isspace(static_cast<unsigned char>(c)) != 0;
}
bool is_structural(char c) {
    return std::string_view("{}[],:\"'").find(c) != std::string_view::npos;
}

std::string trim(std::string_view s, std::string_view junk = " \t\r\n") {
    const auto b = s.find_first_not_of(junk);
    if (b == std::string_view::npos) return {};
    return std::string(s.substr(b, s.find_last_not_of(junk) - b + 1));
}

std::string lower(std::string s) {
    for (char& c : s)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

size_t next_non_space(std::string_view s, size_t i) {
    while (i < s.size() && is_space(s[i]))
        ++i;
    return i;
}

// A quote ends a single-quoted string only when structure follows; otherwise it is an apostrophe
// ('the kid's bed').
bool closes_single_quote(std::string_view s, size_t i) {
    const size_t j = next_non_space(s, i + 1);
    return j == s.size() || std::string_view(",:}]").find(s[j]) != std::string_view::npos;
}

std::string bare_word_json(const std::string& word) {
    if (word == "None" || word == "null") return "null";
    if (word == "True" || word == "true") return "true";
    if (word == "False" || word == "false") return "false";
    const auto as_number = try_parse_json(word);
    if (!as_number.is_discarded() && as_number.is_number()) return word;
    // Replace, not throw: model output is not always valid UTF-8 (a token cut mid-character), and the
    // default dump() throws on it (found by fuzzing).
    return nlohmann::json(word).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string repair_json(std::string_view s) {
    std::string out;
    size_t i = 0;
    while (i < s.size()) {
        const char c = s[i];
        if (c == '"') {
            out += c;
            for (++i; i < s.size(); ++i) {
                out += s[i];
                if (s[i] == '\\' && i + 1 < s.size())
                    out += s[++i];
                else if (s[i] == '"')
                    break;
            }
            ++i;
        } else if (c == '\'') {
            out += '"';
            for (++i; i < s.size(); ++i) {
                if (s[i] == '\\' && i + 1 < s.size()) {
                    if (s[i + 1] == '\'')
                        out += '\'';
                    else
                        out += s.substr(i, 2);
                    ++i;
                } else if (s[i] == '\'' && closes_single_quote(s, i)) {
                    break;
                } else if (s[i] == '"') {
                    out += "\\\"";
                } else {
                    out += s[i];
                }
            }
            out += '"';
            ++i;
        } else if (c == ',') {
            const size_t j = next_non_space(s, i + 1);
            if (j == s.size() || (s[j] != '}' && s[j] != ']')) out += c; // a trailing comma is dropped
            ++i;
        } else if (is_space(c) || is_structural(c)) {
            out += c;
            ++i;
        } else {
            size_t j = i;
            while (j < s.size() && !is_structural(s[j]) && s[j] != '\n')
                ++j;
            out += bare_word_json(trim(s.substr(i, j - i)));
            i = j;
        }
    }
    return out;
}

// Contents of ``` fences, the language tag line skipped.
std::vector<std::string> fenced_blocks(const std::string& text) {
    std::vector<std::string> blocks;
    for (size_t open = text.find("```"); open != std::string::npos;) {
        size_t body = text.find('\n', open + 3);
        if (body == std::string::npos) break;
        const size_t close = text.find("```", body);
        if (close == std::string::npos) {
            blocks.push_back(text.substr(body + 1)); // unterminated: the answer was cut off
            break;
        }
        blocks.push_back(text.substr(body + 1, close - body - 1));
        open = text.find("```", close + 3);
    }
    return blocks;
}

// Outermost balanced {...} spans, in order; quotes are tracked so braces inside strings do not count.
std::vector<std::string> brace_spans(const std::string& text) {
    std::vector<std::string> spans;
    for (size_t start = text.find('{'); start != std::string::npos;) {
        int depth = 0;
        char quote = 0;
        size_t end = std::string::npos;
        for (size_t i = start; i < text.size() && end == std::string::npos; ++i) {
            const char c = text[i];
            if (quote) {
                if (c == '\\')
                    ++i;
                else if (c == quote)
                    quote = 0;
            } else if (c == '"' ||
                       (c == '\'' && i > 0 && !std::isalpha(static_cast<unsigned char>(text[i - 1])))) {
                quote = c;
            } else if (c == '{') {
                ++depth;
            } else if (c == '}' && --depth == 0) {
                end = i;
            }
        }
        if (end == std::string::npos) {
            spans.push_back(text.substr(start)); // maybe truncated; repair may still fail, that is fine
            break;
        }
        spans.push_back(text.substr(start, end - start + 1));
        start = text.find('{', end + 1);
    }
    return spans;
}

const nlohmann::json* find_key(const nlohmann::json& obj, std::initializer_list<const char*> names) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        const std::string key = lower(it.key());
        for (const char* n : names)
            if (key == n) return &*it;
    }
    return nullptr;
}

bool is_empty_phrase(const std::string& s) {
    const std::string l = lower(s);
    return l.empty() || l == "none" || l == "n/a" || l == "null" || l == "-";
}

std::vector<std::string> phrases(const nlohmann::json& value) {
    std::vector<std::string> out;
    auto add = [&](const std::string& s) {
        const std::string t = trim(s);
        if (!is_empty_phrase(t)) out.push_back(t);
    };
    if (value.is_string()) {
        const std::string s = value.get<std::string>();
        size_t from = 0;
        for (size_t comma = s.find(','); comma != std::string::npos; comma = s.find(',', from)) {
            add(s.substr(from, comma - from));
            from = comma + 1;
        }
        add(s.substr(from));
    } else if (value.is_array()) {
        for (const auto& v : value)
            if (v.is_string()) add(v.get<std::string>());
    }
    return out;
}

std::optional<TargetAnchor> read_target_anchor(const nlohmann::json& obj) {
    if (!obj.is_object()) return std::nullopt;
    const auto* target = find_key(obj, {"target", "target_object", "target object"});
    if (!target) return std::nullopt;
    TargetAnchor r;
    if (target->is_string())
        r.target = trim(target->get<std::string>());
    else if (target->is_array() && !target->empty() && (*target)[0].is_string())
        r.target = trim((*target)[0].get<std::string>());
    if (is_empty_phrase(r.target)) return std::nullopt;
    if (const auto* anchor = find_key(obj, {"anchor", "anchors", "anchor_objects", "anchor objects"}))
        r.anchors = phrases(*anchor);
    r.raw = obj;
    return r;
}

} // namespace

std::optional<nlohmann::json> parse_lenient_json(std::string_view text) {
    auto j = try_parse_json(text);
    if (!j.is_discarded()) return j;
    j = try_parse_json(repair_json(text));
    if (!j.is_discarded()) return j;
    return std::nullopt;
}

TargetAnchor parse_target_anchor(const std::string& text) {
    std::vector<std::string> candidates;
    for (const auto& block : fenced_blocks(text))
        for (auto& span : brace_spans(block))
            candidates.push_back(std::move(span));
    for (auto& span : brace_spans(text))
        candidates.push_back(std::move(span));
    for (const auto& c : candidates)
        if (auto j = parse_lenient_json(c))
            if (auto r = read_target_anchor(*j)) return *r;
    // Last resort: "Target: chair" / "**Anchor**: table, door" lines.
    nlohmann::json obj = nlohmann::json::object();
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        const std::string head = trim(line, " \t\r*_#>-");
        const std::string low = lower(head);
        std::string key;
        for (const char* k : {"anchors", "anchor", "target"})
            if (low.rfind(k, 0) == 0) {
                key = k;
                break;
            }
        if (key.empty()) continue;
        const size_t sep = head.find_first_not_of(" \t*_", key.size());
        if (sep == std::string::npos || (head[sep] != ':' && head[sep] != '=')) continue;
        if (key == "anchors") key = "anchor";
        if (!obj.contains(key)) obj[key] = trim(std::string_view(head).substr(sep + 1), " \t\r*_\"'`.");
    }
    if (auto r = read_target_anchor(obj)) return *r;
    return {};
}

std::string answer_without_thinking(const std::string& text) {
    // Tags matched case-insensitively: "<Think>" has been seen from fine-tunes.
    const std::string low = lower(text);
    if (const size_t close = low.rfind("</think>"); close != std::string::npos)
        return text.substr(close + std::string_view("</think>").size());
    if (const size_t open = low.find("<think>"); open != std::string::npos) return text.substr(0, open);
    return text;
}

PredictedId parse_predicted_id(const std::string& text) {
    // Repetitions are bounded: libstdc++ std::regex recurses once per repeated character, and an
    // answer may be megabytes of whitespace.
    static const std::regex predicted_re(
        R"(predicted[\s_-]{0,3}(?:object[\s_-]{0,3})?id[\s*_"'`]{0,8}(?:[:=]|is\b)?[\s*_"'`#\[(]{0,8}(\d{1,12})(\d|\.\d|e[+-]?\d)?)",
        std::regex::icase);
    static const std::regex plain_re(
        R"(\bid[\s*_"'`]{0,8}(?:[:=#]|is\b)?[\s*_"'`#\[(]{0,8}(\d{1,12})(\d|\.\d|e[+-]?\d)?)",
        std::regex::icase);
    static const std::regex reason_re(R"(reason(?:ing)?[\s*_]{0,8}[:=-])", std::regex::icase);

    PredictedId r;
    std::smatch found;
    // The last "Predicted ID" is the final answer when a model corrects itself; without one, the
    // first bare "ID n" is usually the answer and later ones are supporting objects.
    for (auto it = std::sregex_iterator(text.begin(), text.end(), predicted_re); it != std::sregex_iterator();
         ++it)
        found = *it;
    if (found.empty()) std::regex_search(text, found, plain_re);
    // Group 2 is the rest of a longer number ("1e99", "12.5", 13 digits): no id, rather than its first
    // digits read as one.
    if (!found.empty() && !found[2].matched) {
        try {
            r.id = std::stoi(found[1].str());
        } catch (const std::exception&) { // out of int range: no usable id
        }
    }
    std::smatch reason;
    if (std::regex_search(text, reason, reason_re)) {
        r.reason = trim(reason.suffix().str(), " \t\r\n*_");
    } else if (!found.empty()) {
        // The answer minus the line that carried the id.
        const size_t at = size_t(found.position(0));
        const size_t line_start = text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1;
        const size_t line_end = text.find('\n', at + size_t(found.length(0)));
        const std::string after = line_end == std::string::npos ? "" : text.substr(line_end + 1);
        r.reason = trim(text.substr(0, line_start) + after, " \t\r\n*_");
    } else {
        r.reason = trim(text);
    }
    return r;
}

} // namespace sg
