#pragma once
// Reading what a model answered. Models wrap JSON in fences and prose, use Python quoting and leave
// trailing commas, and state ids in a dozen ways; these parsers accept all of that and report failure as
// an empty result rather than an exception, since a bad answer is data, not a bug.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sg {

struct TargetAnchor {
    std::string target; // empty when no answer could be read
    std::vector<std::string> anchors;
    nlohmann::json raw; // the object the answer was read from; null when none
};

// Finds {"Target": ..., "Anchor": ...} in fenced blocks first, then anywhere in the text. Keys are
// matched case-insensitively; Anchor may be a string (split at commas), a list, empty or missing.
TargetAnchor parse_target_anchor(const std::string& text);

struct PredictedId {
    std::optional<int> id;
    std::string reason; // the model's justification, or the rest of its answer
};

// "Predicted ID: 12", "**Predicted ID**: 12", {"predicted_id": 12}; failing those, "ID 12".
PredictedId parse_predicted_id(const std::string& text);

// What a reasoning model answered once its thinking is set aside: the text after the last </think>
// (models whose chat template opens the block themselves send only the closing tag), or, when a
// <think> is never closed, the text before it (usually nothing: the answer never came). Text without
// think tags is returned as it is.
std::string answer_without_thinking(const std::string& text);

// JSON with the usual model slips repaired: single-quoted strings, trailing commas, Python literals
// (None/True/False) and bare words. nullopt when it still does not parse.
std::optional<nlohmann::json> parse_lenient_json(std::string_view text);

} // namespace sg
