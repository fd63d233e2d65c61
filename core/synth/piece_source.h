#pragma once
// Chooses catalog models for a class label, loads them once, and makes colour variants.
#include "synth/layout.h"

#include <functional>
#include <map>
#include <set>

namespace sg::synth {

class PieceSource {
  public:
    explicit PieceSource(const std::vector<Library>& libs);

    using Filter = std::function<bool(const CatalogEntry&)>;
    // A random model of that class; a model that fails to load is skipped with a warning naming it
    // (and never tried again). Nullopt when no model of the class loads.
    std::optional<Piece> pick(const std::string& label, Rng& rng, const Filter& filter = {},
                              std::optional<glm::vec3> resize_cm = std::nullopt,
                              const std::string& as_label = "");
    [[nodiscard]] bool has(const std::string& label) const { return candidates_.count(label) > 0; }

    // One line per model that failed to load (already printed to stderr).
    [[nodiscard]] const std::set<std::string>& warnings() const { return warnings_; }

  private:
    struct Candidate {
        const Library* lib;
        const CatalogEntry* entry;
    };
    std::map<std::string, std::vector<Candidate>> candidates_;
    std::map<std::string, std::shared_ptr<const Model>> cache_;
    std::set<std::string> failed_;
    std::set<std::string> warnings_;
};

// Catalog doors and windows are kept apart from furniture classes under this key.
inline std::string opening_key(const std::string& kind) {
    return "@opening:" + kind;
}

// The same model with its largest material recoloured; `name` is a colour name ("red").
Piece tinted(const Piece& p, const std::string& name);
// Colour names tinted() knows, in a fixed order.
const std::vector<std::string>& tint_names();

} // namespace sg::synth
