#include "eval/merge.h"

#include "eval/record_check.h"
#include "eval/report.h"
#include "eval/runner.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/json_file.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>

namespace sg {

namespace {
struct Part {
    std::filesystem::path dir;
    nlohmann::json config, summary;
    std::vector<nlohmann::json> records;
    int shard_index = 0, shard_count = 0; // 0: not a shard
};

Part read_part(const std::filesystem::path& dir) {
    Part p;
    p.dir = dir;
    const std::string ctx = "merge: " + dir.string();
    if (!std::filesystem::is_directory(dir)) throw Error(ctx, "not a folder");
    if (!std::filesystem::exists(dir / "config.json"))
        throw Error(ctx, "no config.json: not the --out folder of a `seeground eval`");
    if (!std::filesystem::exists(dir / "summary.json"))
        throw Error(ctx, "no summary.json: that part has not finished; run it again with --resume");
    p.config = read_json_file(dir / "config.json");
    p.summary = read_json_file(dir / "summary.json");
    p.records = read_result_records(dir / "results.jsonl");
    if (auto it = p.config.find("shard"); it != p.config.end()) {
        const Shard s = parse_shard(it->get<std::string>());
        p.shard_index = s.index, p.shard_count = s.count;
        p.config.erase("shard");
    }
    return p;
}

std::string differing_keys(const nlohmann::json& a, const nlohmann::json& b) {
    std::string out;
    for (const auto& [k, v] : a.items())
        if (!b.contains(k) || b[k] != v) out += (out.empty() ? "" : ", ") + k;
    for (const auto& [k, v] : b.items())
        if (!a.contains(k)) out += (out.empty() ? "" : ", ") + k;
    return out;
}

void check_shards(const std::vector<Part>& parts) {
    const int n = parts.front().shard_count;
    std::set<int> seen;
    for (const auto& p : parts) {
        if (p.shard_count != n)
            throw Error("merge: " + p.dir.string(), n == 0 || p.shard_count == 0
                                                        ? "mixes sharded and unsharded runs"
                                                        : "is a part of " + std::to_string(p.shard_count) +
                                                              ", the first part of " + std::to_string(n));
        if (n > 0 && !seen.insert(p.shard_index).second)
            throw Error("merge: " + p.dir.string(),
                        "shard " + std::to_string(p.shard_index) + "/" + std::to_string(n) + " given twice");
    }
    std::string missing;
    for (int k = 1; k <= n; ++k)
        if (!seen.count(k))
            missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(n);
    if (!missing.empty()) throw Error("merge", "missing shard(s) " + missing);
}

void append_file(const std::filesystem::path& from, const std::filesystem::path& to) {
    if (!std::filesystem::exists(from)) return;
    std::ifstream in(from, std::ios::binary);
    std::ofstream out(to, std::ios::binary | std::ios::app);
    out << in.rdbuf();
    if (!out) throw Error(to.string(), "cannot append " + from.string());
}

void copy_tree(const std::filesystem::path& from, const std::filesystem::path& to) {
    if (!std::filesystem::is_directory(from)) return;
    std::filesystem::create_directories(to);
    // Images are named by their hash and templates are equal (the configs agree): keep what is there.
    std::filesystem::copy(
        from, to, std::filesystem::copy_options::recursive | std::filesystem::copy_options::skip_existing);
}
} // namespace

std::vector<nlohmann::json> read_result_records(const std::filesystem::path& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw Error(path.string(), "cannot read");
    std::vector<nlohmann::json> records;
    std::map<std::string, size_t> slot;
    std::string line;
    for (size_t n = 1; std::getline(f, line); ++n) {
        if (line.empty()) continue;
        nlohmann::json j = try_parse_json(line);
        if (j.is_discarded() || !j.is_object() || !j.contains("id") || !j["id"].is_string())
            throw Error(path.string() + ":" + std::to_string(n),
                        "not a result record; resume that part (--resume) to repair it");
        check_result_record(j, path.string() + ":" + std::to_string(n));
        const std::string id = j["id"].get<std::string>();
        if (auto it = slot.find(id); it != slot.end())
            records[it->second] = std::move(j);
        else
            slot[id] = records.size(), records.push_back(std::move(j));
    }
    return records;
}

MergeOutcome merge_runs(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out) {
    if (dirs.empty()) throw Error("merge", "no part folders given");
    std::vector<Part> parts;
    for (const auto& d : dirs) {
        if (std::filesystem::exists(out) && std::filesystem::exists(d) && std::filesystem::equivalent(d, out))
            throw Error("merge: " + d.string(), "is also the output folder");
        parts.push_back(read_part(d));
    }
    for (const auto& p : parts)
        if (const auto diff = differing_keys(parts.front().config, p.config); !diff.empty())
            throw Error("merge: " + p.dir.string(),
                        "its configuration differs from " + parts.front().dir.string() + "'s (" + diff + ")");
    check_shards(parts);
    std::stable_sort(parts.begin(), parts.end(),
                     [](const Part& a, const Part& b) { return a.shard_index < b.shard_index; });

    std::map<std::string, std::string> owner;
    for (const auto& p : parts)
        for (const auto& r : p.records) {
            const auto [it, fresh] = owner.emplace(r["id"].get<std::string>(), p.dir.string());
            if (!fresh)
                throw Error("merge",
                            "query id '" + it->first + "' is in " + it->second + " and in " + p.dir.string());
        }

    const auto results = out / "results.jsonl";
    std::error_code ec;
    if (std::filesystem::exists(results) && std::filesystem::file_size(results, ec) > 0)
        throw Error(results.string(), "already holds results; merge into an empty folder");
    std::filesystem::create_directories(out);
    std::filesystem::remove(out / "transcript.jsonl", ec);

    ReportInput in;
    const nlohmann::json& config = parts.front().config;
    in.config = config;
    in.nr3d_match = config.value("match", std::string("id")) == "iou" ? Nr3dMatch::ByIou : Nr3dMatch::ById;
    std::set<std::string> seen_problems;
    std::string lines;
    for (const auto& p : parts) {
        for (const auto& r : p.records) {
            lines += r.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
            in.records.push_back(r);
        }
        // Every part reports the query file's problems; an unsplit run reports them once.
        for (const auto& problem : p.summary.value("problems", nlohmann::json::array()))
            if (problem.is_string() && seen_problems.insert(problem.get<std::string>()).second)
                in.problems.push_back(problem.get<std::string>());
        in.total_queries += p.summary["queries"].value("total", size_t(0));
        in.wall_s = std::max(in.wall_s, p.summary.value("wall_s", 0.0)); // the parts ran side by side
        in.stopped = in.stopped || p.summary.value("stopped", false);
        append_file(p.dir / "transcript.jsonl", out / "transcript.jsonl");
        copy_tree(p.dir / "images", out / "images");
        copy_tree(p.dir / "prompts", out / "prompts");
    }
    write_file_atomic_shared(out / "config.json", config.dump(2) + "\n");
    write_file_atomic_shared(results, lines);
    MergeOutcome outcome;
    outcome.parts = parts.size();
    outcome.records = in.records.size();
    outcome.summary = summarize(in);
    write_report(outcome.summary, out, eval_report_title(config.value("variant", std::string())));
    return outcome;
}

} // namespace sg
