// The VLM agent's options, declared once (agent/vlm_settings.h): each row sets its own field, bad values
// are refused with the messages the command line has always given, options override the profile, and
// config.json's "vlm" object is byte for byte what earlier runs wrote (--resume compares it).
#include "agent/vlm_settings.h"
#include "error_of.h"
#include "pipeline/profile.h"
#include "release_clone_fixture.h"
#include "vlm/response_cache.h"

#include <catch2/catch.hpp>

#include <map>
#include <set>

using namespace sg;
using sgtest::error_of;

namespace {

using Given = std::map<std::string, GivenValues>;

// The rows applied to a default config (after the profile, when given one), as the command line does.
VlmAgentConfig applied(const Given& given, const Profile* profile = nullptr,
                       const std::shared_ptr<const ReleaseTexts>& texts = nullptr) {
    VlmAgentConfig c;
    if (profile) apply_profile(*profile, texts, c);
    apply_vlm_settings(c, [&](const VlmSetting& s) {
        const auto it = given.find(s.option);
        return it == given.end() ? GivenValues{} : it->second;
    });
    return c;
}

// A value for every option and what it must do to the config; the base (model "m") does not do it.
struct Sample {
    GivenValues values;
    bool (*sets)(const VlmAgentConfig&);
};

const std::map<std::string, Sample>& samples() {
    using C = VlmAgentConfig;
    static const std::map<std::string, Sample> s = {
        {"vlm-url",
         {{"http://a:1/v1", "http://b:2/v1"},
          [](const C& c) {
              return c.chat.base_url == "http://a:1/v1" &&
                     c.chat.replica_urls == std::vector<std::string>{"http://b:2/v1"};
          }}},
        {"endpoint-limit", {{"3"}, [](const C& c) { return c.chat.endpoint_limit == 3; }}},
        {"model", {{"other"}, [](const C& c) { return c.chat.model == "other"; }}},
        {"api-key-env", {{"MY_KEY"}, [](const C& c) { return c.chat.api_key_env == "MY_KEY"; }}},
        {"allow-insecure-key", {{""}, [](const C& c) { return c.chat.allow_insecure_key; }}},
        {"temperature", {{"0.7"}, [](const C& c) { return c.chat.temperature == 0.7; }}},
        {"max-tokens",
         {{"100"}, [](const C& c) { return c.chat.max_tokens == 100 && c.retry_max_tokens == 400; }}},
        {"max-tokens-retry", {{"7"}, [](const C& c) { return c.retry_max_tokens == 7; }}},
        {"extra-body",
         {{R"({"top_p": 0.5})"},
          [](const C& c) {
              return c.chat.extra_params == nlohmann::json{{"top_p", 0.5}};
          }}},
        {"seed", {{"5"}, [](const C& c) { return c.chat.seed == 5; }}},
        {"timeout", {{"2.5"}, [](const C& c) { return c.chat.request_timeout_ms == 2500; }}},
        {"retries", {{"2"}, [](const C& c) { return c.chat.max_attempts == 2; }}},
        {"max-response-mb", {{"2"}, [](const C& c) { return c.chat.max_response_bytes == size_t(2) << 20; }}},
        {"cache", {{"/tmp/sg-cache"}, [](const C& c) { return c.cache_dir == "/tmp/sg-cache"; }}},
        {"no-cache",
         {{""}, [](const C& c) { return c.cache_mode == CacheMode::Off && c.cache_dir.empty(); }}},
        {"replay", {{""}, [](const C& c) { return c.cache_mode == CacheMode::Replay; }}},
        {"image-format", {{"jpeg"}, [](const C& c) { return c.image.format == ImageFormat::Jpeg; }}},
        {"image-max-side", {{"256"}, [](const C& c) { return c.image.max_side == 256; }}},
        {"prompts", {{"/some/prompts"}, [](const C& c) { return c.prompts_dir == "/some/prompts"; }}},
        {"corrective-turns", {{"3"}, [](const C& c) { return c.corrective_turns == 3; }}},
    };
    return s;
}

const Given kBase = {{"model", {"m"}}};

} // namespace

