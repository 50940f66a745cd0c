"""The Python agent harness writes the Rust runner's record format."""

import json
import subprocess
import sys
from pathlib import Path

import drape.bench

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "greedy_agent.py"


def test_the_example_agent_writes_one_record_per_trial_and_resumes(tmp_path):
    run = [sys.executable, str(EXAMPLE), "--suite", "short", "--tasks", "FlattenRope", "RandomRope",
           "--trials", "2", "--max-actions", "2", "--out", str(tmp_path)]
    subprocess.run(run, check=True)
    path = tmp_path / "results-python.jsonl"
    records = [json.loads(line) for line in path.read_text().splitlines()]
    assert len(records) == 4
    for r in records:
        assert r["format"] == 1 and r["agent"] == "py:greedy-mask" and r["provenance"]["runner"] == "python"
        assert len(r["steps"]) == 2 and 0.0 <= r["final_iou"] <= 1.0
        assert r["env_seed"] == r["trial"]
    # the same starts as the Rust runner: trial t resets with seed + t
    assert records[0]["start_iou"] != records[1]["start_iou"]
    # a half-written last line is dropped and that trial runs again; nothing is duplicated
    text = path.read_text()
    path.write_text(text[: len(text) - len(text.splitlines()[-1]) // 2 - 1])
    subprocess.run(run, check=True)
    again = [json.loads(line) for line in path.read_text().splitlines()]
    assert len(again) == 4
    assert [r["final_iou"] for r in again] == [r["final_iou"] for r in records]


def test_the_suites_run_the_cloth_on_the_same_dynamics_as_drape_bench():
    assert drape.bench.DYNAMICS == "v4"
    assert drape.bench.tasks("quick") == ["drape/FlattenRope-v0", "drape/SmoothCloth-v4"]
    assert drape.bench.tasks("quick", "v0") == ["drape/FlattenRope-v0", "drape/SmoothCloth-v0"]
    assert "drape/ClothUnfoldII-v1" in drape.bench.tasks("tracking", "v1")
    for args, words in [(("quick", "v9"), "the versions are v0, v1"), (("long",), "use one of quick")]:
        try:
            drape.bench.tasks(*args)
        except ValueError as e:
            assert words in str(e), str(e)
        else:
            raise AssertionError(args)


def test_bad_arguments_say_what_is_allowed(tmp_path):
    class Agent:
        name = "x"

    for kwargs, words in [({"suite": "long"}, "quick"), ({"trials": 0}, "at least 1"),
                          ({"tasks": ["ClothFold"]}, "not tasks of the quick suite"),
                          ({"dynamics": "v7"}, "the versions are v0, v1")]:
        try:
            drape.bench.run(Agent(), out=tmp_path, **kwargs)
        except ValueError as e:
            assert words in str(e)
        else:
            raise AssertionError(kwargs)
