#include "vlm/retry.h"

#include <curl/curl.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace sg {

bool retryable_http_status(long status) {
    return status == 429 || (status >= 500 && status <= 599);
}

std::optional<double> parse_retry_after_ms(const std::string& value, std::time_t now) {
    const auto b = value.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return std::nullopt;
    const auto e = value.find_last_not_of(" \t\r\n");
    const std::string v = value.substr(b, e - b + 1);
    if (std::isdigit(static_cast<unsigned char>(v[0]))) {
        char* end = nullptr;
        const double seconds = std::strtod(v.c_str(), &end);
        if (end == v.c_str() + v.size() && std::isfinite(seconds) && seconds >= 0) return seconds * 1000.0;
        return std::nullopt;
    }
    const std::time_t when = curl_getdate(v.c_str(), nullptr);
    if (when == -1) return std::nullopt;
    return std::max(0.0, std::difftime(when, now) * 1000.0);
}

double backoff_delay_ms(int failed_attempts, long base_ms, long max_ms, double unit_random) {
    const int exponent = std::clamp(failed_attempts - 1, 0, 30);
    const double step = std::min(double(max_ms), double(base_ms) * std::ldexp(1.0, exponent));
    return std::max(0.0, step * (0.5 + 0.5 * unit_random));
}

} // namespace sg