TEST_CASE("vlm settings: every option row sets its own field of the config", "[vlm][agent][cli]") {
    std::set<std::string> rows, sampled;
    for (const VlmSetting& s : vlm_settings())
        rows.insert(s.option);
    for (const auto& [option, sample] : samples())
        sampled.insert(option);
    CHECK(rows == sampled); // a new row needs its sample here

    const VlmAgentConfig base = applied(kBase);
    for (const VlmSetting& s : vlm_settings()) {
        INFO("--" << s.option);
        const auto it = samples().find(s.option);
        if (it == samples().end()) continue;
        REQUIRE(s.apply);
        REQUIRE(s.get);
        CHECK_FALSE(it->second.sets(base));
        Given given = kBase;
        given[s.option] = it->second.values;
        const VlmAgentConfig set = applied(given);
        CHECK(it->second.sets(set));
        CHECK(s.get(set) != s.get(base)); // Python's property shows what the row set
    }
}

TEST_CASE("vlm settings: every row has its own Python keyword, spelt as Python spells names",
          "[vlm][agent][python]") {
    std::set<std::string> keywords;
    for (const VlmSetting& s : vlm_settings()) {
        INFO("--" << s.option);
        CHECK_FALSE(s.keyword.empty());
        CHECK(s.keyword.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string::npos);
        CHECK(keywords.insert(s.keyword).second);
    }
    // Python's own keywords, which no row may take.
    CHECK_FALSE(keywords.count("transcript"));
    CHECK_FALSE(keywords.count("cache_mode"));
}

TEST_CASE("vlm settings: applied by keyword, an error names the keyword with the command line's words",
          "[vlm][agent][python]") {
    const auto error = [](NamedBy named, const std::string& option, const std::string& value) {
        return error_of([&] {
            VlmAgentConfig c;
            apply_vlm_settings(
                c,
                [&](const VlmSetting& s) {
                    if (s.option == option) return GivenValues{value};
                    return s.option == "model" ? GivenValues{"m"} : GivenValues{};
                },
                named);
        });
    };
    CHECK(error(NamedBy::Keyword, "timeout", "-1") ==
          "timeout_s: expected a number from 0.001 to 86400 seconds, got -1");
    CHECK(error(NamedBy::Option, "timeout", "-1") ==
          "--timeout: expected a number from 0.001 to 86400 seconds, got -1");
    CHECK(error(NamedBy::Keyword, "max-tokens-retry", "-1") ==
          "max_tokens_retry: expected a whole number from 0 to 40000000 tokens (0: no retry), got -1");
    CHECK(error(NamedBy::Keyword, "extra-body", "[1]") ==
          "extra_body: expected a JSON object, e.g. {\"top_p\": 0.9}");
    CHECK(error(NamedBy::Keyword, "model", "") ==
          "model: the vlm agent needs a model name (e.g. Qwen2-VL-72B-Instruct)");
}

TEST_CASE("vlm settings: what an absent option leaves, and the rows that depend on others",
          "[vlm][agent][cli]") {
    const VlmAgentConfig defaults;
    const VlmAgentConfig c = applied(kBase);
    CHECK(c.chat.base_url == defaults.chat.base_url);
    CHECK(c.chat.replica_urls.empty());
    CHECK(c.chat.temperature == defaults.chat.temperature);
    CHECK(c.retry_max_tokens == 4 * defaults.chat.max_tokens);
    CHECK(c.cache_mode == CacheMode::Normal);
    CHECK(c.cache_dir == default_cache_dir());
    CHECK_FALSE(c.chat.seed);

    CHECK_FALSE(applied({{"model", {"m"}}, {"temperature", {"none"}}}).chat.temperature);
    // The last value counts, except for --vlm-url, where every one is an endpoint.
    CHECK(applied({{"model", {"a", "b"}}}).chat.model == "b");
    // --no-cache wins over --replay, and leaves no cache folder even when --cache names one.
    const auto off = applied({{"model", {"m"}}, {"replay", {""}}, {"no-cache", {""}}, {"cache", {"/x"}}});
    CHECK(off.cache_mode == CacheMode::Off);
    CHECK(off.cache_dir.empty());
    const auto replay = applied({{"model", {"m"}}, {"replay", {""}}, {"cache", {"/x"}}});
    CHECK(replay.cache_mode == CacheMode::Replay);
    CHECK(replay.cache_dir == "/x");
}

