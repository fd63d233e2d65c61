#!/usr/bin/env python3
"""`seeground import-release` scores a run of the SeeGround release as the release's own eval scripts do.

Writes small pred/ folders in the release's format (the fields its inference/inference_*.py appends), a
room_info/ log made by the release's own create_openai_messages, imports them with `seeground
import-release`, runs the release's eval/eval_nr3d.py and eval/eval_scanrefer.py from the reference copy
on the same folders, and compares every count they print with our summary.json.

usage: check_release_scores.py SEEGROUND_EXE REFERENCE_DIR WORK_DIR
Exit 77 (ctest: skipped) when the reference copy or numpy is missing.
"""
import ast
import base64
import contextlib
import io
import json
import os
import re
import shutil
import subprocess
import sys

SKIP = 77


def skip(why):
    print("SKIPPED: " + why)
    sys.exit(SKIP)


def box(cx, cy, cz, dx, dy, dz):
    return [cx, cy, cz, dx, dy, dz]


# Boxes chosen so that every case of the scoring occurs: the target itself (IoU 1), an overlap between
# 0.25 and 0.5 (a hit for the release's Nr3D, not by id), one above 0.5 with another id, a disjoint
# box, and no answer at all (pred_bbox null).
GT = box(1.0, 1.0, 0.5, 1.0, 1.0, 1.0)
SAME = GT
QUARTER = box(1.5, 1.0, 0.5, 1.0, 1.0, 1.0)   # IoU 1/3
HALF_PLUS = box(1.2, 1.0, 0.5, 1.0, 1.0, 1.0)  # IoU 0.8/1.2 = 0.667
FAR = box(5.0, 5.0, 0.5, 1.0, 1.0, 1.0)        # IoU 0
TENTH = box(1.8, 1.0, 0.5, 1.0, 1.0, 1.0)      # IoU 0.2/1.8 = 0.111


def answer(query, gt_id, predicted_id, pred_bbox, gt_bbox=GT, **flags):
    a = {"query": query, "gt_id": gt_id, "predicted_id": predicted_id, "pred_bbox": pred_bbox,
         "gt_bbox": gt_bbox, "image_path": None,
         "parsed_query": {"Target": query.split()[1], "Anchor": "table"},
         "explanation": "because"}
    a.update(flags)
    return a


def nr3d_answers():
    return {
        "scene0001_00": [
            answer("the chair near the table", 3, 3, SAME, easy=True, view_dep=False),
            answer("the lamp left of the bed", 4, 9, QUARTER, easy=True, view_dep=True),
            answer("the desk facing the door", 5, 8, HALF_PLUS, easy=False, view_dep=True),
            answer("the sofa by the window", 6, 2, FAR, easy=False, view_dep=False),
            answer("the box under the shelf", 7, None, None, easy=False, view_dep=True),
        ],
        "scene0002_00": [
            answer("the cup on the desk", 1, 1, SAME, easy=False, view_dep=False),
            answer("the bin behind the door", 2, 5, TENTH, easy=True, view_dep=True),
            answer("the mug right of the cup", 3, 3, SAME, easy=True, view_dep=True),
            answer("the rug near the sofa", 4, 12, QUARTER, easy=False, view_dep=False),
        ],
    }


def scanrefer_answers():
    return {
        "scene0003_00": [
            answer("the chair near the table", 3, 40, HALF_PLUS, unique=True),
            answer("the lamp next to the bed", 4, 41, QUARTER, unique=False),
            answer("the desk in the corner", 5, 42, TENTH, unique=False),
            answer("the sofa by the window", 6, None, None, unique=True),
        ],
        "scene0004_00": [
            answer("the cup on the desk", 1, 7, SAME, unique=False),
            answer("the bin behind the door", 2, 8, FAR, unique=True),
            answer("the mug left of the cup", 3, 9, QUARTER, unique=True),
        ],
    }


def write_run(root, answers):
    pred = os.path.join(root, "pred")
    os.makedirs(pred)
    for scene, items in answers.items():
        with open(os.path.join(pred, scene + ".json"), "w") as f:
            json.dump(items, f, indent=4)
    return pred


