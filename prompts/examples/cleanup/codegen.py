def example_1():
    """
    Go to object_4, and do not ever go to object_1.
    """
    # explanation of the instruction:
    # object_4 is reached at some point and object_1 is never entered.
    green_room = ap("object_4")  # at(object_4)
    blue_room = ap("object_1")  # at(object_1)
    c1 = ltl_eventually(green_room)  # eventually green_room
    c2 = ltl_not(blue_room)  # not blue_room
    c3 = ltl_always(c2)  # c2 at every step
    c4 = ltl_and(c1, c3)  # c1 and c3
    return c4


def example_2():
    """
    Go to object_1.
    """
    # explanation of the instruction:
    # object_1 must be reached at some point.
    blue_room = ap("object_1")  # at(object_1)
    c1 = ltl_eventually(blue_room)  # eventually blue_room
    return c1


def example_3():
    """
    Go to object_1 first, and then go to object_2.
    """
    # explanation of the instruction:
    # object_1 is reached first and object_2 at some later point; in this domain an ordered
    # visit only asks for the order of the visits.
    blue_room = ap("object_1")  # at(object_1)
    red_room = ap("object_2")  # at(object_2)
    c1 = ltl_eventually(red_room)  # eventually red_room
    c2 = ltl_and(blue_room, c1)  # blue_room and c1
    c3 = ltl_eventually(c2)  # eventually c2
    return c3


def example_4():
    """
    Go to object_4 or go to object_3 to finally go to object_1.
    """
    # explanation of the instruction:
    # First either object_4 or object_3 is reached, and object_1 at some point after that.
    green_room = ap("object_4")  # at(object_4)
    yellow_room = ap("object_3")  # at(object_3)
    blue_room = ap("object_1")  # at(object_1)
    c1 = ltl_or(green_room, yellow_room)  # green_room or yellow_room
    c2 = ltl_eventually(blue_room)  # eventually blue_room
    c3 = ltl_and(c1, c2)  # c1 and c2
    c4 = ltl_eventually(c3)  # eventually c3
    return c4


def example_5():
    """
    Go to object_4, and do not ever go to object_2.
    """
    # explanation of the instruction:
    # object_4 is reached at some point and object_2 is never entered.
    green_room = ap("object_4")  # at(object_4)
    red_room = ap("object_2")  # at(object_2)
    c1 = ltl_eventually(green_room)  # eventually green_room
    c2 = ltl_not(red_room)  # not red_room
    c3 = ltl_always(c2)  # c2 at every step
    c4 = ltl_and(c1, c3)  # c1 and c3
    return c4


def example_6():
    """
    Go to object_3.
    """
    # explanation of the instruction:
    # object_3 must be reached at some point.
    yellow_room = ap("object_3")  # at(object_3)
    c1 = ltl_eventually(yellow_room)  # eventually yellow_room
    return c1


def example_7():
    """
    Go to object_3 first, and then go to object_2.
    """
    # explanation of the instruction:
    # object_3 is reached first and object_2 at some later point; in this domain an ordered
    # visit only asks for the order of the visits.
    yellow_room = ap("object_3")  # at(object_3)
    red_room = ap("object_2")  # at(object_2)
    c1 = ltl_eventually(red_room)  # eventually red_room
    c2 = ltl_and(yellow_room, c1)  # yellow_room and c1
    c3 = ltl_eventually(c2)  # eventually c2
    return c3


def example_8():
    """
    Go to object_1 or go to object_3 to finally go to object_2.
    """
    # explanation of the instruction:
    # First either object_1 or object_3 is reached, and object_2 at some point after that.
    blue_room = ap("object_1")  # at(object_1)
    yellow_room = ap("object_3")  # at(object_3)
    red_room = ap("object_2")  # at(object_2)
    c1 = ltl_or(blue_room, yellow_room)  # blue_room or yellow_room
    c2 = ltl_eventually(red_room)  # eventually red_room
    c3 = ltl_and(c1, c2)  # c1 and c2
    c4 = ltl_eventually(c3)  # eventually c3
    return c4


def example_9():
    """
    Go to object_4, and do not ever go to object_3.
    """
    # explanation of the instruction:
    # object_4 is reached at some point and object_3 is never entered.
    green_room = ap("object_4")  # at(object_4)
    yellow_room = ap("object_3")  # at(object_3)
    c1 = ltl_eventually(green_room)  # eventually green_room
    c2 = ltl_not(yellow_room)  # not yellow_room
    c3 = ltl_always(c2)  # c2 at every step
    c4 = ltl_and(c1, c3)  # c1 and c3
    return c4


def example_10():
    """
    Go to object_4.
    """
    # explanation of the instruction:
    # object_4 must be reached at some point.
    green_room = ap("object_4")  # at(object_4)
    c1 = ltl_eventually(green_room)  # eventually green_room
    return c1


def example_11():
    """
    Go to object_4 first, and then go to object_1.
    """
    # explanation of the instruction:
    # object_4 is reached first and object_1 at some later point; in this domain an ordered
    # visit only asks for the order of the visits.
    green_room = ap("object_4")  # at(object_4)
    blue_room = ap("object_1")  # at(object_1)
    c1 = ltl_eventually(blue_room)  # eventually blue_room
    c2 = ltl_and(green_room, c1)  # green_room and c1
    c3 = ltl_eventually(c2)  # eventually c2
    return c3


def example_12():
    """
    Go to object_2 or go to object_3 to finally go to object_4.
    """
    # explanation of the instruction:
    # First either object_2 or object_3 is reached, and object_4 at some point after that.
    red_room = ap("object_2")  # at(object_2)
    yellow_room = ap("object_3")  # at(object_3)
    green_room = ap("object_4")  # at(object_4)
    c1 = ltl_or(red_room, yellow_room)  # red_room or yellow_room
    c2 = ltl_eventually(green_room)  # eventually green_room
    c3 = ltl_and(c1, c2)  # c1 and c2
    c4 = ltl_eventually(c3)  # eventually c3
    return c4
