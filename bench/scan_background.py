#!/usr/bin/env python3
"""Empty background of the framed view on a real scan (issue #32's "no more than 5 %").

Runs `seeground ground SCAN "utterance" --out OUT/i` for every query of a queries.jsonl and measures each
raw.png: the share of pure background pixels, and the share of those joined to the image's edge (the
empty space outside the walls; holes inside the scan, which no crop removes, are left out).

usage: bench/scan_background.py SEEGROUND SCAN QUERIES OUT
e.g.   bench/scan_background.py build/seeground ../shared/scans/scene0000_00 \
           ../shared/datasets/scenes/scene0000_00/queries.jsonl /tmp/scan_background
"""
import json
import os
import statistics
import subprocess
import sys

import numpy as np


def read_rgb(path):
    size = subprocess.run(["identify", "-format", "%w %h", path], capture_output=True, text=True, check=True)
    w, h = map(int, size.stdout.split())
    raw = subprocess.run(["convert", path, "-depth", "8", "rgb:-"], capture_output=True, check=True).stdout
    return np.frombuffer(raw, np.uint8).reshape(h, w, 3)


def joined_to_edge(mask):
    """The pixels of `mask` that a 4-connected path inside `mask` joins to the image's border."""
    reached = np.zeros_like(mask)
    reached[0, :], reached[-1, :], reached[:, 0], reached[:, -1] = mask[0, :], mask[-1, :], mask[:, 0], mask[:, -1]
    while True:
        grown = reached.copy()
        grown[1:] |= reached[:-1]
        grown[:-1] |= reached[1:]
        grown[:, 1:] |= reached[:, :-1]
        grown[:, :-1] |= reached[:, 1:]
        grown &= mask
        if (grown == reached).all():
            return reached
        reached = grown


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    exe, scan, queries, out_root = sys.argv[1:]
    if os.path.exists(out_root):
        sys.exit(f"scan_background: {out_root} exists; give a fresh folder")
    rows = []
    with open(queries) as f:
        for i, line in enumerate(f):
            q = json.loads(line)
            out = os.path.join(out_root, str(i))
            subprocess.run([exe, "ground", scan, q["utterance"], "--out", out], check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            image = read_rgb(os.path.join(out, "raw.png"))
            white = (image == 255).all(axis=2)
            with open(os.path.join(out, "result.json")) as r:
                search = json.load(r).get("view_search") or {}
            chosen = (search.get("chosen") or [{}])[0]
            rows.append((i, search.get("family", "?"), white.mean(), joined_to_edge(white).mean(),
                         chosen.get("background_in_targets", 0.0), chosen.get("name", "?")))
    print("query family   empty  outside  targets' window  view")
    for i, family, empty, outside, floor, name in rows:
        print(f"{i:5d} {family:7s} {100 * empty:5.1f}% {100 * outside:6.1f}%  {100 * floor:6.1f}%          {name}")
    for label, pick in (("inside", lambda r: r[1] == "inside"), ("above", lambda r: r[1] == "above"),
                        ("all", lambda r: True)):
        sel = [r for r in rows if pick(r)]
        if not sel:
            continue
        for k, what in ((2, "empty"), (3, "outside")):
            v = [r[k] for r in sel]
            print(f"{label:6s} {len(sel):2d} {what:7s} mean {100 * statistics.mean(v):4.1f} %, max {100 * max(v):4.1f} %, "
                  f"at or under 5 %: {sum(x <= 0.05 for x in v)} of {len(v)}")


if __name__ == "__main__":
    main()
