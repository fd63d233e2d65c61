#pragma once
// The message of the sg::Error a call throws, or "" when it throws none: for tests that check what an
// error says.
#include "util/error.h"

#include <functional>
#include <string>

namespace sgtest {

inline std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const sg::Error& e) {
        return e.what();
    }
    return "";
}

} // namespace sgtest
