"""The keyed-rooms robot's hands: compound results, a put-back without its key refused."""

from scenes.keyed_rooms_hands import then
from scenes.keyed_rooms_stage import KeyedRoomsStage
from skills.result import SkillResult, SkillStatus
from tests.test_keyed_rooms_stage import ROOM
from worlds.keyed_rooms import KeyedRooms


def test_two_skills_run_in_turn_add_their_times_and_end_with_the_seconds_status() -> None:
    first = SkillResult(SkillStatus.DONE, "", 1.5, 750)
    second = SkillResult(SkillStatus.FAILED, "object lost", 0.5, 250)
    assert then(first, second) == SkillResult(SkillStatus.FAILED, "object lost", 2.0, 1000)


def test_putting_back_a_key_the_bin_camera_does_not_see_fails_before_moving() -> None:
    stage = KeyedRoomsStage()
    stage.reset(KeyedRooms.from_json(ROOM))  # facing east, the red key's pedestal ahead right
    result = stage.hands.put_back("red", 0.36, -0.36)
    assert result.status is SkillStatus.FAILED and "no red key seen in the bin" in result.reason
    assert result.steps == 0
    stage.close()
