#pragma once
// The one name each view strategy has on screen and in figures (the inspector's menus, Compare tiles, the
// exported grid, `figure --strategies`): "query-aligned (PAM)", "bird's-eye (bev)", to_string for the rest.
#include "view/strategy.h"

#include <string>

namespace sg {

std::string strategy_name(ViewStrategy strategy);

} // namespace sg
