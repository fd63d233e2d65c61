#!/usr/bin/env bash
# screenshots/release_import.png: the inspector's Results workspace on a run imported with
# `seeground import-release`, under xvfb-run at 1600x1000.
#   scripts/make-release-screenshot.sh [OUT_DIR]      (default: screenshots/)
# No output of the release is shipped, so the folder imported is one in the release's format
# (pred/<scene>.json, the fields its inference/inference_nr3d.py writes) holding the answers of our offline
# agent on the first Nr3D dev queries of ../shared/datasets (or $DATASETS); the picture shows the import
# and the workspace, not the release's accuracy.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/screenshots}
exe=${SEEGROUND:-$root/build/seeground}
data=${DATASETS:-$root/../shared/datasets}
[ -x "$exe" ] || { echo "make-release-screenshot: build first (make build), or set SEEGROUND" >&2; exit 1; }
[ -d "$data/olt/nr3d" ] || { echo "make-release-screenshot: no datasets at $data (set DATASETS)" >&2; exit 1; }
command -v xvfb-run > /dev/null || { echo "make-release-screenshot: needs xvfb-run" >&2; exit 1; }

work="$root/out/release-screenshot"
rm -rf "$work"
mkdir -p "$work" "$out"
"$exe" eval --queries "$data/queries/nr3d_val_dev.jsonl" --olt "$data/olt/nr3d/pred" --limit 40 \
  --out "$work/eval" > "$work/eval.txt"
python3 - "$work/eval/results.jsonl" "$data/queries/nr3d_val_dev.jsonl" "$work/release/pred" <<'PY'
import json, os, sys
results, queries, pred = sys.argv[1:]
truth = {}
with open(queries) as f:
    for line in f:
        q = json.loads(line)
        truth[q["id"]] = q
by_scene = {}
with open(results) as f:
    for line in f:
        r = json.loads(line)
        q = truth[r["id"]]
        anchors = r.get("parse", {}).get("anchors", [])
        by_scene.setdefault(r["scene_id"], []).append({
            "query": r["utterance"], "gt_id": r["target_id"], "predicted_id": r["predicted_id"],
            "pred_bbox": r["predicted_box"], "gt_bbox": q["gt_box"], "image_path": None,
            "parsed_query": {"Target": r.get("parse", {}).get("target", ""),
                             "Anchor": anchors[0] if len(anchors) == 1 else anchors},
            "explanation": "", "easy": q["easy"], "view_dep": q["view_dep"]})
os.makedirs(pred, exist_ok=True)
for scene, answers in by_scene.items():
    with open(os.path.join(pred, scene + ".json"), "w") as f:
        json.dump(answers, f, indent=4)
PY
"$exe" import-release "$work/release/pred" --gt-olt "$data/olt/nr3d/gt" --olt "$data/olt/nr3d/pred" \
  --queries "$data/queries/nr3d_val_dev.jsonl" --out "$work/imported"
SG_RELEASE_RESULTS="$work/imported/results.jsonl" xvfb-run -a -s "-screen 0 1600x1000x24" \
  "$exe" gui --script "$root/scripts/release-import-tour.json" --screenshots "$out"
echo "make-release-screenshot: wrote $out/release_import.png"
