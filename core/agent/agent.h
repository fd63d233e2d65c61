#pragma once
// An agent answers the two questions of the method: what does the query refer to (parse), and which
// marked object is it (choose). The offline agent answers from geometry; the VLM agent asks a server.
#include "image/image.h"
#include "language/query_text.h"
#include "scene/scene.h"
#include "view/camera.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sg {

struct QueryStructure; // language/query_structure.h

// One question and its answer, kept for the inspector and the transcript.
struct Exchange {
    std::string stage;    // "parse" or "choose"
    std::string request;  // prompt text (images referenced, never inlined)
    std::string response; // raw answer text
    double latency_ms = 0.0;
    int attempts = 1;
    nlohmann::json meta = nlohmann::json::object(); // tokens, scores, errors, cache hits...
};

struct ParsedQuery {
    std::string target;                                // target phrase, e.g. "chair"
    std::vector<std::string> anchors;                  // anchor phrases, may be empty
    nlohmann::json details = nlohmann::json::object(); // agent-specific: relations, attributes
    // The offline parser's reading, handed to the offline agent's choose() as it is; null from agents
    // that do not produce one (its JSON form is in `details`, for the trace).
    std::shared_ptr<const QueryStructure> structure = nullptr;
};

struct ChoiceContext {
    const QueryText& query;
    const Scene& scene;
    const ParsedQuery& parse;
    std::vector<int> candidate_ids;  // objects whose label matched the target (all objects if none)
    std::vector<int> anchor_ids;     // objects whose label matched an anchor
    Camera camera;                   // the view the image was rendered from
    const ImageRgb* image = nullptr; // prompted image; null when rendering is switched off
    std::string spatial_text;
    std::vector<int> marked_ids;                   // objects that received a visible marker (in any view)
    std::vector<const ImageRgb*> more_images = {}; // views 2..N of the same scene, same marker ids
    // The frame view words are judged in by an agent that reads boxes: the strategy's pose before
    // framing (the paper's PAM camera). Unset: `camera`.
    std::optional<Camera> frame_camera = std::nullopt;
};

struct Choice {
    std::optional<int> id;
    std::string reason;
};

class Agent {
  public:
    virtual ~Agent() = default;
    [[nodiscard]] virtual std::string name() const = 0;
    virtual ParsedQuery parse(const QueryText& query, const std::vector<std::string>& scene_labels,
                              std::vector<Exchange>& log) = 0;
    virtual Choice choose(const ChoiceContext& context, std::vector<Exchange>& log) = 0;
};

} // namespace sg
