#!/usr/bin/python3
"""bench/overset/share's report: OUT/share-{lagged,direct}/carena.log stage timers and summary.json
-> OUT/overset-share.json (each stage's seconds and share of the run, the assembly counts)."""
import json
import os
import platform
import re
import sys


def stages(log):
    """The last 'stage timers' table of a carena log: {stage: seconds}."""
    with open(log) as f:
        text = f.read()
    at = text.rfind("stage timers:")
    if at < 0:
        sys.exit("bench/overset/compare_share.py: no stage timers in %s (did the run finish?)" % log)
    out = {}
    for line in text[at:].splitlines()[2:]:
        m = re.match(r"^(.+?)\s+([0-9.]+)\s+(\d+)\s+([0-9.]+)%$", line.strip())
        if not m:
            break
        out[m.group(1)] = float(m.group(2))
    return out


def main():
    out, steps = sys.argv[1], int(sys.argv[2])
    result = {"case": "bench/overset/cylinder_towed.toml refined (background 1981 x 481, O-grid "
                      "363 x 171, one cell thick), dt 0.02, %d steps, one process; the "
                      "'of it' entries include the set-up's assembly, the 'overset assembly' "
                      "stage only the steps'" % steps,
              "machine": {"logical_cpus": os.cpu_count(), "kernel": platform.release()},
              "runs": {}}
    for mode in ("lagged", "direct"):
        run = os.path.join(out, "share-" + mode)
        summary = os.path.join(run, "summary.json")
        if not os.path.exists(summary):
            sys.exit("bench/overset/compare_share.py: %s missing (did the %s run finish?)" %
                     (summary, mode))
        s = json.load(open(summary))
        res = s["results"]
        timers = stages(os.path.join(run, "carena.log"))
        total = sum(v for k, v in timers.items() if ": of it," not in k)
        result["runs"][mode] = {
            "wall_s": s["wall_time"]["value"],
            "points": res.get("points", {}).get("value"),
            "lagged_assemblies": res.get("overset_lagged_assemblies", {}).get("value"),
            "direct_assemblies": res.get("overset_direct_assemblies", {}).get("value"),
            "stage_seconds": timers,
            "stage_shares": {k: v / total for k, v in timers.items()},
        }
    lag, direct = result["runs"]["lagged"], result["runs"]["direct"]
    result["assembly_share"] = {m: result["runs"][m]["stage_shares"].get("overset assembly")
                                for m in ("lagged", "direct")}
    result["wall_ratio_lagged_over_direct"] = lag["wall_s"] / direct["wall_s"]
    json.dump(result, open(os.path.join(out, "overset-share.json"), "w"), indent=1)
    print(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
