#include "jobs/cancellable_agent.h"

namespace sg::ui {

void CancellableAgent::stop_if_cancelled() const {
    if (cancelled_) throw JobCancelled();
}

ParsedQuery CancellableAgent::parse(const QueryText& query, const std::vector<std::string>& scene_labels,
                                    std::vector<Exchange>& log) {
    stop_if_cancelled();
    return inner_.parse(query, scene_labels, log);
}

Choice CancellableAgent::choose(const ChoiceContext& context, std::vector<Exchange>& log) {
    stop_if_cancelled();
    return inner_.choose(context, log);
}

} // namespace sg::ui
