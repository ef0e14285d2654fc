"""Tests of a stage's reading kept while the scene has not moved."""

import mujoco

from scenes.kept_reading import KeptReading

MODEL = "<mujoco><worldbody><body><freejoint/><geom size='0.1'/></body></worldbody></mujoco>"


def test_a_reading_is_kept_until_simulated_time_passes_or_it_is_dropped() -> None:
    model = mujoco.MjModel.from_xml_string(MODEL)
    data = mujoco.MjData(model)
    reading: KeptReading[str] = KeptReading()
    assert reading.keep("seen", data) == "seen"
    reading.drop_if_stale(data)  # no physics ran: still valid
    assert reading.value == "seen"
    mujoco.mj_step(model, data)
    reading.drop_if_stale(data)
    assert reading.value is None
    reading.keep("again", data)
    reading.drop()
    assert reading.value is None
