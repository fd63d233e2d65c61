// The resume property: for any stored run folder, `eval --resume` with the same settings is either
// refused with a message naming the field that differs, or ends with the records of an uninterrupted
// run. The folders are made from one finished run by the damage real folders see (a killed run's cut
// tail, lost or repeated lines, failed records, a garbage line, a hand-edited config.json), drawn from a
// seeded generator, several at once.
#include "cli_runner.h"
#include "eval_cli_fixture.h"
#include "vlm_test_server.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <random>
#include <sstream>

using namespace sg;
using namespace sgtest::eval_cli;
using Catch::Matchers::Contains;

namespace {
// A record as the property compares it: everything but the clock.
nlohmann::json comparable(nlohmann::json r) {
    for (const char* k : {"ms", "times_ms", "usage"})
        r.erase(k);
    return r;
}

std::map<std::string, nlohmann::json> final_records(const std::filesystem::path& file) {
    std::map<std::string, nlohmann::json> out; // the last line of an id wins, as the reader takes it
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
        const auto j = nlohmann::json::parse(line, nullptr, false);
        if (j.is_object() && j.contains("id")) out[j["id"].get<std::string>()] = comparable(j);
    }
    return out;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        out.push_back(line);
    return out;
}

std::string joined(const std::vector<std::string>& lines) {
    std::string out;
    for (const auto& l : lines)
        out += l + "\n";
    return out;
}

// The dotted paths of config.json's leaves.
void leaves(const nlohmann::json& j, const std::string& prefix, std::vector<std::string>& out) {
    if (j.is_object() && !j.empty()) {
        for (const auto& [k, v] : j.items())
            leaves(v, prefix.empty() ? k : prefix + "." + k, out);
        return;
    }
    out.push_back(prefix);
}

nlohmann::json::json_pointer pointer(const std::string& dotted) {
    std::string p;
    std::istringstream in(dotted);
    for (std::string part; std::getline(in, part, '.');)
        p += "/" + part;
    return nlohmann::json::json_pointer(p);
}
} // namespace

TEST_CASE("resume property: a stored folder resumes to the same records or is refused by field",
          "[cli][eval][resume]") {
    sgtest::TempDir dir("resume-property");
    const QuerySet set = shipped_queries(dir.path(), 6);
    const std::string args = "eval --queries " + quoted(set.queries) + " --olt " + quoted(set.olt);
    const auto whole = dir.path() / "whole";
    const auto first = test::run_cli(args + " --out " + quoted(whole));
    INFO(first.output);
    REQUIRE(first.exit_code == 0);
    const auto truth = final_records(whole / "results.jsonl");
    REQUIRE(truth.size() == set.count);
    const std::string results = sgtest::slurp(whole / "results.jsonl");
    const nlohmann::json config = read_json_file(whole / "config.json");
    std::vector<std::string> fields;
    leaves(config, "", fields);

    int refused = 0, resumed = 0;
    std::mt19937 rng(31);
    auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
    for (int trial = 0; trial < 14; ++trial) {
        const auto folder = dir.path() / ("trial" + std::to_string(trial));
        std::filesystem::copy(whole, folder, std::filesystem::copy_options::recursive);
        std::vector<std::string> lines = lines_of(results);
        std::string damage, changed_field;
        const int kinds = 1 + int(pick(3)); // one to three kinds of damage at once
        for (int k = 0; k < kinds; ++k) {
            switch (pick(6)) {
            case 0: // a killed run: the file cut mid-line
                if (!lines.empty()) {
                    const size_t at = pick(lines.size());
                    lines.resize(at + 1);
                    lines[at] = lines[at].substr(0, pick(lines[at].size()));
                    damage += " cut";
                }
                break;
            case 1: // lines lost
                if (!lines.empty()) lines.erase(lines.begin() + std::ptrdiff_t(pick(lines.size())));
                damage += " lost";
                break;
            case 2: // a line written twice
                if (!lines.empty()) lines.push_back(lines[pick(lines.size())]);
                damage += " repeated";
                break;
            case 3: // a query that failed (its requests did)
                if (!lines.empty()) {
                    const size_t at = pick(lines.size());
                    auto j = nlohmann::json::parse(lines[at], nullptr, false);
                    if (j.is_object()) {
                        j["failed"] = true;
                        j["predicted_id"] = nullptr;
                        lines[at] = j.dump();
                    }
                }
                damage += " failed";
                break;
            case 4: // garbage
                lines.insert(lines.begin() + std::ptrdiff_t(pick(lines.size() + 1)),
                             "{\"not\": \"a record\"");
                damage += " garbage";
                break;
            default: { // config.json edited by hand
                auto edited = read_json_file(folder / "config.json");
                changed_field = fields[pick(fields.size())];
                auto& leaf = edited[pointer(changed_field)];
                leaf = leaf.is_string() ? nlohmann::json(leaf.get<std::string>() + "-edited")
                                        : nlohmann::json("x");
                std::ofstream(folder / "config.json") << edited.dump(2);
                damage += " config:" + changed_field;
            }
            }
        }
        {
            std::ofstream f(folder / "results.jsonl", std::ios::binary | std::ios::trunc);
            const std::string text = joined(lines);
            // A cut line has no newline after it, as a killed run leaves it.
            f << (damage.find("cut") != std::string::npos ? text.substr(0, text.size() - 1) : text);
        }
        const auto r = test::run_cli(args + " --out " + quoted(folder) + " --resume");
        INFO("trial " << trial << ":" << damage << "\n" << r.output);
        if (!changed_field.empty()) {
            CHECK(r.exit_code == 1);
            CHECK_THAT(r.output, Contains("different configuration") && Contains(changed_field));
            ++refused;
            continue;
        }
        CHECK(r.exit_code == 0);
        CHECK(final_records(folder / "results.jsonl") == truth);
        ++resumed;
    }
    CHECK(refused > 0); // the draws covered both outcomes
    CHECK(resumed > 0);
}
