from scenes.inspect_record import Places, Record, track

START = Record.manifest(("a", "b", "c"))
SEEN_IN = Places(True, False, False)
NOTHING = Places(False, False, False)


def test_the_manifest_puts_the_first_box_at_inspection_and_queues_the_others():
    assert START.inspection == "a" and START.queue == ("b", "c")
    assert START.belt("ok") == (None,) and START.belt("nok") == (None,)


def test_a_carry_seen_to_arrive_moves_the_inspection_box_to_that_belts_position_0():
    after = track(START, "MOV_NOK", SEEN_IN, Places(False, False, True))
    assert after.inspection is None and after.belt("nok") == ("a",)


def test_a_carry_the_camera_did_not_see_arrive_changes_nothing():
    assert track(START, "MOV_OK", SEEN_IN, SEEN_IN) == START


def test_next_sends_position_0_down_the_line_and_brings_the_first_queued_box():
    moved = track(START, "MOV_OK", SEEN_IN, Places(False, True, False))
    after = track(moved, "NEXT", Places(False, True, False), SEEN_IN)
    assert after.belt("ok") == (None, "a")
    assert after.inspection == "b" and after.queue == ("c",)


def test_rewind_and_return_undo_next_and_the_carry():
    moved = track(START, "MOV_OK", SEEN_IN, Places(False, True, False))
    sent = track(moved, "NEXT", Places(False, True, False), SEEN_IN)
    rewound = track(sent, "REWIND_OK", SEEN_IN, Places(False, True, False))
    assert rewound == moved
    assert track(rewound, "RETURN_OK", Places(False, True, False), SEEN_IN) == START


def test_next_with_nothing_seen_to_change_keeps_the_record():
    assert track(START, "NEXT", NOTHING, NOTHING) == START
