"""Tests of the skill benchmark's output (its timings are reported, never asserted)."""

from scenes.skill_bench import bench_skills


def test_bench_reports_every_base_skill_within_two_simulated_seconds() -> None:
    rows = bench_skills(repeats=1)
    assert [row["skill"] for row in rows] == ["F", "F_diagonal", "L_45", "R_90"]
    for row in rows:
        assert set(row) == {"skill", "sim_seconds", "wall_seconds", "overhead"}
        assert 0.5 < row["sim_seconds"] <= 2.0
        assert row["wall_seconds"] > 0.0 and row["overhead"] > 0.0
