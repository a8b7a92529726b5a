#!/usr/bin/env python3
"""Converts the original authors' worlds (original_worlds.tsv) into tabula scene files.

    scripts/convert_original_worlds.py [TSV] [OUT_DIR]

TSV defaults to tests/data/scenes/original_worlds.tsv (the bundled copy of
shared/scenes/original_worlds.tsv), OUT_DIR to data/scenes/original. One file per world,
objects in the TSV's order, ids = model names (a repeated model gets _2, _3, ...). A box's
size_x/y/z are its edge lengths; a cylinder's size_x is its diameter and size_z its length.
Poses are copied unchanged: the loader snaps objects that sink up to 1 mm into their support.
The layout is the one write_scene produces. tests/scene/original_worlds_test.cpp checks the
result against the TSV.
"""
import csv
import json
import pathlib
import sys

REPO = pathlib.Path(__file__).resolve().parent.parent
TABLE = {"pose": {"xyz": [0.8, 0.0, 0.74], "rpy": [0.0, 0.0, 0.0]}, "size": [0.9, 1.0]}
ROBOT = {"model": "wam", "base": {"xyz": [0.1, 0.0, 1.071], "rpy": [0.0, 0.0, 0.0]}}


def number(text):
    value = float(text)
    return 0.0 if value == 0 else value  # "-0.0000" in the TSV is plain 0


def inline(value):
    """JSON on one line with ", " and ": " separators, numbers in shortest round-trip form."""
    if isinstance(value, dict):
        return "{" + ", ".join(json.dumps(k) + ": " + inline(v) for k, v in value.items()) + "}"
    if isinstance(value, list):
        return "[" + ", ".join(inline(v) for v in value) + "]"
    return json.dumps(value)


def scene_text(rows):
    lines = ["{", '  "format": "tabula-scene/1",', '  "table": {',
             '    "pose": ' + inline(TABLE["pose"]) + ",", '    "size": ' + inline(TABLE["size"]),
             "  },", '  "objects": [']
    seen = {}
    objects = []
    for row in rows:
        model = row["model"]
        seen[model] = seen.get(model, 0) + 1
        object_id = model if seen[model] == 1 else f"{model}_{seen[model]}"
        fields = [("id", object_id), ("shape", row["shape"])]
        if row["shape"] == "box":
            fields.append(("size", [number(row[k]) for k in ("size_x", "size_y", "size_z")]))
        elif row["shape"] == "cylinder":
            fields.append(("radius", number(row["size_x"]) / 2))
            fields.append(("height", number(row["size_z"])))
        else:
            sys.exit(f"unknown shape {row['shape']!r} in world {row['world']}")
        fields.append(("pose", {"xyz": [number(row[k]) for k in ("x", "y", "z")],
                                "rpy": [number(row[k]) for k in ("roll", "pitch", "yaw")]}))
        objects.append("    {\n" + ",\n".join(f"      {json.dumps(k)}: {inline(v)}" for k, v in fields)
                       + "\n    }")
    lines.append(",\n".join(objects))
    lines += ["  ],", '  "robot": {', '    "model": "wam",',
              '    "base": ' + inline(ROBOT["base"]), "  },", '  "gripper": {"preset": "default"}',
              "}"]
    return "\n".join(lines) + "\n"


def main():
    tsv = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else REPO / "tests/data/scenes/original_worlds.tsv"
    out_dir = pathlib.Path(sys.argv[2]) if len(sys.argv) > 2 else REPO / "data/scenes/original"
    worlds = {}
    with open(tsv, newline="") as f:
        for row in csv.DictReader(f, delimiter="\t"):
            worlds.setdefault(row["world"], []).append(row)
    out_dir.mkdir(parents=True, exist_ok=True)
    for world, rows in worlds.items():
        (out_dir / f"{world}.json").write_text(scene_text(rows))
        print(f"{out_dir / world}.json: {len(rows)} objects")


if __name__ == "__main__":
    main()
