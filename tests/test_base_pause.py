"""``skills.base.pause``: the wheels held still until the time is up."""

from types import SimpleNamespace

from skills.base.pause import Pause
from skills.result import SkillStatus


def test_a_pause_stops_the_wheels_and_is_done_only_once_its_time_is_up() -> None:
    commands: list[tuple[float, float]] = []
    io = SimpleNamespace(command_wheels=lambda left, right: commands.append((left, right)))
    pause = Pause(SimpleNamespace(base_io=io), 0.5)
    pause.start()
    assert commands == [(0.0, 0.0)] and pause.control(0.49) is None
    assert pause.control(0.5).status is SkillStatus.DONE
    pause.stop()
    assert commands == [(0.0, 0.0), (0.0, 0.0)]
