def example_1():
    """
    Go to object_9 at last, and always stay in object_7.
    """
    # explanation of the instruction:
    # object_9 is reached at some point while the robot stays inside object_7 the whole time.
    third_floor = ap("object_9")  # at(object_9)
    first_floor = ap("object_7")  # at(object_7)
    c1 = ltl_eventually(third_floor)  # eventually third_floor
    c2 = ltl_always(first_floor)  # first_floor at every step
    c3 = ltl_and(c1, c2)  # c1 and c2
    return c3


def example_2():
    """
    Go to object_9.
    """
    # explanation of the instruction:
    # object_9 must be reached at some point.
    third_floor = ap("object_9")  # at(object_9)
    c1 = ltl_eventually(third_floor)  # eventually third_floor
    return c1


def example_3():
    """
    Go to object_7, and then object_6 at last.
    """
    # explanation of the instruction:
    # object_7 is reached first and object_6 at some later point; in this domain an ordered
    # visit only asks for the order of the visits.
    first_floor = ap("object_7")  # at(object_7)
    yellow_room = ap("object_6")  # at(object_6)
    c1 = ltl_eventually(yellow_room)  # eventually yellow_room
    c2 = ltl_and(first_floor, c1)  # first_floor and c1
    c3 = ltl_eventually(c2)  # eventually c2
    return c3


def example_4():
    """
    Go to object_10 at last, and avoid object_1.
    """
    # explanation of the instruction:
    # The robot ends up at object_10 at a moment when it is not at object_1.
    landmark_1 = ap("object_10")  # at(object_10)
    blue_room = ap("object_1")  # at(object_1)
    c1 = ltl_not(blue_room)  # not blue_room
    c2 = ltl_and(landmark_1, c1)  # landmark_1 and c1
    c3 = ltl_eventually(c2)  # eventually c2
    return c3


def example_5():
    """
    Avoid go to object_1 until go to object_2.
    """
    # explanation of the instruction:
    # object_1 is avoided until object_2 is reached, and object_2 must be reached; afterwards
    # object_1 is allowed.
    blue_room = ap("object_1")  # at(object_1)
    green_room = ap("object_2")  # at(object_2)
    c1 = ltl_not(blue_room)  # not blue_room
    c2 = ltl_until(c1, green_room)  # c1 until green_room
    return c2


def example_6():
    """
    Go to object_3 at last, and always stay in object_5.
    """
    # explanation of the instruction:
    # object_3 is reached at some point while the robot stays inside object_5 the whole time.
    orange_room = ap("object_3")  # at(object_3)
    red_room = ap("object_5")  # at(object_5)
    c1 = ltl_eventually(orange_room)  # eventually orange_room
    c2 = ltl_always(red_room)  # red_room at every step
    c3 = ltl_and(c1, c2)  # c1 and c2
    return c3


def example_7():
    """
    Go to object_2.
    """
    # explanation of the instruction:
    # object_2 must be reached at some point.
    green_room = ap("object_2")  # at(object_2)
    c1 = ltl_eventually(green_room)  # eventually green_room
    return c1


def example_8():
    """
    Go to object_6, and then object_5 at last.
    """
    # explanation of the instruction:
    # object_6 is reached first and object_5 at some later point; in this domain an ordered
    # visit only asks for the order of the visits.
    yellow_room = ap("object_6")  # at(object_6)
    red_room = ap("object_5")  # at(object_5)
    c1 = ltl_eventually(red_room)  # eventually red_room
    c2 = ltl_and(yellow_room, c1)  # yellow_room and c1
    c3 = ltl_eventually(c2)  # eventually c2
    return c3


def example_9():
    """
    Go to object_2 at last, and avoid object_3.
    """
    # explanation of the instruction:
    # The robot ends up at object_2 at a moment when it is not at object_3.
    green_room = ap("object_2")  # at(object_2)
    orange_room = ap("object_3")  # at(object_3)
    c1 = ltl_not(orange_room)  # not orange_room
    c2 = ltl_and(green_room, c1)  # green_room and c1
    c3 = ltl_eventually(c2)  # eventually c2
    return c3


def example_10():
    """
    Avoid go to object_1 until go to object_4.
    """
    # explanation of the instruction:
    # object_1 is avoided until object_4 is reached, and object_4 must be reached; afterwards
    # object_1 is allowed.
    blue_room = ap("object_1")  # at(object_1)
    purple_room = ap("object_4")  # at(object_4)
    c1 = ltl_not(blue_room)  # not blue_room
    c2 = ltl_until(c1, purple_room)  # c1 until purple_room
    return c2


