"""A Python agent's trials fanned out as Ray tasks give the records one process gives (skipped,
with the reason in the summary, when Ray is not installed)."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

import drape.bench

pytest.importorskip("ray", reason="Ray is not installed (bash scripts/setup.sh --ray)")

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
RUN = ["--suite", "short", "--tasks", "FlattenRope", "RandomRope", "--trials", "3", "--max-actions", "2"]


def records(folder: Path) -> dict:
    """Every record in the folder's results files, by trial key, without what differs between
    two runs of the same trials (timings, provenance)."""
    out = {}
    for path in sorted(folder.glob("results-python*.jsonl")):
        for line in path.read_text().splitlines():
            r = json.loads(line)
            r.pop("timing")
            r.pop("provenance")
            out[(r["task"], r["trial"])] = r
    return out


def test_ray_shards_give_the_records_of_one_process(tmp_path):
    one, fanned = tmp_path / "one", tmp_path / "ray"
    subprocess.run([sys.executable, str(EXAMPLES / "greedy_agent.py"), *RUN, "--out", str(one)], check=True)
    subprocess.run([sys.executable, str(EXAMPLES / "ray_bench.py"), "--shards", "2", *RUN, "--out", str(fanned)],
                   check=True)
    files = sorted(p.name for p in fanned.iterdir())
    assert files == ["results-python-0of2.jsonl", "results-python-1of2.jsonl"], files
    alone, together = records(one), records(fanned)
    assert len(alone) == 6 and alone.keys() == together.keys()
    for key in alone:
        assert together[key] == alone[key], key
    # the shards split the trials in the Rust runner's order (round by round), none twice
    first = [json.loads(line) for line in (fanned / "results-python-0of2.jsonl").read_text().splitlines()]
    assert sorted((r["task"].split("/")[1], r["trial"]) for r in first) == [
        ("FlattenRope-v0", 0), ("FlattenRope-v0", 1), ("FlattenRope-v0", 2)]


def test_a_bad_shard_says_how_to_write_one(tmp_path):
    class Agent:
        name = "x"

    for shard in [(2, 2), (0, 0), "0/2"]:
        with pytest.raises(ValueError, match=r"give \(i, n\) with 0 <= i < n"):
            drape.bench.run(Agent(), out=tmp_path, shard=shard)
