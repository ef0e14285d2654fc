"""benchmarks.physics_runs: the timed env keeps physical actions apart from focus ones."""

from benchmarks.physics_runs import TimedEnv, physical_line
from worlds.green_box import GreenBox


def test_the_timed_env_times_physical_actions_apart_from_focus_ones_and_marks_refusals():
    env = TimedEnv("green_box")
    env.reset(GreenBox.training_examples()[0])
    outcomes = [env.act(action) for action in ("U", "PS", "G")]  # focus, refused, a grasp
    assert len(env.seconds) == 3
    assert [changed for _, changed in env.physical] == [o.changed for o in outcomes[1:]]
    assert env.physical[0][1] is False and env.physical[1][1] is True
    assert physical_line(env).startswith("physical actions 2, wall median")
    env.close()
