#pragma once
// Java .properties parsing (the format of PluginFurnitureCatalog.properties): comments, `key=value`,
// `key: value`, `key value`, backslash line continuations and escapes (\uXXXX, \:, \=, \t, ...).
// Input bytes are ISO-8859-1 as Java reads them; keys and values come out as UTF-8.
#include <map>
#include <string>

namespace sg::synth {

using Properties = std::map<std::string, std::string>;

// Throws sg::Error "<name>:<line>: ..." for a malformed \u escape.
Properties parse_properties(const std::string& text, const std::string& name);

} // namespace sg::synth
