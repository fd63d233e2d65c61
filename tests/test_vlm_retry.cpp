#include "vlm/retry.h"

#include <catch2/catch.hpp>

using namespace sg;

TEST_CASE("retry policy: statuses and Retry-After and backoff", "[vlm][retry]") {
    CHECK(retryable_http_status(429));
    CHECK(retryable_http_status(500));
    CHECK(retryable_http_status(503));
    CHECK_FALSE(retryable_http_status(400));
    CHECK_FALSE(retryable_http_status(401));
    CHECK_FALSE(retryable_http_status(404));

    const std::time_t now = 1700000000;
    CHECK(parse_retry_after_ms(" 2\r\n", now) == Approx(2000.0));
    CHECK(parse_retry_after_ms("0.25", now) == Approx(250.0));
    CHECK_FALSE(parse_retry_after_ms("soon", now));
    CHECK_FALSE(parse_retry_after_ms("", now));
    CHECK_FALSE(parse_retry_after_ms("3x", now));
    // 1700000000 is Tue, 14 Nov 2023 22:13:20 GMT.
    CHECK(parse_retry_after_ms("Tue, 14 Nov 2023 22:13:25 GMT", now) == Approx(5000.0));
    CHECK(parse_retry_after_ms("Tue, 14 Nov 2023 22:00:00 GMT", now) == Approx(0.0));

    // Equal jitter: between half and all of the capped exponential step.
    CHECK(backoff_delay_ms(1, 100, 10000, 0.0) == Approx(50.0));
    CHECK(backoff_delay_ms(1, 100, 10000, 0.999) == Approx(100.0).epsilon(0.01));
    CHECK(backoff_delay_ms(3, 100, 10000, 0.0) == Approx(200.0));
    CHECK(backoff_delay_ms(20, 100, 1000, 0.999) == Approx(1000.0).epsilon(0.01));
    CHECK(backoff_delay_ms(1000, 100, 1000, 0.0) == Approx(500.0));
}
