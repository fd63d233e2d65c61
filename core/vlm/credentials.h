#pragma once
// What of a request may be stored (config.json, transcript.jsonl, response-cache entries and their key
// material): the user's --extra-body can carry a provider key or an Authorization header, which belong
// on the wire to the server and nowhere else. One function decides it for every place that writes.
#include <nlohmann/json.hpp>

#include <string>

namespace sg {

// A field named like a credential: ...key..., ...secret..., ...password..., ...auth..., ...token.
bool credential_field(const std::string& name);

// j with every credential field's value (and every "Bearer ..." string) replaced by "[redacted]", at
// any depth of objects and arrays.
nlohmann::json without_credentials(const nlohmann::json& j);

} // namespace sg
