#include "args.h"

#include <sstream>

namespace sg::app {

std::vector<std::string> split_list(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, ',');) {
        item.erase(0, item.find_first_not_of(" \t"));
        item.erase(item.find_last_not_of(" \t") + 1);
        if (!item.empty()) out.push_back(item);
    }
    return out;
}

Args::Args(const std::vector<std::string>& argv, const std::set<std::string>& flag_names) {
    for (size_t i = 0; i < argv.size(); ++i) {
        const std::string& a = argv[i];
        if (a.size() == 2 && a[0] == '-' && a[1] != '-') { // short option: -o out.png
            if (i + 1 >= argv.size()) throw Error(a, "expects a value");
            options_[a.substr(1)] = argv[++i];
            in_order_.emplace_back(a.substr(1), argv[i]);
            continue;
        }
        if (a.rfind("--", 0) != 0 || a.size() == 2) {
            positional_.push_back(a);
            continue;
        }
        std::string key = a.substr(2);
        if (const auto eq = key.find('='); eq != std::string::npos) {
            options_[key.substr(0, eq)] = key.substr(eq + 1);
            in_order_.emplace_back(key.substr(0, eq), key.substr(eq + 1));
        } else if (flag_names.count(key)) {
            flags_.insert(key);
        } else if (i + 1 < argv.size()) {
            options_[key] = argv[++i];
            in_order_.emplace_back(key, argv[i]);
        } else {
            throw Error("--" + key, "expects a value");
        }
    }
}

std::optional<std::string> Args::get(const std::string& name) const {
    auto it = options_.find(name);
    if (it == options_.end()) return std::nullopt;
    return it->second;
}

std::vector<std::string> Args::get_all(const std::string& name) const {
    std::vector<std::string> out;
    for (const auto& [k, v] : in_order_)
        if (k == name) out.push_back(v);
    return out;
}

std::string Args::get_or(const std::string& name, const std::string& fallback) const {
    return get(name).value_or(fallback);
}

double Args::number_or(const std::string& name, double fallback) const {
    const auto v = get(name);
    return v ? parse_number(*v, "--" + name) : fallback; // finite or refused: "nan" is not a number here
}

double Args::number_in(const std::string& name, double fallback, const NumberRange& range) const {
    return check_range(number_or(name, fallback), range, "--" + name);
}

int Args::int_or(const std::string& name, int fallback) const {
    return checked_int(number_or(name, fallback), "--" + name);
}

int Args::int_in(const std::string& name, int fallback, const NumberRange& range) const {
    const auto v = get(name);
    return v ? parse_whole_number(*v, range, "--" + name) : fallback;
}

void Args::allow_only(const std::set<std::string>& names) const {
    for (const auto& [k, v] : options_)
        if (!names.count(k)) throw Error("--" + k, "unknown option");
    for (const auto& k : flags_)
        if (!names.count(k)) throw Error("--" + k, "unknown option");
}

} // namespace sg::app
