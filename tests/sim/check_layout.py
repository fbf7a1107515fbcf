#!/usr/bin/env python3
"""The shipped Foxglove layout checked against an export's topics.

  check_layout.py LAYOUT.json TOPIC...   (TOPIC: every topic the MCAP export wrote)

The layout must be Foxglove's layout JSON (configById, a mosaic `layout` tree whose leaves are
exactly the configured panels, ids "Type!suffix"); its 3D panel must show frame `map` with the
scans, the map's markers, the ground truth's path and an estimate; and every topic it names (the
3D panel's topic keys, the Plot panels' message paths) must be one of TOPIC. Prints "ok: ..." or
"FAIL: why" and exits 1.
"""
import json
import re
import sys


def fail(why):
    print("FAIL: " + why)
    sys.exit(1)


def leaves(node, where="layout"):
    if isinstance(node, str):
        return [node]
    if not isinstance(node, dict) or not {"first", "second", "direction"} <= node.keys():
        fail(where + " is neither a panel id nor a split {first, second, direction}")
    if node["direction"] not in ("row", "column"):
        fail(where + ".direction " + repr(node["direction"]))
    pct = node.get("splitPercentage", 50)
    if not isinstance(pct, (int, float)) or not 0 < pct < 100:
        fail(where + ".splitPercentage " + repr(pct))
    return leaves(node["first"], where + ".first") + leaves(node["second"], where + ".second")


# A message path's topic: up to the first '.', '[' or '{' (none of which a ROS name holds).
def path_topic(value):
    m = re.match(r"(/[A-Za-z0-9_/]*)", value)
    if not m:
        fail("message path " + repr(value) + " names no topic")
    return m.group(1)


def main():
    if len(sys.argv) < 3:
        fail("usage: check_layout.py LAYOUT.json TOPIC...")
    written = set(sys.argv[2:])
    with open(sys.argv[1], encoding="utf-8") as f:
        layout = json.load(f)
    for key, kind in (("configById", dict), ("globalVariables", dict), ("userNodes", dict),
                      ("playbackConfig", dict)):
        if not isinstance(layout.get(key), kind):
            fail("no " + key + " object")
    panels = layout["configById"]
    ids = leaves(layout.get("layout"))
    if sorted(ids) != sorted(panels.keys()) or len(set(ids)) != len(ids):
        fail("the layout tree's panels %s are not configById's %s" % (ids, sorted(panels)))
    named = {}  # topic -> where
    kinds = {}
    for pid, config in panels.items():
        kind, _, suffix = pid.partition("!")
        if not suffix or kind not in ("3D", "Plot"):
            fail("panel id " + repr(pid) + " is not 3D!... or Plot!...")
        kinds.setdefault(kind, []).append(pid)
        if kind == "3D":
            if config.get("followTf") != "map":
                fail(pid + " does not show frame map (followTf " + repr(config.get("followTf")) + ")")
            if config.get("followMode") not in ("follow-pose", "follow-position", "follow-none"):
                fail(pid + ".followMode " + repr(config.get("followMode")))
            topics = config.get("topics")
            if not isinstance(topics, dict):
                fail(pid + " has no topics")
            for topic, settings in topics.items():
                if not isinstance(settings, dict) or settings.get("visible") is not True:
                    fail(pid + ": " + topic + " is not visible")
                named[topic] = pid
            for want in ("/velodyne_points", "/map/wires", "/map/towers", "/ground_truth/path"):
                if want not in topics:
                    fail(pid + " does not show " + want)
            if not any(t.startswith("/estimate/") for t in topics):
                fail(pid + " shows no /estimate/ path")
        else:
            if config.get("xAxisVal") not in ("timestamp", "index", "custom", "currentCustom"):
                fail(pid + ".xAxisVal " + repr(config.get("xAxisVal")))
            paths = config.get("paths")
            if not isinstance(paths, list) or not paths:
                fail(pid + " plots nothing")
            for p in paths:
                if not isinstance(p.get("value"), str) or not isinstance(p.get("enabled"), bool):
                    fail(pid + ": a path without value or enabled")
                if p.get("timestampMethod") not in ("receiveTime", "headerStamp"):
                    fail(pid + ": timestampMethod " + repr(p.get("timestampMethod")))
                named[path_topic(p["value"])] = pid
    if "3D" not in kinds or "Plot" not in kinds:
        fail("no 3D or no Plot panel")
    for topic, pid in sorted(named.items()):
        if topic not in written:
            fail(pid + " names " + topic + ", which the export does not write")
    print("ok: %d panels, %d topics" % (len(panels), len(named)))


main()
