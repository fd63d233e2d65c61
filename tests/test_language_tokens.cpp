#include "language/stemmer.h"
#include "language/tokenizer.h"

#include <catch2/catch.hpp>

using namespace sg;

namespace {
std::vector<std::string> words(const std::string& s) {
    std::vector<std::string> out;
    for (const auto& t : tokenize(s))
        out.push_back(t.text);
    return out;
}
} // namespace

TEST_CASE("tokenizer lower-cases, keeps sentence punctuation and expands contractions", "[language]") {
    CHECK(words("The Chair, next to it.") ==
          std::vector<std::string>{"the", "chair", ",", "next", "to", "it", "."});
    CHECK(words("it's the one that isn't blue") ==
          std::vector<std::string>{"it", "is", "the", "one", "that", "is", "not", "blue"});
    CHECK(words("it doesnt have a lamp") ==
          std::vector<std::string>{"it", "does", "not", "have", "a", "lamp"});
    CHECK(words("the bed's pillow") == std::vector<std::string>{"the", "bed", "pillow"});
    CHECK(words("right-most") == std::vector<std::string>{"right", "most"});
    CHECK(words("").empty());
    CHECK(words("   \t ").empty());
}

TEST_CASE("stemmer folds plurals and verb endings consistently", "[language]") {
    CHECK(stem("chairs") == "chair");
    CHECK(stem("couches") == "couch");
    CHECK(stem("shelves") == "shelf");
    CHECK(stem("bookshelves") == "bookshelf");
    CHECK(stem("boxes") == "box");
    CHECK(stem("libraries") == "library");
    CHECK(stem("glass") == "glass");
    CHECK(stem("hanging") == "hang");
    CHECK(stem("sitting") == "sit");
    CHECK(stem("folding") == stem("folded"));
    CHECK(stem("ceiling") == "ceiling");
    CHECK(stem("bed") == "bed");
    CHECK(stem_phrase("Night Stands") == "night stand");
}
