#include "util/base64.h"
#include "util/error.h"
#include "util/sha256.h"

#include <catch2/catch.hpp>

#include <random>

using namespace sg;

TEST_CASE("sha256 matches the FIPS 180-4 test vectors", "[vlm][sha256]") {
    CHECK(sha256_hex(std::string_view("")) ==
          "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    CHECK(sha256_hex(std::string_view("abc")) ==
          "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    CHECK(sha256_hex(std::string_view("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")) ==
          "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    CHECK(sha256_hex(std::string(1000000, 'a')) ==
          "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("sha256 fed in uneven pieces equals the one-shot hash", "[vlm][sha256]") {
    std::string data;
    for (int i = 0; i < 1000; ++i)
        data += char(i * 31 + 7);
    Sha256 h;
    // Piece sizes straddle the 64-byte block and the 56-byte padding boundary.
    size_t at = 0;
    for (size_t piece : {1, 55, 8, 63, 64, 65, 130, 3}) {
        h.update(data.substr(at, piece));
        at += piece;
    }
    h.update(data.substr(at));
    CHECK(h.hex_digest() == sha256_hex(data));
}

TEST_CASE("base64 encodes the RFC 4648 vectors and round-trips bytes", "[vlm][base64]") {
    const std::vector<std::pair<std::string, std::string>> vectors = {{"", ""},
                                                                      {"f", "Zg=="},
                                                                      {"fo", "Zm8="},
                                                                      {"foo", "Zm9v"},
                                                                      {"foob", "Zm9vYg=="},
                                                                      {"fooba", "Zm9vYmE="},
                                                                      {"foobar", "Zm9vYmFy"}};
    for (const auto& [plain, coded] : vectors) {
        CHECK(base64_encode(std::vector<uint8_t>(plain.begin(), plain.end())) == coded);
        const auto back = base64_decode(coded);
        CHECK(std::string(back.begin(), back.end()) == plain);
    }
    std::mt19937 rng(5);
    std::vector<uint8_t> bytes(1001);
    for (auto& b : bytes)
        b = uint8_t(rng());
    CHECK(base64_decode(base64_encode(bytes)) == bytes);
    CHECK_THROWS_AS(base64_decode("Zm9"), Error);
    CHECK_THROWS_AS(base64_decode("Zm9v!A=="), Error);
    CHECK_THROWS_AS(base64_decode("Z=9v"), Error);
}
