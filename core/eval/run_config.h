#pragma once
// What makes two runs the same experiment, for `eval --resume` and `merge`: their config.json values
// compared field by field, deployment left out (the server's URL and key say where answers came from,
// not what was asked: a run moved to another server resumes), and the refusal names the fields.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sg {

// Dotted paths of the fields that differ ("vlm.model", "options.views"), deployment fields left out.
std::vector<std::string> config_differences(const nlohmann::json& stored, const nlohmann::json& wanted);

// "vlm.model, options.views" (at most a few, then "and N more").
std::string join_fields(const std::vector<std::string>& fields);

} // namespace sg
