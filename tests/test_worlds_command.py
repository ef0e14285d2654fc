"""``deictic worlds``: every registered world, marked when it has a MuJoCo scene."""

from __future__ import annotations

import json

from deictic.cli import main
from scenes.registry import STAGES


def test_the_json_list_marks_exactly_the_worlds_of_the_stage_registry(capsys) -> None:
    assert main(["worlds", "--json"]) == 0
    entries = json.loads(capsys.readouterr().out)
    assert {e["name"] for e in entries if e["mujoco_scene"]} == set(STAGES)
    assert {e["name"] for e in entries} == set(STAGES)  # every world is on the robot


def test_the_text_list_says_which_worlds_have_a_scene(capsys) -> None:
    assert main(["worlds"]) == 0
    headings = [line for line in capsys.readouterr().out.splitlines() if "(seed" in line]
    marked = {line.split(":")[0] for line in headings if "MuJoCo scene" in line}
    assert marked == set(STAGES)
