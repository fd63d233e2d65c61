// VlmConfig (the VLM agent's settings) and ChoiceContext (what a Python agent's choose() is given).
#include "agent_spec.h"
#include "bindings.h"
#include "convert.h"

namespace sg::py_bind {

void bind_agent(py::module_& m) {
    py::class_<VlmConfig>(m, "VlmConfig",
                          "The VLM agent: any OpenAI-compatible chat server (vLLM, llama.cpp, Ollama).")
        .def(py::init([](std::string model, std::string base_url, std::string api_key_env, double temperature,
                         int max_tokens, std::optional<int64_t> seed, double timeout_s, int retries,
                         std::string image_format, int image_max_side, std::string prompts, std::string cache,
                         std::string cache_mode, std::string transcript, int corrective_turns,
                         int endpoint_limit) {
                 VlmConfig c;
                 auto& a = c.agent;
                 a.chat.model = std::move(model);
                 a.chat.base_url = std::move(base_url);
                 a.chat.api_key_env = std::move(api_key_env);
                 a.chat.temperature = temperature;
                 a.chat.max_tokens = max_tokens;
                 a.chat.seed = seed;
                 if (!(timeout_s > 0.0)) throw py::value_error("VlmConfig: timeout_s must be positive");
                 a.chat.request_timeout_ms = long(timeout_s * 1000.0);
                 if (retries < 1) throw py::value_error("VlmConfig: retries must be at least 1");
                 a.chat.max_attempts = retries;
                 if (image_format != "png" && image_format != "jpeg")
                     throw py::value_error("VlmConfig: image_format must be 'png' or 'jpeg'");
                 a.image.format = image_format == "png" ? ImageFormat::Png : ImageFormat::Jpeg;
                 a.image.max_side = image_max_side;
                 a.prompts_dir = prompts;
                 a.cache_dir = cache;
                 if (cache_mode == "normal")
                     a.cache_mode = CacheMode::Normal;
                 else if (cache_mode == "off")
                     a.cache_mode = CacheMode::Off;
                 else if (cache_mode == "replay")
                     a.cache_mode = CacheMode::Replay;
                 else
                     throw py::value_error("VlmConfig: cache_mode must be 'normal', 'off' or 'replay'");
                 if (a.cache_mode == CacheMode::Off) a.cache_dir.clear();
                 a.transcript_path = transcript;
                 a.corrective_turns = corrective_turns;
                 c.endpoint_limit = endpoint_limit;
                 return c;
             }),
             py::kw_only(), py::arg("model"), py::arg("base_url") = "http://127.0.0.1:8000/v1",
             py::arg("api_key_env") = "SEEGROUND_API_KEY", py::arg("temperature") = 0.0,
             py::arg("max_tokens") = 512, py::arg("seed") = py::none(), py::arg("timeout_s") = 120.0,
             py::arg("retries") = 4, py::arg("image_format") = "png", py::arg("image_max_side") = 0,
             py::arg("prompts") = "", py::arg("cache") = "", py::arg("cache_mode") = "normal",
             py::arg("transcript") = "", py::arg("corrective_turns") = 1, py::arg("endpoint_limit") = 0,
             R"(The settings of `seeground --agent vlm`.

model: the model name as the server knows it (required).
base_url: the server's /v1 URL (vLLM http://127.0.0.1:8000/v1; Ollama http://127.0.0.1:11434/v1).
api_key_env: environment variable holding the key (then OPENAI_API_KEY; none: no Authorization header).
temperature, max_tokens, seed: generation parameters (0.0, 512, None).
timeout_s: per-request timeout (120); retries: attempts per request (4).
image_format: 'png' | 'jpeg'; image_max_side: downscale the image sent so its longer side fits (0: as is).
prompts: folder with parse.txt and choose.txt ('' : data/prompts).
cache: response cache folder ('' : ~/.cache/seeground/vlm); cache_mode: 'normal' | 'off' | 'replay'.
transcript: a JSON Lines file of every request and answer ('' : none).
corrective_turns: follow-ups after an id that is not on the image (1).
endpoint_limit: evaluate() sends at most this many requests at once to the endpoint (0: jobs).)")
        .def_property_readonly("model", [](const VlmConfig& c) { return c.agent.chat.model; })
        .def_property_readonly("base_url", [](const VlmConfig& c) { return c.agent.chat.base_url; })
        .def("__repr__", [](const VlmConfig& c) {
            return "VlmConfig(model='" + c.agent.chat.model + "', base_url='" + c.agent.chat.base_url + "')";
        });

    py::class_<PyChoiceContext>(
        m, "ChoiceContext",
        "What a Python agent's choose() is given (copies: it may be kept after the call).")
        .def_readonly("query", &PyChoiceContext::query)
        .def_readonly("parse", &PyChoiceContext::parse, "what parse() returned")
        .def_readonly("scene_name", &PyChoiceContext::scene_name)
        .def_readonly("objects", &PyChoiceContext::objects, "the scene's objects (id, label, box, score)")
        .def(
            "object",
            [](const PyChoiceContext& c, int id) -> std::optional<Object> {
                for (const auto& o : c.objects)
                    if (o.id == id) return o;
                return std::nullopt;
            },
            py::arg("id"), "The object with this id, or None.")
        .def_readonly("candidate_ids", &PyChoiceContext::candidate_ids,
                      "objects whose label matched the target (all objects if none did)")
        .def_readonly("anchor_ids", &PyChoiceContext::anchor_ids, "objects whose label matched an anchor")
        .def_readonly("marked_ids", &PyChoiceContext::marked_ids,
                      "objects with a visible marker in some view")
        .def_readonly("camera", &PyChoiceContext::camera, "the view the image was rendered from")
        .def_readonly("frame_camera", &PyChoiceContext::frame_camera,
                      "the frame view words are judged in (the paper's PAM camera)")
        .def_readonly("spatial_text", &PyChoiceContext::spatial_text)
        .def_property_readonly(
            "image",
            [](py::object self) -> py::object {
                const auto& c = self.cast<const PyChoiceContext&>();
                return c.image ? image_view(*c.image, self) : py::none();
            },
            "the prompted image, (H, W, 3) uint8, or None when rendering is off")
        .def_property_readonly(
            "more_images",
            [](py::object self) {
                py::list out;
                for (const auto& img : self.cast<const PyChoiceContext&>().more_images)
                    out.append(image_view(img, self));
                return out;
            },
            "views 2..N of the query, same marker ids");
}

} // namespace sg::py_bind
