// Every dev utterance's parse against the checked-in golden corpus (tests/parse_corpus.h).
// SG_UPDATE_PARSE_CORPUS=1 (`make parse-corpus`) rewrites the corpus and prints what changed.
#include "parse_corpus.h"
#include "test_skip.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <iostream>

namespace {

void check_corpus(const std::string& dataset) {
    const auto datasets = sg::test::shared_datasets();
    if (!std::filesystem::exists(datasets / "queries" / (dataset + "_val_dev.jsonl")))
        SG_SKIP_TEST((datasets / "queries").string() << " has no " << dataset << " dev queries");
    const auto queries = sg::test::read_corpus_queries(datasets, dataset);
    const auto current = sg::test::parse_corpus(datasets, dataset, queries);
    const auto file = sg::test::corpus_file(dataset);
    const auto golden = sg::test::read_corpus(file);
    size_t changed = 0;
    const char* update = std::getenv("SG_UPDATE_PARSE_CORPUS");
    if (update && std::string(update) == "1") {
        const std::string diff = sg::test::corpus_diff(golden, current, queries, size_t(-1), changed);
        sg::test::write_corpus(file, current);
        std::cout << diff << dataset << ": " << changed << " of " << current.size()
                  << " parses changed; rewrote " << file.string() << "\n";
        return;
    }
    const std::string diff = sg::test::corpus_diff(golden, current, queries, 10, changed);
    INFO(diff);
    INFO(changed << " of " << current.size() << " parses differ from " << file.string()
                 << " (first 10 above); `make parse-corpus` rewrites it and shows every change");
    CHECK(changed == 0);
}

} // namespace

TEST_CASE("the Nr3D dev utterances parse as the golden corpus says", "[language][parse-corpus]") {
    check_corpus("nr3d");
}

TEST_CASE("the ScanRefer dev utterances parse as the golden corpus says", "[language][parse-corpus]") {
    check_corpus("scanrefer");
}
