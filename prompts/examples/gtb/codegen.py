def example_1():
    """
    Complete object_1, then complete object_2.
    """
    # explanation of the instruction:
    # Two objectives in a fixed order: object_1 is reached first and object_2 some time after
    # it. Walking over object_2 earlier does not complete it, so it is not forbidden.
    first = ap("object_1")  # at(object_1)
    second = ap("object_2")  # at(object_2)
    c1 = ltl_eventually(second)  # object_2 at some point ...
    c2 = ltl_eventually(ltl_and(first, c1))  # ... after object_1
    return c2


def example_2():
    """
    Complete object_1, then complete object_2, then complete object_3, then complete object_4.
    """
    # explanation of the instruction:
    # Four objectives, each reached after the previous one. The formula nests one eventually
    # per objective, built from the last objective backwards.
    objectives = [ap(f"object_{i}") for i in range(1, 5)]  # object_1 .. object_4, in order
    task = ltl_eventually(objectives[-1])  # the last objective
    for obj in reversed(objectives[:-1]):  # earlier objectives wrap the later ones
        task = ltl_eventually(ltl_and(obj, task))  # obj, then everything after it
    return task


def example_3():
    """
    Complete object_2 and object_3 in any order, then complete object_1.
    """
    # explanation of the instruction:
    # object_2 and object_3 are both reached before object_1 is completed; their own order is
    # free. object_1 counts only once both have been reached.
    a = ap("object_2")  # at(object_2)
    b = ap("object_3")  # at(object_3)
    last = ap("object_1")  # at(object_1)
    after_a = ltl_eventually(ltl_and(a, ltl_eventually(ltl_and(b, ltl_eventually(last)))))  # a, b, last
    after_b = ltl_eventually(ltl_and(b, ltl_eventually(ltl_and(a, ltl_eventually(last)))))  # b, a, last
    task = ltl_or(after_a, after_b)  # either order of the first two
    return task
