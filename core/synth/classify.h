#pragma once
// ScanNet-style class labels for catalog entries ("Bedside table" -> "nightstand"), from the entry's
// name, tags and category. Entries without an indoor class (food, toys, vehicles, garden) get none.
#include "synth/catalog.h"

#include <optional>
#include <string>

namespace sg::synth {

std::optional<std::string> furniture_label(const CatalogEntry& e);

// "door" or "window" for a catalog door or window the room shell can set into a wall opening.
std::optional<std::string> opening_kind(const CatalogEntry& e);

} // namespace sg::synth
