"""seeground.VlmConfig is made from the rows that make `seeground --agent vlm`'s options: every keyword
lands in the config, the defaults are the command line's, and a bad value gets the command line's
message with the keyword named."""
import re
import subprocess

import pytest

from conftest import BEDROOM, SEEGROUND_EXE

# A value for every keyword and what its property then holds; the default config does not hold it.
SAMPLES = {
    "base_url": ("http://a:1/v1", "http://a:1/v1"),
    "endpoint_limit": (3, 3),
    "model": ("other", "other"),
    "api_key_env": ("MY_KEY", "MY_KEY"),
    "allow_insecure_key": (True, True),
    "temperature": (0.7, 0.7),
    "max_tokens": (100, 100),
    "max_tokens_retry": (7, 7),
    "extra_body": ({"top_p": 0.5}, {"top_p": 0.5}),
    "seed": (5, 5),
    "timeout_s": (2.5, 2.5),
    "retries": (2, 2),
    "max_response_mb": (2, 2.0),
    "cache": ("/tmp/sg-cache", "/tmp/sg-cache"),
    "no_cache": (True, True),
    "replay": (True, True),
    "image_format": ("jpeg", "jpeg"),
    "image_max_side": (256, 256),
    "prompts": ("/some/prompts", "/some/prompts"),
    "corrective_turns": (3, 3),
    "transcript": ("/tmp/sg-transcript.jsonl", "/tmp/sg-transcript.jsonl"),
    "cache_mode": ("replay", "replay"),
}


def documented_keywords(sg):
    return re.findall(r"^    (\w+): ", sg.VlmConfig.__doc__, re.M)


def test_every_keyword_is_documented_and_sampled(sg):
    assert sorted(documented_keywords(sg)) == sorted(SAMPLES)  # a new row needs its sample here


@pytest.mark.parametrize("keyword", sorted(SAMPLES))
def test_every_keyword_lands_in_the_config(sg, keyword):
    value, held = SAMPLES[keyword]
    assert getattr(sg.VlmConfig(model="m"), keyword) != held
    c = sg.VlmConfig(**{"model": "m", keyword: value})
    assert getattr(c, keyword) == held
    if keyword != "cache_mode":  # its replay=True is what repr shows
        assert f"{keyword}=" in repr(c)


def test_the_defaults_are_the_ones_python_always_had(sg):
    c = sg.VlmConfig(model="m")
    assert (c.base_url, c.api_key_env, c.temperature, c.max_tokens, c.seed) == (
        "http://127.0.0.1:8000/v1", "SEEGROUND_API_KEY", 0.0, 512, None)
    assert (c.timeout_s, c.retries, c.image_format, c.image_max_side) == (120.0, 4, "png", 0)
    assert (c.corrective_turns, c.endpoint_limit, c.cache_mode, c.transcript) == (1, 0, "normal", "")
    assert c.max_tokens_retry == 4 * c.max_tokens  # as on the command line: it follows the budget
    assert sg.VlmConfig(model="m", max_tokens=100).max_tokens_retry == 400
    assert repr(c) == "VlmConfig(model='m')"


def test_none_is_the_default_and_none_text_leaves_the_temperature_out(sg):
    assert sg.VlmConfig(model="m", seed=None, timeout_s=None).timeout_s == 120.0
    assert sg.VlmConfig(model="m", temperature="none").temperature is None


def test_cache_mode_is_the_older_spelling_of_no_cache_and_replay(sg):
    off = sg.VlmConfig(model="m", cache_mode="off")
    assert off.no_cache and off.cache == "" and off.cache_mode == "off"
    assert sg.VlmConfig(model="m", cache_mode="replay").replay
    # As on the command line, no cache wins over replay.
    assert sg.VlmConfig(model="m", cache_mode="replay", no_cache=True).cache_mode == "off"


def test_extra_body_secrets_stay_out_of_repr(sg):
    c = sg.VlmConfig(model="m", extra_body={"top_p": 0.9, "api_key": "sk-SENTINEL"})
    assert "sk-SENTINEL" not in repr(c) and c.extra_body["top_p"] == 0.9


@pytest.mark.parametrize("keyword,value,message", [
    ("timeout_s", -1, "expected a number from 0.001 to 86400 seconds, got -1"),
    ("timeout_s", 0, "expected a number from 0.001 to 86400 seconds, got 0"),
    ("retries", 0, "expected a whole number from 1 to 100 attempts, got 0"),
    ("image_format", "gif", "expected png or jpeg, got 'gif'"),
    ("max_tokens", -1, "expected a whole number from 0 to 10000000 tokens (0: the server decides), got -1"),
    ("max_tokens", 1.5, "expected a whole number, got 1.5"),
    ("max_tokens_retry", -1, "expected a whole number from 0 to 40000000 tokens (0: no retry), got -1"),
    ("endpoint_limit", -1, "expected a whole number from 0 to 100000 requests (0: no limit), got -1"),
    ("temperature", float("nan"), "expected a finite number, got 'nan'"),
    ("extra_body", "[1]", 'expected a JSON object, e.g. {"top_p": 0.9}'),
    ("max_response_mb", 0, "expected a size in MB between 0 and 4096"),
    ("seed", 2**40, "expected a whole number from 0 to 2147483647"),
    ("model", "", "the vlm agent needs a model name"),
    ("cache_mode", "sometimes", "expected 'normal', 'off' or 'replay', got 'sometimes'"),
])
def test_a_bad_value_is_a_value_error_naming_the_keyword(sg, keyword, value, message):
    with pytest.raises(ValueError) as e:
        sg.VlmConfig(**{"model": "m", keyword: value})
    assert str(e.value).startswith(f"{keyword}: ") and message in str(e.value)


@pytest.mark.parametrize("option,keyword,value", [
    ("timeout", "timeout_s", -1), ("retries", "retries", 0), ("image-format", "image_format", "gif"),
    ("max-tokens", "max_tokens", 1.5), ("max-response-mb", "max_response_mb", 5000),
])
def test_python_and_the_command_line_give_the_same_message(sg, option, keyword, value):
    with pytest.raises(ValueError) as e:
        sg.VlmConfig(**{"model": "m", keyword: value})
    r = subprocess.run([SEEGROUND_EXE, "ground", BEDROOM, "the bed", "--agent", "vlm", "--model", "m",
                        "--no-cache", f"--{option}", str(value)], capture_output=True, text=True, timeout=120)
    assert r.returncode != 0
    cli = re.search(rf"--{option}: (.*)", r.stderr + r.stdout)
    assert cli, r.stderr
    assert str(e.value) == f"{keyword}: {cli.group(1).strip()}"


def test_a_value_of_the_wrong_type_or_an_unknown_keyword_is_a_type_error(sg):
    for bad in ({"no_cache": 1}, {"max_tokens": True}, {"base_url": ["http://a/v1"]}, {"transcript": 3},
                {"timeout": 5}):
        with pytest.raises(TypeError, match=next(iter(bad))):
            sg.VlmConfig(model="m", **bad)
    with pytest.raises(TypeError):
        sg.VlmConfig("m")  # keywords only
