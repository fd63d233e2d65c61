"""The VLM agent from Python, against a fake OpenAI-compatible server on 127.0.0.1 (a Python thread:
it can only answer because the engine releases the GIL while it waits)."""
import json
import re
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import pytest

from chat_reply import send_chat_completion
from conftest import BEDROOM, SCENES_DIR


class FakeVlm(BaseHTTPRequestHandler):
    requests = []
    lock = threading.Lock()
    in_flight = most_in_flight = 0

    def do_POST(self):
        body = self.rfile.read(int(self.headers["Content-Length"])).decode()
        with FakeVlm.lock:
            FakeVlm.requests.append(body)
            FakeVlm.in_flight += 1
            FakeVlm.most_in_flight = max(FakeVlm.most_in_flight, FakeVlm.in_flight)
        time.sleep(0.01)  # long enough for concurrent requests to overlap
        with FakeVlm.lock:
            FakeVlm.in_flight -= 1
        if "image_url" not in body:
            text = '{"Target": "lamp", "Anchor": "wardrobe"}'
        else:
            m = re.search(r"Marked object ids: (\d+)", body)
            text = f"Predicted ID: {m.group(1)}" if m else "no idea"
        send_chat_completion(self, text, "test-vl", prompt_tokens=11, completion_tokens=7)

    def log_message(self, *args):
        pass


@pytest.fixture()
def vlm_url():
    server = ThreadingHTTPServer(("127.0.0.1", 0), FakeVlm)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    FakeVlm.requests = []
    FakeVlm.most_in_flight = 0
    yield f"http://127.0.0.1:{server.server_port}/v1"
    server.shutdown()
    server.server_close()


@pytest.fixture()
def vlm(sg, vlm_url):
    return sg.VlmConfig(model="test-vl", base_url=vlm_url, cache_mode="off")


def test_ground_with_a_vlm(sg, bedroom, vlm):
    t = sg.ground(bedroom, "the lamp closest to the wardrobe", agent=vlm, size=256)
    assert t.agent == "vlm:test-vl"
    assert t.parse.target == "lamp"
    assert [e.stage for e in t.exchanges][:2] == ["parse", "choose"]
    assert t.predicted_id is not None and t.predicted_id in {m.id for m in t.markers}, t.error
    assert len(FakeVlm.requests) >= 2


def test_evaluate_with_a_vlm(sg, vlm):
    r = sg.evaluate(f"{BEDROOM}/queries.jsonl", SCENES_DIR, SCENES_DIR, agent=vlm, jobs=2, limit=4, size=128)
    assert len(r.records) == 4 and r.errors == 0, [x["error"] for x in r.records]
    assert len(FakeVlm.requests) >= 8
    assert r.summary["usage"]["requests"] >= 8


def test_a_vlm_needs_a_model_and_an_image(sg, bedroom, vlm):
    with pytest.raises(ValueError, match="model"):
        sg.ground(bedroom, "the bed", agent=sg.VlmConfig(model=""))
    with pytest.raises(ValueError, match="render"):
        sg.ground(bedroom, "the bed", agent=vlm, render=False)


def test_the_generation_keywords_reach_the_request(sg, bedroom, vlm_url):
    agent = sg.VlmConfig(model="test-vl", base_url=vlm_url, no_cache=True, max_tokens=64, temperature=0.25,
                         seed=9, extra_body={"top_p": 0.5}, image_format="jpeg")
    t = sg.ground(bedroom, "the lamp closest to the wardrobe", agent=agent, size=128)
    assert t.predicted_id is not None, t.error
    bodies = [json.loads(b) for b in FakeVlm.requests]
    assert bodies and all(b["model"] == "test-vl" and b["max_tokens"] == 64 and b["temperature"] == 0.25
                          and b["seed"] == 9 and b["top_p"] == 0.5 for b in bodies)
    assert "data:image/jpeg;base64," in FakeVlm.requests[-1]


def test_endpoint_limit_caps_the_requests_in_flight(sg, vlm_url):
    agent = sg.VlmConfig(model="test-vl", base_url=vlm_url, no_cache=True, endpoint_limit=1)
    r = sg.evaluate(f"{BEDROOM}/queries.jsonl", SCENES_DIR, SCENES_DIR, agent=agent, jobs=4, limit=4, size=96)
    assert r.errors == 0 and len(FakeVlm.requests) >= 8
    assert FakeVlm.most_in_flight == 1
