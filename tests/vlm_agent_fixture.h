#pragma once
// Shared set-up of the VlmAgent tests: a small scene, a patterned prompt image whose pixels can be
// checked after the round trip, and an agent configured for a scripted local server.
#include "agent/vlm_agent.h"
#include "vlm_test_server.h"

namespace sgtest {

inline const char* kAgentSentinelKey = "sk-SENTINEL-agent-77ab-do-not-leak";

inline sg::Scene test_scene() {
    sg::Scene s;
    s.name = "scene_test";
    for (auto [id, label] :
         std::vector<std::pair<int, const char*>>{{3, "chair"}, {5, "table"}, {7, "chair"}, {9, "window"}}) {
        sg::Object o;
        o.id = id;
        o.label = label;
        o.box = sg::Box{{float(id), 0, 0.5f}, {0.5f, 0.5f, 1}};
        s.objects.push_back(o);
    }
    return s;
}

inline sg::ImageRgb test_image() {
    sg::ImageRgb image(40, 30, 0);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            auto* p = image.at(x, y);
            p[0] = uint8_t(x * 6), p[1] = uint8_t(y * 8), p[2] = uint8_t(x ^ y);
        }
    return image;
}

inline sg::VlmAgentConfig agent_config(const TestServer& server) {
    sg::VlmAgentConfig c;
    c.chat.base_url = server.base_url();
    c.chat.model = "test-vlm";
    c.chat.max_attempts = 2;
    c.chat.backoff_base_ms = 10;
    c.chat.backoff_max_ms = 20;
    c.chat.request_timeout_ms = 3000;
    return c;
}

// Everything an agent needs to choose, owning what ChoiceContext refers to.
struct ChoiceFixture {
    sg::QueryText query{"q-17", "scene_test", "the chair closest to the window"};
    sg::Scene scene = test_scene();
    sg::ParsedQuery parsed{"chair", {"window"}, nlohmann::json::object()};
    sg::ImageRgb image = test_image();
    sg::ChoiceContext context() const {
        sg::ChoiceContext c{
            query,  scene,
            parsed, {3, 7},
            {9},    sg::Camera{},
            &image, "id 3 chair: 1.2 m left of the window\nid 7 chair: 4.0 m right of the window",
            {3, 7}};
        return c;
    }
};

inline std::string user_text(const nlohmann::json& message) {
    std::string all;
    if (message["content"].is_string()) return message["content"];
    for (const auto& p : message["content"])
        if (p["type"] == "text") all += p["text"].get<std::string>();
    return all;
}

} // namespace sgtest
