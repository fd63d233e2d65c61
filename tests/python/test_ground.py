"""ground(): the trace's stages, and equality with `seeground ground`'s result.json."""
import json

import numpy as np
import pytest

from conftest import BEDROOM, run_cli


def without_timings(result):
    """result.json minus what changes from run to run: stage times, the view search's and agent latencies."""
    r = json.loads(json.dumps(result))
    r.pop("times_ms")
    r.get("view_search", {}).pop("ms", None)
    for e in r["exchanges"]:
        e.pop("latency_ms")
    return r


@pytest.mark.parametrize("index", [2, 5])
def test_ground_equals_the_cli_result_json(sg, bedroom, bedroom_queries, tmp_path, index):
    utterance = bedroom_queries[index]["utterance"]
    out = tmp_path / "cli"
    run_cli("ground", BEDROOM, utterance, "--out", str(out), "--size", "400")
    cli = json.loads((out / "result.json").read_text())

    trace = sg.ground(bedroom, utterance, size=400)
    mine = trace.to_json()
    assert trace.predicted_id == cli["predicted_id"]
    assert trace.predicted_box.to_list() == pytest.approx(cli["predicted_box"])
    assert trace.candidate_ids == cli["candidate_ids"]
    assert [(m.id, m.visible_pixels) for m in trace.markers] == [
        (m["id"], m["visible_pixels"]) for m in cli["markers"]
    ]
    assert without_timings(mine) == without_timings(cli)
    assert json.loads(trace.to_json_string()) == mine
    np.testing.assert_array_equal(trace.prompted_image, sg.read_png(str(out / "prompted.png")))


def test_the_trace_exposes_every_stage(sg, bedroom, bedroom_queries):
    q = bedroom_queries[2]  # the lamp closest to the wardrobe
    t = sg.ground(bedroom, q["utterance"], size=300)
    assert t.parse.target and "lamp" in t.target_labels
    assert t.candidate_ids and all(bedroom.find(i).label == "lamp" for i in t.candidate_ids)
    assert t.anchor_ids and t.anchor_labels
    assert t.predicted_id == q["target_id"]
    assert t.error == ""
    assert isinstance(t.camera, sg.Camera) and max(t.camera.width, t.camera.height) == 300
    assert t.view == "query" and t.render_mode in ("mesh", "points")
    frame = (t.camera.height, t.camera.width)  # the framed view is cut to its content, longer side 300
    for img in (t.raw_image, t.prompted_image):
        assert img.shape == (*frame, 3) and img.dtype == np.uint8
    assert (t.raw_image != t.prompted_image).any(), "markers are drawn on the prompted image"
    assert t.depth.shape == frame and t.depth.dtype == np.float32
    assert not t.prompted_image.flags.writeable
    assert t.markers and all(m.visible_pixels >= 8 for m in t.markers)
    assert {m.id for m in t.markers} & set(t.candidate_ids)
    assert t.spatial_text and "lamp" in t.spatial_text
    assert [e.stage for e in t.exchanges] == ["parse", "choose"]
    assert t.choice.id == t.predicted_id
    assert t.times.total_ms > 0 and t.times.render_ms > 0
    assert isinstance(t.view_search, dict) and isinstance(t.notes, list)
    assert isinstance(t.frame_camera, sg.Camera)


def test_several_views_and_no_render(sg, bedroom, bedroom_queries):
    u = bedroom_queries[2]["utterance"]
    t = sg.ground(bedroom, u, views=2, size=200)
    assert len(t.extra_views) == 1
    v = t.extra_views[0]
    # Each view is cropped to what shows something: its longer side is the size, 2:1 at most.
    h, w, channels = v.prompted_image.shape
    assert channels == 3 and max(h, w) == 200 and 2 * min(h, w) >= max(h, w)
    assert isinstance(v.camera, sg.Camera)
    assert len(t.to_json()["more_views"]) == 1
    blind = sg.ground(bedroom, u, render=False)
    assert blind.prompted_image is None and blind.render_mode == "none" and blind.markers == []
    assert blind.predicted_id is not None


def test_ground_rejects_bad_queries_and_options(sg, bedroom):
    with pytest.raises(sg.Error, match="empty"):
        sg.ground(bedroom, "   ")
    with pytest.raises(sg.Error, match="8192"):
        sg.ground(bedroom, "the chair " * 2000)
    with pytest.raises(ValueError, match="views"):
        sg.ground(bedroom, "the bed", views=3)
    with pytest.raises(TypeError, match="no_such_option"):
        sg.ground(bedroom, "the bed", no_such_option=True)
    with pytest.raises(ValueError, match="unknown agent"):
        sg.ground(bedroom, "the bed", agent="psychic")
    with pytest.raises(TypeError, match="agent"):
        sg.ground(bedroom, "the bed", agent=42)