def write_gt_olt(root, answers):
    olt = os.path.join(root, "gt_olt")
    os.makedirs(olt)
    for scene, items in answers.items():
        table = [{"bbox_id": a["gt_id"], "target": a["query"].split()[1], "bbox_3d": a["gt_bbox"]} for a in items]
        with open(os.path.join(olt, scene + ".json"), "w") as f:
            json.dump(table, f)
    return olt


def release_functions(reference, module_path, names):
    """The named top-level functions and constants of one of the release's scripts, without running its
    imports (torch, open3d, nltk): taken out with ast and run with the standard library only."""
    with open(os.path.join(reference, module_path)) as f:
        tree = ast.parse(f.read())
    keep = [n for n in tree.body
            if (isinstance(n, ast.FunctionDef) and n.name in names)
            or (isinstance(n, ast.Assign) and any(getattr(t, "id", None) in names for t in n.targets))]
    namespace = {"base64": base64, "os": os}
    exec(compile(ast.Module(body=keep, type_ignores=[]), module_path, "exec"), namespace)
    return namespace


def write_room_log(reference, root, scene, table, png_bytes):
    """room_info/<scene>.txt as the release writes it: str() of the first request's messages."""
    info = release_functions(reference, "inference/utils.py", {"generate_objects_info", "encode_img"})
    messages = release_functions(reference, "inference/inference_nr3d.py",
                                 {"create_openai_messages", "SYSTEM_INFO", "COOR_INFO", "ASK_INFO",
                                  "RESPONSE_FORMAT"})
    messages["encode_img"] = info["encode_img"]
    image = os.path.join(root, "first.png")
    with open(image, "wb") as f:
        f.write(png_bytes)
    objects_info = info["generate_objects_info"](table)
    msgs = messages["create_openai_messages"]("the chair near the table", objects_info, True, image)
    os.makedirs(os.path.join(root, "room_info"), exist_ok=True)
    with open(os.path.join(root, "room_info", scene + ".txt"), "a") as f:
        f.write(str(msgs))


def release_eval(reference, script, pred_dir):
    """What the release's eval script prints for pred_dir: {name: (hits, total)} and the percentages."""
    code = ("import sys; sys.path.insert(0, sys.argv[1]); import importlib; "
            "importlib.import_module('eval.' + sys.argv[2]).main(sys.argv[3])")
    out = subprocess.run([sys.executable, "-c", code, reference, script, pred_dir], check=True,
                         capture_output=True, text=True).stdout
    counts = {}
    for name, pct, hits, total in re.findall(r"^(\S+)\s+(-?[\d.]+)%\s+(\d+) / (\d+)$", out, re.M):
        counts[name] = (int(hits), int(total), float(pct))
    return out, counts


def import_release(exe, pred_dir, gt_olt, out, extra=()):
    r = subprocess.run([exe, "import-release", pred_dir, "--gt-olt", gt_olt, "--out", out, *extra],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("import-release failed (%d):\n%s%s" % (r.returncode, r.stdout, r.stderr))
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(out, "results.jsonl")) as f:
        records = [json.loads(line) for line in f if line.strip()]
    return summary, records


failures = []


def expect(what, ours, theirs):
    ok = ours == theirs
    print("%-4s %-28s ours %-16s release %s" % ("ok" if ok else "FAIL", what, ours, theirs))
    if not ok:
        failures.append(what)


def split(s):
    return (s["hits"], s["total"], round(s["percent"], 2))


