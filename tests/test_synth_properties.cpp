#include "synth/catalog.h"
#include "synth/classify.h"
#include "synth/properties.h"

#include <catch2/catch.hpp>

using namespace sg::synth;

TEST_CASE("properties: separators, comments, escapes and continuations", "[synth][properties]") {
    const std::string text = "# comment\n! also a comment\n"
                             "a=1\n  b : two words  \nc three\n"
                             "key\\:with\\=seps = v\n"
                             "euro=10\\u20ac\n"
                             "long=first \\\n    second\\\n third\n"
                             "tab=a\\tb\n"
                             "empty=\n"
                             "latin=caf\xe9\r\n"
                             "backslash=c:\\\\dir\n";
    const auto p = parse_properties(text, "t.properties");
    CHECK(p.at("a") == "1");
    CHECK(p.at("b") == "two words  ");
    CHECK(p.at("c") == "three");
    CHECK(p.at("key:with=seps") == "v");
    CHECK(p.at("euro") == "10\xe2\x82\xac");
    CHECK(p.at("long") == "first secondthird"); // Java drops a continuation's leading blanks
    CHECK(p.at("tab") == "a\tb");
    CHECK(p.at("empty").empty());
    CHECK(p.at("latin") == "caf\xc3\xa9");
    CHECK(p.at("backslash") == "c:\\dir");
    CHECK(p.count("# comment") == 0);
    CHECK_THROWS_WITH(parse_properties("x=\\u12G4\n", "bad.properties"),
                      Catch::Contains("bad.properties:1") && Catch::Contains("\\uXXXX"));
}

TEST_CASE("catalog entries: numeric order, sizes, rotation, incomplete entries skipped", "[synth][catalog]") {
    const auto p = parse_properties("name#10=Chair\nmodel#10=/lib/chair/chair.obj\nwidth#10=40\ndepth#10=50\n"
                                    "height#10=90\nelevation#10=5\ndropOnTopElevation#10=45\n"
                                    "name#2=Bedside table\nmodel#2=/lib/ns/ns.obj\nwidth#2=45\ndepth#2=40\n"
                                    "height#2=50\nmodelRotation#2=1 0 0 0 0 1 0 -1 0\ntags#2=A, Nightstand\n"
                                    "name#3=No size\nmodel#3=/x.obj\n",
                                    "t");
    const auto e = catalog_entries(p, "t");
    REQUIRE(e.size() == 2);
    CHECK(e[0].index == 2);
    CHECK(e[1].index == 10);
    CHECK(e[1].model == "lib/chair/chair.obj");
    CHECK(e[1].size_cm == glm::vec3(40, 50, 90));
    CHECK(e[1].elevation_cm == 5.0f);
    CHECK(*e[1].drop_on_top_cm == 45.0f);
    REQUIRE(e[0].model_rotation);
    // Row 1 of the catalog matrix is (0 0 1): y' = z.
    CHECK((*e[0].model_rotation * glm::vec3(0, 0, 1)).y == Approx(1.0f));
    CHECK(e[0].tags == std::vector<std::string>{"A", "Nightstand"});
    CHECK(*furniture_label(e[0]) == "nightstand");
    CHECK(*furniture_label(e[1]) == "chair");
}

TEST_CASE("labels: ScanNet-style classes, outdoor and unknown items get none", "[synth][catalog]") {
    auto label = [](const std::string& name, const std::string& cat = "Living room", float elev = 0) {
        CatalogEntry e;
        e.name = name;
        e.category = cat;
        e.elevation_cm = elev;
        return furniture_label(e).value_or("-");
    };
    CHECK(label("Towel rack") == "towel rack");
    CHECK(label("Towel") == "towel");
    CHECK(label("Corner sofa") == "sofa");
    CHECK(label("Couch") == "sofa");
    CHECK(label("Television cabinet") == "tv stand");
    CHECK(label("TV") == "tv");
    CHECK(label("Lamp", "Lights", 186) == "-"); // hangs from the ceiling
    CHECK(label("Desk lamp", "Lights") == "lamp");
    CHECK(label("Bench", "Exterior") == "-");
    CHECK(label("Hot dog", "Kitchen") == "-");
    CHECK(label("Lower cabinet", "Kitchen") == "kitchen cabinet");
}
