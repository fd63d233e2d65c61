#pragma once
// The response cache's key material from its parts. A transcript line records the same endpoint, model,
// messages (images by hash) and parameters, so a cache rebuilt from a run's transcript (`seeground
// replay` of a run whose cache is gone) answers the requests the run made under the keys it used.
#include <nlohmann/json.hpp>

#include <string>

namespace sg {

nlohmann::json cache_key_json(const std::string& endpoint, const std::string& model,
                              const nlohmann::json& messages, const nlohmann::json& parameters);

} // namespace sg
