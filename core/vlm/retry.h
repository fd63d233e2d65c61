#pragma once
// When and how long to wait before trying a request again. Separate from the client so the arithmetic
// can be tested without a server.
#include <ctime>
#include <optional>
#include <string>

namespace sg {

// 429 (rate limited) and 5xx (server trouble) may succeed later; other statuses will not.
bool retryable_http_status(long status);

// Retry-After as delta seconds ("2", "0.5") or an HTTP date; nullopt when unreadable.
// Dates in the past give 0.
std::optional<double> parse_retry_after_ms(const std::string& value, std::time_t now);

// Exponential backoff with "equal jitter": half the capped step is fixed, half random, so waits
// spread out across clients yet never collapse to zero. unit_random is in [0, 1).
double backoff_delay_ms(int failed_attempts, long base_ms, long max_ms, double unit_random);

} // namespace sg
