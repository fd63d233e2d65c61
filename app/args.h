#pragma once
// Command-line arguments of one subcommand: positionals, `--key value` / `--key=value` options and
// `--flag` switches. Which names are flags is declared by the command, so `--flag positional` works.
#include "util/checked_number.h"
#include "util/error.h"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace sg::app {

// "a, b,,c" -> {"a", "b", "c"}: a comma-separated option value (--ids, --expect), items trimmed.
std::vector<std::string> split_list(const std::string& text);

class Args {
  public:
    Args(const std::vector<std::string>& argv, const std::set<std::string>& flag_names);

    [[nodiscard]] const std::vector<std::string>& positional() const { return positional_; }
    [[nodiscard]] bool flag(const std::string& name) const { return flags_.count(name) > 0; }
    [[nodiscard]] std::optional<std::string> get(const std::string& name) const; // the last one given
    // Every value of an option that may be repeated (--vlm-url A --vlm-url B), in order.
    [[nodiscard]] std::vector<std::string> get_all(const std::string& name) const;
    [[nodiscard]] std::string get_or(const std::string& name, const std::string& fallback) const;
    // A finite number or sg::Error naming the option ("nan", "inf" and "1e999" are refused).
    [[nodiscard]] double number_or(const std::string& name, double fallback) const;
    // The same, inside range (checked before any cast to float, so 1e39 is named as given).
    [[nodiscard]] double number_in(const std::string& name, double fallback, const NumberRange& range) const;
    [[nodiscard]] int int_or(const std::string& name, int fallback) const;
    // A whole number inside range (parse_whole_number), or fallback when the option is absent.
    [[nodiscard]] int int_in(const std::string& name, int fallback, const NumberRange& range) const;
    // Throws when an option was given that the command does not know (typos must not pass silently).
    void allow_only(const std::set<std::string>& names) const;

  private:
    std::vector<std::string> positional_;
    std::map<std::string, std::string> options_;
    std::vector<std::pair<std::string, std::string>> in_order_;
    std::set<std::string> flags_;
};

} // namespace sg::app
