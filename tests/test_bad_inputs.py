"""Hostile input to every verb, to the files and to the Python API, refused the same way.

Every CLI case asserts: exit status 2, exactly one line on stderr starting
``deictic: error:``, the bad value and the valid choices named in it, no traceback,
and no file under the case's folder added, removed or changed (the folder holds a
previous run and the input files).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from deictic.cli import main
from deictic.outputs import OutputSet
from learner.errors import LearnerError, PolicyFormatError, UsageError
from learner.evaluate import read_instances
from learner.options import LearnOptions
from learner.policy import Policy
from worlds.errors import InvalidInstanceError, WorldError
from worlds.name_tags import NameTags

TAGS_POLICY = {"world": "name_tags", "variant": "default", "policies": {"main": {"D1": "R"}}}
POLICIES = {
    "latin1.json": b'{"world": "caf\xe9"}',
    "deep.json": b"[" * 100_000 + b"]" * 100_000,
    "notjson.json": b'{"world": ',
    "bigint.json": b"1" * 5000,
    "list.json": b"[]",
    "hanoi.json": json.dumps({**TAGS_POLICY, "world": "hanoi"}).encode(),
    "carry.json": json.dumps(
        {"world": "binary_add", "variant": "carry", "policies": {"main": {}}}
    ).encode(),
    "switch.json": json.dumps(
        {**TAGS_POLICY, "policies": {"main": {"D1": "x3"}, "x1": {}}}
    ).encode(),
    "gap.json": json.dumps(
        {**TAGS_POLICY, "policies": {"main": {}, "x999999999": {"D1": "R"}}}
    ).encode(),
    "action.json": json.dumps({**TAGS_POLICY, "policies": {"main": {"D1": "JUMP"}}}).encode(),
    "d99.json": json.dumps({**TAGS_POLICY, "policies": {"main": {"D99": "R"}}}).encode(),
    "e1.json": json.dumps({**TAGS_POLICY, "policies": {"main": {"E1": "R"}}}).encode(),
    "nokey.json": json.dumps({"world": "name_tags"}).encode(),
}
INSTANCES = {
    "latin1.jsonl": b'{"names": ["Ren\xe9e", "Bob"]}\n',
    "tags40.jsonl": json.dumps({"names": [f"n{i}" for i in range(40)]}).encode(),
    "deep.jsonl": b"[" * 100_000 + b"]" * 100_000 + b"\n",
    "list.jsonl": b"[1, 2]\n",
    "number.jsonl": b"5\n",
    "empty.jsonl": b"\n\n",
    "line2.jsonl": b'{"names": ["Bob", "Ann"]}\n{"names": \n',
    "hanoi31.jsonl": b'{"boxes": 31}\n',
    "blocks101.jsonl": json.dumps({"stacks": [["A", "B", *(f"b{i}" for i in range(99))]]}).encode(),
    "bits129.jsonl": json.dumps({"addends": ["1" * 129, "0" * 129]}).encode(),
    "room10.jsonl": json.dumps(
        {
            "rooms": [
                {
                    "size": [10, 10],
                    "exit": [1, 10, "S", "teal"],
                    "entry": None,
                    "keys": [[2, 1, "teal"]],
                }
            ],
            "start": [1, 1, "N"],
        }
    ).encode(),
    "side40.jsonl": json.dumps(
        {
            "orientation": "east-west",
            "rooms": [[40, 3], [3, 3]],
            "doorway": 0,
            "charger": [0, 0],
            "start": [1, 1],
            "heading": "E",
        }
    ).encode(),
    "inspect101.jsonl": json.dumps({"contents": ["ok"] * 101}).encode(),
    "pallets41.jsonl": json.dumps({"pallets": ["G" + "R" * 40] + [""] * 40}).encode(),
    "mistyped.jsonl": b'{"names": "Bob"}\n',
    "rooms29.json": b'{"orientation": "east-west", "rooms": [[29, 3], [3, 3]], "doorway": 0, '
    b'"charger": [30, 0], "start": [0, 0], "heading": "E"}\n',
    "two_rooms_bad.json": b'{"orientation": "up", "rooms": [[3, 3], [3, 3]], "doorway": 1, '
    b'"charger": [5, 2], "start": [0, 0], "heading": "E"}\n',
}
TAGS = ("evaluate", "name_tags", "--policy", "reference")
LEARN = ("learn", "name_tags", "--out", "{tmp}/fresh")
BASE = ("baseline", "name_tags", "--algo", "qlearning", "--out", "{tmp}/fresh")
ROBOT = ("render", "robot", "--out", "{tmp}/fresh.png")
ROOMS = ("render", "two_rooms", "--policy", "reference", "--out", "{tmp}/fresh.mp4")

#: ``(argv, substrings the one line must hold)``; ``{tmp}`` is the case's folder.
CASES = [
    (("worlds", "--bogus"), ["unrecognized arguments: --bogus"]),
    (("frobnicate",), ["invalid choice: 'frobnicate'", "worlds"]),
    (("lern",), ["invalid choice: 'lern'", "did you mean 'learn'?"]),
    (("show", "nowhere"), ["unknown world 'nowhere'", "valid worlds: two_rooms, name_tags"]),
    (("show", "name_tag"), ["unknown world 'name_tag'", "did you mean 'name_tags'?"]),
    (("show", "name_tags", "--variant", "fast"), ["variant 'fast'", "valid variants: default"]),
    (("show", "binary_add", "--variant", "cary"), ["'cary'", "compound, carry", "'carry'?"]),
    (("show", ""), ["WORLD '' is empty"]),
    (
        ("show", "name_tags", "--policy", "{tmp}/missing.json"),
        ["cannot read policy file", "missing.json", "No such file"],
    ),
    (("show", "name_tags", "--policy", "{tmp}"), ["cannot read policy file", "Is a directory"]),
    (("show", "name_tags", "--policy", "{tmp}/latin1.json"), ["latin1.json", "not UTF-8"]),
    (("show", "name_tags", "--policy", "{tmp}/deep.json"), ["deep.json", "nested too deeply"]),
    (("show", "name_tags", "--policy", "{tmp}/notjson.json"), ["notjson.json", "is not JSON"]),
    (("show", "name_tags", "--policy", "{tmp}/bigint.json"), ["bigint.json", "usable JSON"]),
    (("show", "name_tags", "--policy", "/dev/zero"), ["/dev/zero", "not a regular file"]),
    (("show", "name_tags", "--policy", "{tmp}/big.json"), ["big.json", "larger than 16,777,216"]),
    (("show", "name_tags", "--policy", "{tmp}/list.json"), ["policy JSON must be an object"]),
    (("show", "name_tags", "--policy", "{tmp}/hanoi.json"), ["world 'hanoi', not 'name_tags'"]),
    (
        ("show", "binary_add", "--policy", "{tmp}/carry.json"),
        ["variant 'carry' of binary_add, not 'compound'", "valid variants: compound, carry"],
    ),
    (
        ("show", "name_tags", "--policy", "{tmp}/switch.json"),
        ["switch 'x3' names no sub-policy", "valid targets: x1"],
    ),
    (
        ("show", "name_tags", "--policy", "{tmp}/gap.json"),
        ["'x999999999' needs the columns x1 to x999999999", "has 2 columns"],
    ),
    (
        ("show", "name_tags", "--policy", "{tmp}/action.json"),
        ["unknown action 'JUMP'", "valid: R, L, G, PL, PR, x1..xk, q, Q"],
    ),
    (("show", "name_tags", "--policy", "{tmp}/d99.json"), ["D99 does not exist", "D1 to D"]),
    (("show", "name_tags", "--policy", "{tmp}/e1.json"), ["bad descriptor 'E1'", "D1, D2"]),
    (("show", "name_tags", "--policy", "{tmp}/nokey.json"), ["missing the key 'policies'"]),
    (("count", "name_tags", "--size", "1"), ["tags=1 is out of range", "valid: 2 to 26"]),
    (("count", "hanoi", "--size", "31"), ["boxes=31 is out of range", "valid: 1 to 30"]),
    (("count", "name_tags", "--colours", "3"), ["--colours does not apply", "valid options"]),
    (("count", "keyed_rooms", "--room", "3by3"), ["--room '3by3'", "COLUMNSxROWS"]),
    (("count", "name_tags", "--size", "abc"), ["--size", "invalid int value: 'abc'"]),
    (("count", "green_box", "--colours", "0"), ["--colours 0 must be 1 or more"]),
    ((*TAGS, "--random", "0"), ["--random 0 must be 1 or more"]),
    ((*TAGS, "--random", "-5"), ["--random -5 must be 1 or more"]),
    ((*TAGS, "--random", "2", "--size", "9:3"), ["--size '9:3'", "A:B with integers A <= B"]),
    ((*TAGS, "--random", "2", "--size", "a:b"), ["--size 'a:b'", "A:B with integers"]),
    ((*TAGS, "--random", "2", "--size", "1:3"), ["--size 1:3", "valid: 2 to 26 tags"]),
    ((*TAGS, "--random", "2", "--seed", "-1"), ["--seed -1 must be 0 or more"]),
    ((*TAGS, "--random", "2", "--colours", "3"), ["--colours does not apply to name_tags"]),
    ((*TAGS, "--random", "2", "--instances", "x"), ["not allowed with argument --random"]),
    (("evaluate", "name_tags", "--random", "2"), ["required: --policy"]),
    (("evaluate", "name_tags", "--policy", "", "--random", "2"), ["--policy '' is empty"]),
    (
        ("evaluate", "nam_tags", "--policy", "reference", "--random", "2"),
        ["unknown world 'nam_tags'", "did you mean 'name_tags'?"],
    ),
    ((*TAGS, "--instances", "{tmp}/missing.jsonl"), ["cannot read instances file", "No such"]),
    ((*TAGS, "--instances", "{tmp}/latin1.jsonl"), ["latin1.jsonl", "not UTF-8"]),
    (
        (*TAGS, "--instances", "{tmp}/tags40.jsonl"),
        ["tags40.jsonl:1: tags=40 is out of range for name_tags", "valid: 2 to 26"],
    ),
    ((*TAGS, "--instances", "{tmp}/deep.jsonl"), ["deep.jsonl:1", "nested too deeply"]),
    ((*TAGS, "--instances", "{tmp}/list.jsonl"), ["list.jsonl:1", "must be a JSON object"]),
    ((*TAGS, "--instances", "{tmp}/number.jsonl"), ["number.jsonl:1", "got int"]),
    ((*TAGS, "--instances", "{tmp}/empty.jsonl"), ["empty.jsonl", "holds no instance"]),
    ((*TAGS, "--instances", "{tmp}/line2.jsonl"), ["line2.jsonl:2", "is not JSON"]),
    ((*TAGS, "--instances", "{tmp}/mistyped.jsonl"), ["key 'names' must be list", "'Bob'"]),
    ((*TAGS, "--instances", "/dev/zero"), ["/dev/zero", "not a regular file"]),
    ((*TAGS, "--instances", "{tmp}"), ["cannot read instances file", "Is a directory"]),
    (
        ("evaluate", "hanoi", "--policy", "reference", "--instances", "{tmp}/hanoi31.jsonl"),
        ["hanoi31.jsonl:1: boxes=31 is out of range for hanoi", "valid: 1 to 30"],
    ),
    (
        ("evaluate", "blocks", "--policy", "reference", "--instances", "{tmp}/blocks101.jsonl"),
        ["blocks=101 is out of range for blocks", "valid: 2 to 100"],
    ),
    (
        ("evaluate", "binary_add", "--policy", "reference", "--instances", "{tmp}/bits129.jsonl"),
        ["bits=129 is out of range for binary_add", "valid: 1 to 128"],
    ),
    (
        ("evaluate", "two_rooms", "--policy", "reference", "--instances", "{tmp}/side40.jsonl"),
        ["side=40 is out of range for two_rooms", "valid: 2 to 30"],
    ),
    (
        ("evaluate", "inspect", "--policy", "reference", "--instances", "{tmp}/inspect101.jsonl"),
        ["boxes=101 is out of range for inspect", "valid: 1 to 100"],
    ),
    (
        ("evaluate", "green_box", "--policy", "reference", "--instances", "{tmp}/pallets41.jsonl"),
        ["boxes=41 is out of range for green_box", "valid: 2 to 40"],
    ),
    (
        ("evaluate", "keyed_rooms", "--policy", "reference", "--instances", "{tmp}/room10.jsonl"),
        ["room10.jsonl:1", "room size [10, 10] must be 1 to 9 tiles a side"],
    ),
    (
        (*LEARN, "--algo", "greedy"),
        ["unknown --algo 'greedy'", "valid: basic, memory, reversing, fast, qlearning, rmax"],
    ),
    ((*LEARN, "--algo", "revers"), ["--algo 'revers'", "did you mean 'reversing'?"]),
    ((*LEARN, "--backend", "unity"), ["backend 'unity'", "valid: symbolic, mujoco"]),
    ((*LEARN, "--backend", "mujoc"), ["backend 'mujoc'", "did you mean 'mujoco'?"]),
    ((*LEARN, "--max-size", "0"), ["--max-size 0 must be 1 or more"]),
    ((*LEARN, "--deepen-from", "0"), ["--deepen-from 0 must be 1 or more"]),
    ((*LEARN, "--action-seconds", "nan"), ["--action-seconds nan must be a finite number"]),
    ((*LEARN, "--episode-seconds", "inf"), ["--episode-seconds inf must be a finite number"]),
    ((*LEARN, "--action-seconds", "-1"), ["action_seconds -1.0", "0 or more"]),
    ((*LEARN, "--seed", "-3"), ["--seed -3 must be 0 or more"]),
    ((*LEARN, "--max-subpolicies", "-1"), ["--max-subpolicies -1 must be 0 or more"]),
    ((*LEARN, "--candidate-order", "random"), ["'random'", "actions-first, switches-first"]),
    ((*LEARN, "--tie-rule", "coin"), ["'coin'", "coverage, smallest, first-found"]),
    ((*LEARN, "--deepening", "sideways"), ["'sideways'", "valid: grow, restart"]),
    ((*LEARN, "--variant", "fast"), ["unknown variant 'fast'", "valid variants: default"]),
    ((*LEARN, "--max-actions", "100"), ["--max-actions", "apply to --algo qlearning, rmax"]),
    ((*LEARN, "--algo", "qlearning", "--backend", "mujoco"), ["--backend mujoco", "symbolic"]),
    (("learn", "name_tags", "--out", ""), ["--out '' is empty"]),
    (("learn", "name_tags", "--out", "{tmp}/a_file/run"), ["a_file' is not a directory"]),
    (("learn", "name_tags", "--out", "{tmp}/a_file"), ["a_file' is not a directory"]),
    (("learn", "name_tags", "--out", "/proc/deictic_run"), ["cannot write --out", "/proc"]),
    (("learn", "name_tags", "--out", "{tmp}/" + "n" * 300), ["file name too long"]),
    (
        ("learn", "name_tags", "--out", "{tmp}/previous"),
        ["holds a previous run (policy.json, policy.md, stats.json)", "pass --force"],
    ),
    (
        ("learn", "two_rooms", "--backend", "mujoco", "--out", "{tmp}/fresh"),
        ["MUJOCO_GL 'bogus' is not a rendering library", "valid: egl, osmesa, glfw"],
    ),
    ((*BASE[:3], "sarsa", *BASE[4:]), ["invalid choice: 'sarsa'", "qlearning", "rmax"]),
    ((*BASE[:3], "qlearnin", *BASE[4:]), ["'qlearnin'", "did you mean 'qlearning'?"]),
    ((*BASE, "--learning-rate", "0"), ["learning rate 0.0 is outside (0, 1]"]),
    ((*BASE, "--learning-rate", "nan"), ["--learning-rate nan must be a finite number"]),
    ((*BASE, "--discount", "2"), ["2.0", "(0, 1]"]),
    ((*BASE, "--epsilon", "-0.1"), ["-0.1", "[0, 1)"]),
    ((*BASE, "--max-actions", "0"), ["--max-actions 0 must be 1 or more"]),
    ((*BASE, "--episode-limit", "0"), ["--episode-limit 0 must be 1 or more"]),
    ((*BASE, "--known-threshold", "0"), ["--known-threshold 0 must be 1 or more"]),
    ((*BASE, "--variant", "bogus"), ["'bogus'", "valid"]),
    (
        ("baseline", "name_tags", "--algo", "rmax", "--out", "{tmp}/previous2"),
        ["holds a previous run (stats.json, baseline_summary.json)", "--force"],
    ),
    (("baseline", "name_tags", "--algo", "rmax", "--out", ""), ["--out '' is empty"]),
    (("render", "robot", "--out", "{tmp}/robot.jpg"), ["robot.jpg", "must end in .png"]),
    ((*ROBOT[:3], "{tmp}/w.mp4", "--skill", "dance"), ["skill 'dance'", "grasp, put, lift"]),
    ((*ROBOT[:3], "{tmp}/w.mp4", "--skill", "writ"), ["'writ'", "did you mean 'write'?"]),
    (("render", "robto", "--out", "x.png"), ["target 'robto'", "robot, two_rooms", "'robot'?"]),
    ((*ROBOT, "--width", "8"), ["size 8x480 is out of range", "16 to 4096"]),
    ((*ROBOT[:3], "{tmp}/previous.png"), ["holds a previous run (previous.png)", "--force"]),
    ((*ROBOT[:3], "/proc/robot.png"), ["cannot write --out '/proc/robot.png'"]),
    ((*ROBOT[:3], ""), ["--out '' is empty"]),
    (("render", "two_rooms", "--out", "{tmp}/run.mp4"), ["needs --policy", "reference"]),
    ((*ROOMS[:5], "{tmp}/run.avi"), ["run.avi", "must end in .mp4"]),
    ((*ROOMS, "--size", "99"), ["--size 99 is out of range", "valid: 2 to 30"]),
    ((*ROOMS, "--seed", "-2"), ["--seed -2 must be 0 or more"]),
    ((*ROOMS, "--noise", "loud"), ["--noise 'loud' is unknown", "valid: on, off"]),
    ((*LEARN, "--noise", "1"), ["--noise '1' is unknown", "valid: on, off"]),
    ((*TAGS, "--random", "1", "--noise", "of"), ["--noise 'of' is unknown", "valid: on, off"]),
    ((*ROOMS, "--instance", "{tmp}/rooms29.json"), ["side of 29 tiles", "sides up to 28 tiles"]),
    ((*ROOMS, "--width", "100"), ["frame size 100x480", "multiples of 16"]),
    ((*ROOMS, "--instance", "{tmp}/two_rooms_bad.json"), ["two_rooms_bad.json:1", "'up'"]),
    ((*ROOMS, "--instance", "{tmp}/latin1.jsonl"), ["latin1.jsonl", "not UTF-8"]),
    (("bench", "arms"), ["unknown benchmark 'arms'", "valid: skills"]),
    (("bench", "skills", "--repeats", "0"), ["--repeats 0 must be 1 or more"]),
    (("reproduce", "--seed", "-1"), ["--seed -1 must be 0 or more"]),
    (("reproduce", "--fast"), ["unrecognized arguments: --fast"]),
]


def make_folder(tmp: Path) -> None:
    """The inputs, a previous run and a plain file, in ``tmp``."""
    for name, data in {**POLICIES, **INSTANCES}.items():
        (tmp / name).write_bytes(data)
    with open(tmp / "big.json", "wb") as stream:
        stream.truncate(17 * 1024 * 1024)
    (tmp / "a_file").write_text("not a folder\n")
    for folder, names in (
        ("previous", ("policy.json", "policy.md", "stats.json")),
        ("previous2", ("stats.json", "baseline_summary.json")),
    ):
        (tmp / folder).mkdir()
        for name in names:
            (tmp / folder / name).write_text(f"earlier {name}\n")
    (tmp / "previous.png").write_bytes(b"earlier picture")


def snapshot(tmp: Path) -> dict[str, tuple[int, bytes]]:
    """Every path under ``tmp`` with its mode and (for files) its bytes."""
    return {
        str(path.relative_to(tmp)): (
            path.stat().st_mode,
            path.read_bytes() if path.is_file() else b"",
        )
        for path in sorted(tmp.rglob("*"))
    }


@pytest.fixture(scope="module")
def folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    tmp = tmp_path_factory.mktemp("hostile")
    make_folder(tmp)
    return tmp


def test_there_are_at_least_80_distinct_cases_across_every_verb() -> None:
    argvs = [argv for argv, _ in CASES]
    assert len(set(argvs)) == len(argvs) >= 80
    verbs = {argv[0] for argv in argvs}
    assert verbs >= {"worlds", "show", "count", "evaluate", "learn", "baseline", "render"}
    assert verbs >= {"bench", "reproduce"}


@pytest.mark.parametrize(("argv", "needles"), CASES, ids=[" ".join(a)[:60] for a, _ in CASES])
def test_a_bad_input_is_one_line_naming_it_with_exit_2_and_changes_no_file(
    argv: tuple[str, ...],
    needles: list[str],
    folder: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    if "mujoco" in argv and "two_rooms" in argv:
        monkeypatch.setenv("MUJOCO_GL", "bogus")
    before = snapshot(folder)
    words = [word.replace("{tmp}", str(folder)) for word in argv]
    try:
        status = main(words)
    except SystemExit as stop:
        status = stop.code
    err = capsys.readouterr().err
    assert status == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("deictic: error: "), err
    assert "Traceback" not in err
    for needle in needles:
        assert needle.replace("{tmp}", str(folder)) in lines[0], lines[0]
    assert snapshot(folder) == before


@pytest.mark.parametrize(
    ("value", "message"),
    [
        ("", "MUJOCO_GL '' is not a rendering library; valid: egl, osmesa, glfw"),
        ("osmesa", "MUJOCO_GL 'osmesa' cannot render here"),
    ],
)
def test_an_unusable_mujoco_gl_is_refused_before_any_rendering(
    value: str, message: str, tmp_path: Path, capsys, monkeypatch
) -> None:
    if value == "osmesa" and os.path.exists("/usr/lib/x86_64-linux-gnu/libOSMesa.so.8"):
        value = "glfw"  # OSMesa installed: glfw without a display is the unusable one
        message = "MUJOCO_GL 'glfw' cannot render here"
        monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.setenv("MUJOCO_GL", value)
    assert main(["render", "robot", "--out", str(tmp_path / "r.png")]) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1
    assert list(tmp_path.iterdir()) == []


# ------------------------------------------------------------------ Python API
@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (lambda tmp: Policy.load(tmp / "latin1.json"), PolicyFormatError, "not UTF-8"),
        (lambda tmp: Policy.load(tmp / "deep.json"), PolicyFormatError, "nested too deeply"),
        (lambda tmp: Policy.load(Path("/dev/zero")), PolicyFormatError, "not a regular file"),
        (lambda tmp: Policy.load(tmp / "switch.json"), PolicyFormatError, "valid targets: x1"),
        (lambda tmp: read_instances(tmp / "tags40.jsonl", NameTags), UsageError, "tags=40"),
        (lambda tmp: read_instances(tmp / "deep.jsonl", NameTags), UsageError, "nested too"),
        (lambda tmp: NameTags.parse([1]), InvalidInstanceError, "must be a JSON object"),
        (lambda tmp: NameTags.parse({"names": "Bob"}), InvalidInstanceError, "must be list"),
        (lambda tmp: LearnOptions(action_seconds=float("nan")), UsageError, "finite number"),
        (lambda tmp: OutputSet(tmp / "previous", ["stats.json"]), UsageError, "previous run"),
        (lambda tmp: OutputSet(tmp / "a_file" / "x", ["s"]), UsageError, "not a directory"),
        (lambda tmp: OutputSet.single_file(""), UsageError, "is empty"),
    ],
)
def test_the_python_api_refuses_the_same_inputs_with_its_own_exceptions(
    call, error: type[Exception], message: str, folder: Path
) -> None:
    before = snapshot(folder)
    with pytest.raises(error, match=message) as caught:
        call(folder)
    assert isinstance(caught.value, LearnerError | WorldError)
    assert len(str(caught.value).splitlines()) == 1
    assert snapshot(folder) == before
