#include "vlm/release_answer.h"

#include <cctype>
#include <climits>

namespace sg {

namespace {
std::string strip(const std::string& s) {
    const char* ws = " \t\r\n\v\f";
    const auto b = s.find_first_not_of(ws);
    if (b == std::string::npos) return {};
    return s.substr(b, s.find_last_not_of(ws) - b + 1);
}

// Python's int(str) for plain decimal text; nullopt where Python raises (or the value is not an int here).
std::optional<int> python_int(const std::string& s) {
    size_t i = 0;
    bool negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
    long long v = 0;
    bool digit_before = false;
    for (; i < s.size(); ++i) {
        if (s[i] == '_' && digit_before && i + 1 < s.size() &&
            std::isdigit(static_cast<unsigned char>(s[i + 1]))) {
            digit_before = false;
            continue;
        }
        if (!std::isdigit(static_cast<unsigned char>(s[i]))) return std::nullopt;
        v = v * 10 + (s[i] - '0');
        if (v > INT_MAX) return std::nullopt;
        digit_before = true;
    }
    if (!digit_before) return std::nullopt;
    return int(negative ? -v : v);
}

bool starts_with(const std::string& s, const std::string& p) {
    return s.compare(0, p.size(), p) == 0;
}
} // namespace

PredictedId parse_predicted_id_release(const std::string& answer) {
    std::string text;
    for (size_t i = 0; i < answer.size(); ++i) {
        if (answer[i] == '\\' && i + 1 < answer.size() && answer[i + 1] == 'n') {
            text += '\n';
            ++i;
        } else {
            text += answer[i];
        }
    }
    std::optional<std::string> id_text;
    std::string explanation;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t end = std::min(text.find('\n', start), text.size());
        const std::string line = text.substr(start, end - start);
        if (starts_with(line, "Predicted ID:")) {
            const size_t colon = line.find(':');
            const size_t next = line.find(':', colon + 1);
            id_text = strip(
                line.substr(colon + 1, next == std::string::npos ? std::string::npos : next - colon - 1));
        } else if (starts_with(line, "Explanation:")) {
            explanation = strip(line.substr(line.find(':') + 1));
        }
        start = end + 1;
    }
    PredictedId out;
    if (id_text) out.id = python_int(*id_text);
    out.reason = explanation;
    return out;
}

} // namespace sg