TEST_CASE("vlm settings: bad values are refused with the option named, as the command line always said",
          "[vlm][agent][cli]") {
    const auto error = [](const std::string& option, const std::string& value) {
        Given given = kBase;
        given[option] = {value};
        return error_of([&] { (void)applied(given); });
    };
    CHECK(error_of([] { (void)applied({}); }) ==
          "--model: the vlm agent needs a model name (e.g. Qwen2-VL-72B-Instruct)");
    CHECK(error("model", "") == "--model: the vlm agent needs a model name (e.g. Qwen2-VL-72B-Instruct)");
    CHECK(error("max-tokens", "-1") ==
          "--max-tokens: expected a whole number from 0 to 10000000 tokens (0: the server decides), got -1");
    CHECK(error("max-tokens", "1.5") == "--max-tokens: expected a whole number, got 1.5");
    CHECK(
        error("max-tokens", "1e20") ==
        "--max-tokens: expected a whole number from 0 to 10000000 tokens (0: the server decides), got 1e+20");
    CHECK(error("max-tokens-retry", "-1") ==
          "--max-tokens-retry: expected a whole number from 0 to 40000000 tokens (0: no retry), got -1");
    CHECK(error("endpoint-limit", "-1") ==
          "--endpoint-limit: expected a whole number from 0 to 100000 requests (0: no limit), got -1");
    CHECK(error("temperature", "hot") == "--temperature: expected a number, got 'hot'");
    CHECK(error("temperature", "nan") == "--temperature: expected a finite number, got 'nan'");
    CHECK(error("extra-body", "[1]") == "--extra-body: expected a JSON object, e.g. {\"top_p\": 0.9}");
    CHECK(error("extra-body", "nope") ==
          "--extra-body: not valid JSON (quote it for the shell: '{\"top_p\": 0.9}')");
    CHECK(error("seed", "x") == "--seed: expected a number, got 'x'");
    CHECK(error("timeout", "x") == "--timeout: expected a number, got 'x'");
    // 0 would mean no timeout to libcurl, a negative one an error on every request.
    CHECK(error("timeout", "0") == "--timeout: expected a number from 0.001 to 86400 seconds, got 0");
    CHECK(error("timeout", "-5") == "--timeout: expected a number from 0.001 to 86400 seconds, got -5");
    CHECK(error("timeout", "1e300") ==
          "--timeout: expected a number from 0.001 to 86400 seconds, got 1e+300");
    CHECK(error("retries", "1.5") == "--retries: expected a whole number, got 1.5");
    CHECK(error("retries", "0") == "--retries: expected a whole number from 1 to 100 attempts, got 0");
    CHECK(error("max-response-mb", "0") == "--max-response-mb: expected a size in MB between 0 and 4096");
    CHECK(error("max-response-mb", "5000") == "--max-response-mb: expected a size in MB between 0 and 4096");
    CHECK(error("image-format", "gif") == "--image-format: expected png or jpeg, got 'gif'");
    CHECK(error("image-max-side", "x") == "--image-max-side: expected a number, got 'x'");
    CHECK(error("corrective-turns", "x") == "--corrective-turns: expected a number, got 'x'");

    sgtest::TempDir dir("vlm-settings-extra");
    const auto list = dir.path() / "list.json";
    sgtest::write_text(list, "[1, 2]");
    const std::string at = std::string("@").append(list.string()); // not "@" + s: GCC 12's -Wrestrict
    CHECK(error("extra-body", at) ==
          "--extra-body " + at + ": expected a JSON object, e.g. {\"top_p\": 0.9}");
}