def check_nr3d(exe, reference, work):
    root = os.path.join(work, "nr3d")
    answers = nr3d_answers()
    pred = write_run(root, answers)
    gt_olt = write_gt_olt(root, answers)
    table = [{"bbox_id": 3, "target": "chair", "bbox_3d": SAME}, {"bbox_id": 9, "target": "kid's lamp", "bbox_3d": QUARTER},
             {"bbox_id": 1, "target": "wall", "bbox_3d": FAR}]
    png = base64.b64decode("iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAIAAACQd1PeAAAADElEQVR4nGP4z8AAAAMBAQDJ/pLvAAAAAElFTkSuQmCC")
    write_room_log(reference, root, "scene0001_00", table, png)
    queries = os.path.join(root, "queries.jsonl")
    with open(queries, "w") as f:
        for i, a in enumerate(answers["scene0001_00"][:3]):
            f.write(json.dumps({"id": "nr3d_val_%05d" % i, "dataset": "nr3d", "scene_id": "scene0001_00",
                                "target_id": a["gt_id"], "utterance": a["query"], "gt_box": a["gt_bbox"],
                                "easy": a["easy"], "view_dep": a["view_dep"]}) + "\n")
    out = os.path.join(root, "imported")
    summary, records = import_release(exe, pred, gt_olt, out, ["--queries", queries])
    text, theirs = release_eval(reference, "eval_nr3d", pred)
    print(text)
    acc = summary["accuracy"]["nr3d"]
    expect("Nr3D easy", split(acc["easy"]), theirs["Easy"])
    expect("Nr3D hard", split(acc["hard"]), theirs["Hard"])
    expect("Nr3D view-dep", split(acc["view_dep"]), theirs["Dep"])
    expect("Nr3D view-indep", split(acc["view_indep"]), theirs["Indep"])
    expect("Nr3D overall (Acc@25)", split(acc["overall"]), theirs["Acc@25"])
    n = len(records)
    acc50 = sum(r["acc50"] for r in records)
    expect("Nr3D Acc@50", (acc50, n, round(100.0 * acc50 / n, 2)), theirs["Acc@50"])
    # Our ids where the query file has the answer; the logged table and image beside the results.
    expect("ids from --queries", [r["id"] for r in records[:4]],
           ["nr3d_val_00000", "nr3d_val_00001", "nr3d_val_00002", "release_scene0001_00_3"])
    with open(os.path.join(out, "olt", "scene0001_00.json")) as f:
        logged = json.load(f)
    expect("room_info table", [(o["bbox_id"], o["target"]) for o in logged], [(3, "chair"), (9, "kid's lamp")])
    with open(os.path.join(out, "release_images", "scene0001_00.png"), "rb") as f:
        expect("room_info image", f.read() == png, True)
    with open(os.path.join(out, "config.json")) as f:
        config = json.load(f)
    expect("config olt is the logged table", config["olt"], os.path.abspath(os.path.join(out, "olt")))


def check_scanrefer(exe, reference, work):
    root = os.path.join(work, "scanrefer")
    answers = scanrefer_answers()
    pred = write_run(root, answers)
    gt_olt = write_gt_olt(root, answers)
    summary, _ = import_release(exe, pred, gt_olt, os.path.join(root, "imported"))
    text, theirs = release_eval(reference, "eval_scanrefer", pred)
    print(text)
    acc = summary["accuracy"]["scanrefer"]
    expect("ScanRefer unique@25", split(acc["acc25"]["unique"]), theirs["Unique@25"])
    expect("ScanRefer multiple@25", split(acc["acc25"]["multiple"]), theirs["Multiple@25"])
    expect("ScanRefer unique@50", split(acc["acc50"]["unique"]), theirs["Unique@50"])
    expect("ScanRefer multiple@50", split(acc["acc50"]["multiple"]), theirs["Multiple@50"])
    expect("ScanRefer Acc@25", split(acc["acc25"]["overall"]), theirs["Acc@25"])
    expect("ScanRefer Acc@50", split(acc["acc50"]["overall"]), theirs["Acc@50"])


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    exe, reference, work = sys.argv[1:]
    reference = os.environ.get("SG_RELEASE_REFERENCE", reference)
    for f in ("eval/eval_nr3d.py", "eval/eval_scanrefer.py", "inference/inference_nr3d.py"):
        if not os.path.exists(os.path.join(reference, f)):
            skip("the release's reference copy is not at %s (no %s)" % (reference, f))
    try:
        import numpy  # noqa: F401  the release's eval scripts need it
    except ImportError:
        skip("numpy is missing for %s (Debian: apt-get install python3-numpy)" % sys.executable)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    check_nr3d(exe, reference, work)
    check_scanrefer(exe, reference, work)
    if failures:
        sys.exit("%d check(s) differ from the release's eval: %s" % (len(failures), ", ".join(failures)))
    print("all counts equal the release's eval scripts'")


if __name__ == "__main__":
    main()