def example_11():
    """
    Go to object_1 at last, and always stay in object_5.
    """
    # explanation of the instruction:
    # object_1 is reached at some point while the robot stays inside object_5 the whole time.
    blue_room = ap("object_1")  # at(object_1)
    red_room = ap("object_5")  # at(object_5)
    c1 = ltl_eventually(blue_room)  # eventually blue_room
    c2 = ltl_always(red_room)  # red_room at every step
    c3 = ltl_and(c1, c2)  # c1 and c2
    return c3


def example_12():
    """
    Go to object_11.
    """
    # explanation of the instruction:
    # object_11 must be reached at some point.
    landmark_2 = ap("object_11")  # at(object_11)
    c1 = ltl_eventually(landmark_2)  # eventually landmark_2
    return c1


def example_13():
    """
    Go to object_7, and then object_9 at last.
    """
    # explanation of the instruction:
    # object_7 is reached first and object_9 at some later point; in this domain an ordered
    # visit only asks for the order of the visits.
    first_floor = ap("object_7")  # at(object_7)
    third_floor = ap("object_9")  # at(object_9)
    c1 = ltl_eventually(third_floor)  # eventually third_floor
    c2 = ltl_and(first_floor, c1)  # first_floor and c1
    c3 = ltl_eventually(c2)  # eventually c2
    return c3


def example_14():
    """
    Go to object_2 at last, and avoid object_7.
    """
    # explanation of the instruction:
    # The robot ends up at object_2 at a moment when it is not at object_7.
    green_room = ap("object_2")  # at(object_2)
    first_floor = ap("object_7")  # at(object_7)
    c1 = ltl_not(first_floor)  # not first_floor
    c2 = ltl_and(green_room, c1)  # green_room and c1
    c3 = ltl_eventually(c2)  # eventually c2
    return c3


def example_15():
    """
    Avoid go to object_4 until go to object_9.
    """
    # explanation of the instruction:
    # object_4 is avoided until object_9 is reached, and object_9 must be reached; afterwards
    # object_4 is allowed.
    purple_room = ap("object_4")  # at(object_4)
    third_floor = ap("object_9")  # at(object_9)
    c1 = ltl_not(purple_room)  # not purple_room
    c2 = ltl_until(c1, third_floor)  # c1 until third_floor
    return c2


def example_16():
    """
    Go to object_4 at last, and always stay in object_3.
    """
    # explanation of the instruction:
    # object_4 is reached at some point while the robot stays inside object_3 the whole time.
    purple_room = ap("object_4")  # at(object_4)
    orange_room = ap("object_3")  # at(object_3)
    c1 = ltl_eventually(purple_room)  # eventually purple_room
    c2 = ltl_always(orange_room)  # orange_room at every step
    c3 = ltl_and(c1, c2)  # c1 and c2
    return c3


def example_17():
    """
    Go to object_1.
    """
    # explanation of the instruction:
    # object_1 must be reached at some point.
    blue_room = ap("object_1")  # at(object_1)
    c1 = ltl_eventually(blue_room)  # eventually blue_room
    return c1


def example_18():
    """
    Go to object_1, and then object_12 at last.
    """
    # explanation of the instruction:
    # object_1 is reached first and object_12 at some later point; in this domain an ordered
    # visit only asks for the order of the visits.
    blue_room = ap("object_1")  # at(object_1)
    landmark_3 = ap("object_12")  # at(object_12)
    c1 = ltl_eventually(landmark_3)  # eventually landmark_3
    c2 = ltl_and(blue_room, c1)  # blue_room and c1
    c3 = ltl_eventually(c2)  # eventually c2
    return c3


def example_19():
    """
    Go to object_9 at last, and avoid object_2.
    """
    # explanation of the instruction:
    # The robot ends up at object_9 at a moment when it is not at object_2.
    third_floor = ap("object_9")  # at(object_9)
    green_room = ap("object_2")  # at(object_2)
    c1 = ltl_not(green_room)  # not green_room
    c2 = ltl_and(third_floor, c1)  # third_floor and c1
    c3 = ltl_eventually(c2)  # eventually c2
    return c3


def example_20():
    """
    Avoid go to object_3 until go to object_1.
    """
    # explanation of the instruction:
    # object_3 is avoided until object_1 is reached, and object_1 must be reached; afterwards
    # object_3 is allowed.
    orange_room = ap("object_3")  # at(object_3)
    blue_room = ap("object_1")  # at(object_1)
    c1 = ltl_not(orange_room)  # not orange_room
    c2 = ltl_until(c1, blue_room)  # c1 until blue_room
    return c2
