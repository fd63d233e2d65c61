#include "results/tags.h"

#include "util/error.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <unistd.h>

namespace sg::ui {

const char* to_string(ErrorTag tag) {
    switch (tag) {
    case ErrorTag::Rel:
        return "Rel";
    case ErrorTag::Cls:
        return "Cls";
    case ErrorTag::View:
        return "View";
    case ErrorTag::Loc:
        return "Loc";
    }
    return "?";
}

const char* describe(ErrorTag tag) {
    switch (tag) {
    case ErrorTag::Rel:
        return "relation misread: right class, wrong instance for the spatial relation";
    case ErrorTag::Cls:
        return "wrong class or attribute: the answer is not the kind of object the query describes "
               "(label, colour, shape)";
    case ErrorTag::View:
        return "viewpoint: the target is hidden, cut off or the view flips left/right";
    case ErrorTag::Loc:
        return "localisation: the detected box is off (IoU too low) though the object is right";
    }
    return "";
}

std::optional<ErrorTag> parse_error_tag(const std::string& name) {
    for (ErrorTag t : kAllTags)
        if (name == to_string(t)) return t;
    return std::nullopt;
}

std::filesystem::path tags_path_for(const std::filesystem::path& results) {
    return results.string() + ".tags.json";
}

TagStore::TagStore(std::filesystem::path path) : path_(std::move(path)) {
    std::ifstream in(path_);
    if (!in) return;
    try {
        const auto j = nlohmann::json::parse(in);
        for (const auto& [id, name] : j.at("tags").items()) {
            const auto tag = parse_error_tag(name.get<std::string>());
            if (!tag) throw Error("tags." + id, "unknown tag '" + name.get<std::string>() + "'");
            tags_[id] = *tag;
        }
    } catch (const nlohmann::json::exception& e) {
        throw Error(path_.string(), std::string("not a tags file: ") + e.what());
    } catch (const Error& e) {
        throw e.within(path_.string());
    }
}

std::optional<ErrorTag> TagStore::get(const std::string& query_id) const {
    const auto it = tags_.find(query_id);
    return it == tags_.end() ? std::nullopt : std::optional<ErrorTag>(it->second);
}

void TagStore::set(const std::string& query_id, std::optional<ErrorTag> tag) {
    if (tag)
        tags_[query_id] = *tag;
    else
        tags_.erase(query_id);
    save();
}

void TagStore::save() const {
    if (path_.empty()) return;
    nlohmann::json j = {{"version", 1}, {"tags", nlohmann::json::object()}};
    for (const auto& [id, tag] : tags_)
        j["tags"][id] = to_string(tag);
    // Written beside the target and renamed over it: a reader never sees half a file.
    const auto tmp = path_.string() + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(tmp, std::ios::trunc);
        if (!out) throw Error(path_.string(), "cannot write the tags file");
        out << j.dump(2) << '\n';
        if (!out.flush()) throw Error(path_.string(), "cannot write the tags file");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path_, ec);
    if (ec) throw Error(path_.string(), "cannot replace the tags file: " + ec.message());
}

} // namespace sg::ui
