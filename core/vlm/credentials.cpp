#include "vlm/credentials.h"

#include <cctype>

namespace sg {

namespace {
std::string lower(std::string s) {
    for (char& c : s)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A value that is a credential whatever its field is called ({"headers": ["Bearer ..."]}).
bool bearer_value(const nlohmann::json& v) {
    return v.is_string() && lower(v.get_ref<const std::string&>().substr(0, 7)) == "bearer ";
}

const nlohmann::json kRedacted = "[redacted]";
} // namespace

bool credential_field(const std::string& name) {
    const std::string low = lower(name);
    for (const char* word : {"key", "secret", "password", "auth", "cookie"})
        if (low.find(word) != std::string::npos) return true;
    return ends_with(low, "token");
}

nlohmann::json without_credentials(const nlohmann::json& j) {
    if (bearer_value(j)) return kRedacted;
    if (j.is_array()) {
        nlohmann::json out = nlohmann::json::array();
        for (const auto& v : j)
            out.push_back(without_credentials(v));
        return out;
    }
    if (!j.is_object()) return j;
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [k, v] : j.items())
        out[k] = credential_field(k) ? kRedacted : without_credentials(v);
    return out;
}

} // namespace sg