TEST_CASE("vlm settings: options override the profile, and what they leave is the profile's",
          "[vlm][agent][profile]") {
    sgtest::TempDir dir("vlm-settings-release");
    sgtest::write_fake_release(dir.path());
    const auto texts = std::make_shared<const ReleaseTexts>(load_release_texts(dir.path()));
    const Profile& release = find_profile("release");
    const VlmAgentConfig kept = applied(kBase, &release, texts);
    CHECK_FALSE(kept.chat.temperature);
    CHECK(kept.chat.max_tokens == 0);
    CHECK(kept.retry_max_tokens == 0);
    CHECK(kept.corrective_turns == 0);
    const VlmAgentConfig over = applied(
        {{"model", {"m"}}, {"temperature", {"0.5"}}, {"max-tokens", {"64"}}, {"corrective-turns", {"2"}}},
        &release, texts);
    CHECK(over.chat.temperature == 0.5);
    CHECK(over.chat.max_tokens == 64);
    CHECK(over.retry_max_tokens == 256);
    CHECK(over.corrective_turns == 2);
    CHECK(over.answer_rule == AnswerRule::ReleaseAnyId); // no option sets it

    REQUIRE(over.choose_template);
    const nlohmann::json j = vlm_config_json(over);
    CHECK(j["answer_rule"] == "release: any id");
    CHECK(j["prompts"] == over.choose_template->origin()); // the clone's file, not data/prompts
    CHECK(j["prompts"] != "data/prompts");
    CHECK(j["temperature"] == 0.5);
}

// Written by `seeground eval` before the options became rows (33790eb), for the options in each case:
// an old run folder must still resume.
TEST_CASE("vlm settings: config.json's vlm object is byte for byte what earlier runs wrote",
          "[vlm][agent][cli][resume]") {
    const Given defaults = {{"model", {"m"}}, {"vlm-url", {"http://127.0.0.1:9/v1"}}, {"no-cache", {""}}};
    CHECK(vlm_config_json(applied(defaults)).dump(2) == R"({
  "answer_rule": "marked ids",
  "base_url": "http://127.0.0.1:9/v1",
  "corrective_turns": 1,
  "extra_body": {},
  "image_format": "png",
  "image_max_side": 0,
  "max_tokens": 512,
  "max_tokens_retry": 2048,
  "model": "m",
  "prompts": "data/prompts",
  "seed": null,
  "temperature": 0.0
})");

    Given all = defaults;
    all["temperature"] = {"0.7"};
    all["max-tokens"] = {"100"};
    all["seed"] = {"3"};
    all["image-format"] = {"jpeg"};
    all["image-max-side"] = {"256"};
    all["corrective-turns"] = {"2"};
    all["prompts"] = {"data/prompts"};
    all["extra-body"] = {R"({"top_p": 0.9, "api_key": "x", "nested": {"auth_token": 1}})"};
    // Not recorded: they change where and how requests go, never the answers.
    all["endpoint-limit"] = {"3"};
    all["timeout"] = {"7"};
    all["retries"] = {"2"};
    all["max-response-mb"] = {"2"};
    all["api-key-env"] = {"OTHER"};
    CHECK(vlm_config_json(applied(all)).dump(2) == R"({
  "answer_rule": "marked ids",
  "base_url": "http://127.0.0.1:9/v1",
  "corrective_turns": 2,
  "extra_body": {
    "api_key": "[redacted]",
    "nested": {
      "auth_token": "[redacted]"
    },
    "top_p": 0.9
  },
  "image_format": "jpeg",
  "image_max_side": 256,
  "max_tokens": 100,
  "max_tokens_retry": 400,
  "model": "m",
  "prompts": "data/prompts",
  "seed": 3,
  "temperature": 0.7
})");

    Given none = defaults;
    none["temperature"] = {"none"};
    none["max-tokens"] = {"0"};
    none["max-tokens-retry"] = {"0"};
    CHECK(
        vlm_config_json(applied(none)).dump() ==
        R"({"answer_rule":"marked ids","base_url":"http://127.0.0.1:9/v1","corrective_turns":1,"extra_body":{},)"
        R"("image_format":"png","image_max_side":0,"max_tokens":0,"max_tokens_retry":0,"model":"m",)"
        R"("prompts":"data/prompts","seed":null,"temperature":null})");
}
