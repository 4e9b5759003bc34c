def example_1():
    """
    Look for and pick up object_6 and put them in crate.
    """
    # explanation of the instruction:
    # A task repeated forever: keep scanning (object_1) until object_6 is no longer in view,
    # and object_6 is always picked up again at some point.
    scan = ap("object_1")  # at(object_1)
    non_green_cubes = ap("object_6")  # at(object_6)
    c1 = ltl_not(non_green_cubes)  # not non_green_cubes
    c2 = ltl_until(scan, c1)  # scan until c1
    c3 = ltl_eventually(non_green_cubes)  # eventually non_green_cubes
    c4 = ltl_and(c2, c3)  # c2 and c3
    c5 = ltl_always(c4)  # c4 at every step
    return c5


def example_2():
    """
    Look for and pick up object_4 and put them in crate.
    """
    # explanation of the instruction:
    # A task repeated forever: keep scanning (object_1) until object_4 is no longer in view,
    # and object_4 is always picked up again at some point.
    scan = ap("object_1")  # at(object_1)
    non_blue_cubes = ap("object_4")  # at(object_4)
    c1 = ltl_not(non_blue_cubes)  # not non_blue_cubes
    c2 = ltl_until(scan, c1)  # scan until c1
    c3 = ltl_eventually(non_blue_cubes)  # eventually non_blue_cubes
    c4 = ltl_and(c2, c3)  # c2 and c3
    c5 = ltl_always(c4)  # c4 at every step
    return c5


def example_3():
    """
    Look for and pick up object_2 and put them in crate.
    """
    # explanation of the instruction:
    # A task repeated forever: keep scanning (object_1) until object_2 is no longer in view,
    # and object_2 is always picked up again at some point.
    scan = ap("object_1")  # at(object_1)
    any_cubes = ap("object_2")  # at(object_2)
    c1 = ltl_not(any_cubes)  # not any_cubes
    c2 = ltl_until(scan, c1)  # scan until c1
    c3 = ltl_eventually(any_cubes)  # eventually any_cubes
    c4 = ltl_and(c2, c3)  # c2 and c3
    c5 = ltl_always(c4)  # c4 at every step
    return c5


def example_4():
    """
    Look for and pick up object_5 and put them in crate.
    """
    # explanation of the instruction:
    # A task repeated forever: keep scanning (object_1) until object_5 is no longer in view,
    # and object_5 is always picked up again at some point.
    scan = ap("object_1")  # at(object_1)
    non_yellow_cubes = ap("object_5")  # at(object_5)
    c1 = ltl_not(non_yellow_cubes)  # not non_yellow_cubes
    c2 = ltl_until(scan, c1)  # scan until c1
    c3 = ltl_eventually(non_yellow_cubes)  # eventually non_yellow_cubes
    c4 = ltl_and(c2, c3)  # c2 and c3
    c5 = ltl_always(c4)  # c4 at every step
    return c5


def example_5():
    """
    Look for and pick up object_3 and put them in crate.
    """
    # explanation of the instruction:
    # A task repeated forever: keep scanning (object_1) until object_3 is no longer in view,
    # and object_3 is always picked up again at some point.
    scan = ap("object_1")  # at(object_1)
    non_red_cubes = ap("object_3")  # at(object_3)
    c1 = ltl_not(non_red_cubes)  # not non_red_cubes
    c2 = ltl_until(scan, c1)  # scan until c1
    c3 = ltl_eventually(non_red_cubes)  # eventually non_red_cubes
    c4 = ltl_and(c2, c3)  # c2 and c3
    c5 = ltl_always(c4)  # c4 at every step
    return c5
