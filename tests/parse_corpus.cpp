#include "parse_corpus.h"

#include "language/query_parser.h"
#include "scene/io.h"
#include "util/sha256.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <set>
#include <sstream>

namespace sg::test {

namespace fs = std::filesystem;

std::vector<CorpusQuery> read_corpus_queries(const fs::path& datasets, const std::string& dataset) {
    std::ifstream in(datasets / "queries" / (dataset + "_val_dev.jsonl"));
    std::vector<CorpusQuery> out;
    for (std::string line; std::getline(in, line);) {
        if (line.empty()) continue;
        const auto j = nlohmann::json::parse(line);
        out.push_back({j.at("id").get<std::string>(), j.at("utterance").get<std::string>(),
                       j.at("scene_id").get<std::string>()});
    }
    return out;
}

namespace {
// Keys equal to the default leave the corpus: the files stay a third of the size and read as what the
// parser found.
void drop_defaults(nlohmann::json& j, const nlohmann::json& defaults) {
    for (auto it = defaults.begin(); it != defaults.end(); ++it)
        if (j.contains(it.key()) && j[it.key()] == it.value()) j.erase(it.key());
}

std::string compact_parse(const QueryStructure& q) {
    static const nlohmann::json kDefaults = [] {
        QueryStructure d;
        d.relations.emplace_back();
        return d.to_json();
    }();
    nlohmann::json j = q.to_json();
    for (auto& r : j["relations"])
        drop_defaults(r, kDefaults["relations"][0]);
    drop_defaults(j["target"], kDefaults["target"]);
    drop_defaults(j["viewpoint"], kDefaults["viewpoint"]);
    for (const char* key : {"target", "viewpoint", "relations", "mentions", "target_reason"})
        if (j[key].empty()) j.erase(key);
    return j.dump();
}
} // namespace

std::vector<CorpusEntry> parse_corpus(const fs::path& datasets, const std::string& dataset,
                                      const std::vector<CorpusQuery>& queries) {
    std::map<std::string, std::vector<std::string>> labels_of;
    std::vector<CorpusEntry> out;
    out.reserve(queries.size());
    for (const auto& q : queries) {
        auto it = labels_of.find(q.scene_id);
        if (it == labels_of.end()) {
            std::vector<std::string> labels;
            std::set<std::string> seen;
            for (const auto& o : read_olt(datasets / "olt" / dataset / "gt" / (q.scene_id + ".json")))
                if (seen.insert(o.label).second) labels.push_back(o.label);
            it = labels_of.emplace(q.scene_id, std::move(labels)).first;
        }
        out.push_back(
            {q.id, utterance_hash(q.utterance), compact_parse(parse_query(q.utterance, it->second))});
    }
    return out;
}

std::string utterance_hash(const std::string& utterance) {
    return sha256_hex(utterance).substr(0, 10);
}

fs::path corpus_file(const std::string& dataset) {
    return fs::path(SG_SOURCE_DIR) / "tests" / "golden" / "parse_corpus" / (dataset + ".jsonl");
}

std::map<std::string, CorpusEntry> read_corpus(const fs::path& file) {
    std::map<std::string, CorpusEntry> out;
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
        if (line.empty()) continue;
        const auto j = nlohmann::json::parse(line);
        CorpusEntry e{j.at("id").get<std::string>(), j.at("utterance_sha256").get<std::string>(),
                      j.at("parse").dump()};
        out.emplace(e.id, std::move(e));
    }
    return out;
}

void write_corpus(const fs::path& file, const std::vector<CorpusEntry>& entries) {
    std::ostringstream text;
    for (const auto& e : entries)
        text << nlohmann::json{{"id", e.id},
                               {"utterance_sha256", e.utterance_hash},
                               {"parse", nlohmann::json::parse(e.parse)}}
                    .dump()
             << '\n';
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text.str();
}

std::string corpus_diff(const std::map<std::string, CorpusEntry>& golden,
                        const std::vector<CorpusEntry>& current, const std::vector<CorpusQuery>& queries,
                        size_t limit, size_t& changed) {
    std::ostringstream out;
    changed = 0;
    std::set<std::string> seen;
    for (size_t i = 0; i < current.size(); ++i) {
        const auto& e = current[i];
        seen.insert(e.id);
        const auto it = golden.find(e.id);
        std::string was;
        if (it == golden.end())
            was = "(not in the corpus)";
        else if (it->second.utterance_hash != e.utterance_hash)
            was = "(another utterance: the dataset changed)";
        else if (it->second.parse != e.parse)
            was = it->second.parse;
        else
            continue;
        if (++changed > limit) continue;
        out << e.id << ": " << queries[i].utterance << "\n  - " << was << "\n  + " << e.parse << "\n";
    }
    for (const auto& [id, entry] : golden)
        if (!seen.count(id) && ++changed <= limit) out << id << ": (no longer in the dataset)\n";
    return out.str();
}

} // namespace sg::test
