#pragma once
// The one error type of the engine: a message plus the chain of contexts it passed through
// (file, field, request), so the edge that catches it can tell the user exactly what went wrong where.
#include <stdexcept>
#include <string>

namespace sg {

class Error : public std::runtime_error {
  public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
    Error(const std::string& context, const std::string& message)
        : std::runtime_error(context + ": " + message) {}

    // Prefix another layer of context ("scene.ply", "objects.json[3].bbox_3d").
    [[nodiscard]] Error within(const std::string& context) const { return Error(context, what()); }
};

} // namespace sg
