#pragma once
// What the project's stand-in VLM servers answer (the tests' scripted server, the real-input GUI test's
// slow server, the throughput benchmark's): an OpenAI chat-completions body, and the first id of a
// choose prompt's "Marked object ids:" line (data/prompts/choose.txt), so no corrective turn is needed.
#include <nlohmann/json.hpp>

#include <string>

namespace sgtest {

// An OpenAI chat-completions body answering `text`.
inline std::string completion(const std::string& text, int prompt_tokens = 11, int completion_tokens = 7) {
    return nlohmann::json{{"id", "cmpl-test"},
                          {"object", "chat.completion"},
                          {"model", "test-model"},
                          {"choices",
                           {{{"index", 0},
                             {"message", {{"role", "assistant"}, {"content", text}}},
                             {"finish_reason", "stop"}}}},
                          {"usage",
                           {{"prompt_tokens", prompt_tokens},
                            {"completion_tokens", completion_tokens},
                            {"total_tokens", prompt_tokens + completion_tokens}}}}
        .dump();
}

// The first id after "Marked object ids:" in a choose prompt ("0" when the line has none); empty for a
// parse prompt.
inline std::string first_marked_id(const std::string& body) {
    const std::string key = "Marked object ids:";
    size_t at = body.find(key);
    if (at == std::string::npos) return "";
    at = body.find_first_of("0123456789", at + key.size());
    if (at == std::string::npos) return "0";
    return body.substr(at, body.find_first_not_of("0123456789", at) - at);
}

} // namespace sgtest
