"""The VLM agent from Python, against a fake OpenAI-compatible server on 127.0.0.1 (a Python thread:
it can only answer because the engine releases the GIL while it waits)."""
import json
import re
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import pytest

from conftest import BEDROOM, SCENES_DIR


class FakeVlm(BaseHTTPRequestHandler):
    requests = []

    def do_POST(self):
        body = self.rfile.read(int(self.headers["Content-Length"])).decode()
        FakeVlm.requests.append(body)
        if "image_url" not in body:
            text = '{"Target": "lamp", "Anchor": "wardrobe"}'
        else:
            m = re.search(r"Marked object ids: (\d+)", body)
            text = f"Predicted ID: {m.group(1)}" if m else "no idea"
        reply = {"id": "x", "object": "chat.completion", "model": "test-vl",
                 "choices": [{"index": 0, "message": {"role": "assistant", "content": text}, "finish_reason": "stop"}],
                 "usage": {"prompt_tokens": 11, "completion_tokens": 7, "total_tokens": 18}}
        data = json.dumps(reply).encode()
        self.send_response(200)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)

    def log_message(self, *args):
        pass


@pytest.fixture()
def vlm(sg):
    server = ThreadingHTTPServer(("127.0.0.1", 0), FakeVlm)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    FakeVlm.requests = []
    yield sg.VlmConfig(model="test-vl", base_url=f"http://127.0.0.1:{server.server_port}/v1", cache_mode="off")
    server.shutdown()
    server.server_close()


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
