#include "synth/zip_reader.h"
#include "synth_test_files.h"
#include "util/error.h"

#include <catch2/catch.hpp>

using namespace sg::synth;

TEST_CASE("zip reader inflates deflated entries and copies stored ones", "[synth][zip]") {
    const std::string big(5000, 'x');
    for (bool deflate : {true, false}) {
        auto z = ZipReader::from_bytes(
            synth_test::make_zip({{"a.txt", "hello"}, {"dir/b.txt", big}}, deflate), "t.zip");
        CHECK(z.read_text("a.txt") == "hello");
        CHECK(z.read_text("dir/b.txt") == big);
        CHECK(z.entry_names() == std::vector<std::string>{"a.txt", "dir/b.txt"});
        CHECK_THROWS_WITH(z.read("missing"),
                          Catch::Contains("t.zip!missing") && Catch::Contains("no such entry"));
    }
}

TEST_CASE("zip reader rejects garbage and damaged data with the file named", "[synth][zip]") {
    CHECK_THROWS_WITH(ZipReader::from_bytes(std::vector<uint8_t>(100, 7), "junk.sh3f"),
                      Catch::Contains("junk.sh3f") && Catch::Contains("not a ZIP"));
    auto bytes = synth_test::make_zip({{"a.txt", std::string(2000, 'q')}}, true);
    bytes[40] ^= 0xFF; // inside the deflate stream
    auto z = ZipReader::from_bytes(bytes, "bad.zip");
    CHECK_THROWS_WITH(z.read("a.txt"), Catch::Contains("bad.zip!a.txt") && Catch::Contains("corrupt ZIP"));
    auto stored = synth_test::make_zip({{"a.txt", "hello world"}}, false);
    stored[30 + 5 + 2] ^= 0x01; // a byte of the stored content: only the CRC can tell
    CHECK_THROWS_WITH(ZipReader::from_bytes(stored, "s.zip").read("a.txt"), Catch::Contains("CRC"));
    CHECK_THROWS_WITH(ZipReader("/nonexistent/x.sh3f"), Catch::Contains("no such file"));
}
