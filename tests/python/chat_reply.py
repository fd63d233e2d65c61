"""The answer of a stand-in OpenAI-compatible server: one chat completion whose message is `text`.
Shared by the Python tests' fake VLM and the release conformance check (tests/conformance)."""
import json


def send_chat_completion(handler, text, model, prompt_tokens=1, completion_tokens=1):
    reply = {"id": "x", "object": "chat.completion", "model": model,
             "choices": [{"index": 0, "finish_reason": "stop",
                          "message": {"role": "assistant", "content": text}}],
             "usage": {"prompt_tokens": prompt_tokens, "completion_tokens": completion_tokens,
                       "total_tokens": prompt_tokens + completion_tokens}}
    data = json.dumps(reply).encode()
    handler.send_response(200)
    handler.send_header("Content-Type", "application/json")
    handler.send_header("Content-Length", str(len(data)))
    handler.end_headers()
    handler.wfile.write(data)
