#include "agent/replay_agent.h"

namespace sg {

ParsedQuery ReplayAgent::parse(const QueryText& query, const std::vector<std::string>&,
                               std::vector<Exchange>& log) {
    ParsedQuery p;
    p.target = answer_.target;
    p.anchors = answer_.anchors;
    Exchange e;
    e.stage = "parse";
    e.request = "replay of " + answer_.source + " for: " + query.utterance;
    if (answer_.has_parse) {
        nlohmann::json j = {{"Target", p.target}, {"Anchor", p.anchors}};
        e.response = j.dump();
    } else {
        e.response = "(no parse was recorded: every object is a candidate)";
    }
    e.meta = {{"replay", true}, {"source", answer_.source}};
    log.push_back(std::move(e));
    return p;
}

Choice ReplayAgent::choose(const ChoiceContext&, std::vector<Exchange>& log) {
    Exchange e;
    e.stage = "choose";
    e.request = "replay of " + answer_.source;
    e.response =
        answer_.chosen_id ? "Predicted ID: " + std::to_string(*answer_.chosen_id) : "(no answer recorded)";
    e.meta = {{"replay", true}, {"source", answer_.source}};
    log.push_back(std::move(e));
    return {answer_.chosen_id, "recorded answer from " + answer_.source};
}

} // namespace sg
