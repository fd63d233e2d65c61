// replay(): one case of a finished run grounded again as it ran (core/eval/replay.h), as
// `seeground replay`, `figure --results` and the inspector's Results do.
#include "bindings.h"
#include "convert.h"
#include "eval/replay.h"
#include "render/renderer.h"
#include "util/error.h"

#include <pybind11/stl.h>

namespace sg::py_bind {

namespace py = pybind11;

void bind_replay(py::module_& m) {
    m.def(
        "replay",
        [](const std::string& run_dir, const std::string& id, const std::string& answer,
           const std::optional<std::string>& cache, const std::string& backend) {
            ReplaySettings settings;
            if (answer == "agent")
                settings.answer = ReplayAnswer::Agent;
            else if (answer == "recorded")
                settings.answer = ReplayAnswer::Recorded;
            else if (answer == "live")
                settings.answer = ReplayAnswer::Live;
            else
                throw py::value_error("answer: expected 'agent', 'recorded' or 'live', got '" + answer + "'");
            if (cache) settings.cache_dir = *cache;
            ReplayedCase c;
            {
                py::gil_scoped_release release;
                const RecordedRun run = load_run(run_dir);
                std::unique_ptr<Renderer> renderer;
                if (run.options.render) renderer = make_renderer(backend);
                c = replay_case(run, id, settings, renderer.get());
            }
            return py::make_tuple(py::cast(std::move(c.trace)), json_to_python(comparison_json(c)));
        },
        py::arg("run_dir"), py::arg("id"), py::kw_only(), py::arg("answer") = "agent",
        py::arg("cache") = py::none(), py::arg("backend") = "auto",
        R"(Ground one case of a finished run (`seeground eval --out RUN_DIR`) again exactly as it ran: its
config.json's profile, options and agent, its OLT over its scene folders, the case's record.

Returns (trace, comparison): the Trace, and {"equal": bool, "answer_source": str, "fields": [{"name",
"recorded", "replayed", "equal", "known"}, ...]} comparing it with the record (camera, marked ids, answer...).
answer: 'agent' (the run's agent again; a VLM answers from its response cache only, never a request),
'recorded' (the record's parse and id) or 'live' (a VLM asked anew). cache: the VLM response cache folder.
Raises seeground.Error naming the file or field when the run cannot be read.)");
}

} // namespace sg::py_bind
