// Several views of one query (--views N): the VLM agent sends every picture, announced, before the
// question, so the model reads the markers of all of them as one set of ids.
#include "image/image.h"
#include "util/base64.h"
#include "vlm_agent_fixture.h"

#include <catch2/catch.hpp>

using namespace sg;
using namespace sgtest;

TEST_CASE("vlm agent: several views go as several pictures, each announced, before the question",
          "[vlm][agent][ceiling]") {
    TestServer server([](const auto&, auto& res, int) {
        res.set_content(completion("Predicted ID: 7\nReason: marked in the second picture."),
                        "application/json");
    });
    VlmAgent agent(agent_config(server));
    ChoiceFixture f;
    ImageRgb second(20, 10, 0);
    second.at(3, 4)[0] = 255;
    ChoiceContext ctx = f.context();
    ctx.more_images = {&second};
    std::vector<Exchange> log;
    CHECK(agent.choose(ctx, log).id == 7);
    const auto got = server.received();
    REQUIRE(got.size() == 1);
    const auto body = got[0].json();
    const auto& parts = body["messages"][1]["content"];
    REQUIRE(parts.size() == 6); // note, "Picture 1:", image, "Picture 2:", image, question
    CHECK_THAT(parts[0]["text"].get<std::string>(),
               Catch::Contains("2 pictures") && Catch::Contains("same object in every picture"));
    CHECK(parts[1]["text"] == "Picture 1:");
    CHECK(parts[3]["text"] == "Picture 2:");
    std::vector<ImageRgb> images;
    for (int i : {2, 4}) {
        REQUIRE(parts[i]["type"] == "image_url");
        const std::string url = parts[i]["image_url"]["url"];
        images.push_back(decode_image(base64_decode(url.substr(url.find(',') + 1))));
    }
    CHECK(images[0].pixels == f.image.pixels);
    CHECK(images[1].pixels == second.pixels);
    CHECK(parts[5]["type"] == "text");

    // One view: one picture and no announcement, as before.
    std::vector<Exchange> one;
    agent.choose(f.context(), one);
    const auto single = server.received().back().json();
    CHECK(single["messages"][1]["content"].size() == 2);
}
