import pytest

from scenes.arm_bench import BENCHMARKS, bench_arm_skills
from skills.errors import SkillParameterError


def test_the_bench_covers_every_arm_skill():
    names = {name for name, *_ in BENCHMARKS}
    assert {"grasp", "put", "lift", "write", "erase", "press", "open", "close"} <= names


def test_a_bench_row_has_the_base_bench_keys():
    (row,) = bench_arm_skills(repeats=1, skills=("press",))
    assert set(row) == {"skill", "sim_seconds", "wall_seconds", "overhead"}
    assert row["skill"] == "press"
    assert 0.5 < row["sim_seconds"] < 4.0
    assert row["overhead"] > 0.0


def test_an_unknown_skill_is_a_parameter_error():
    with pytest.raises(SkillParameterError):
        bench_arm_skills(repeats=1, skills=("juggle",))
