def example_1():
    """
    Reach object_2 and object_1.
    """
    # explanation of the instruction:
    # object_1 and object_2 must both be reached at some point; the instruction gives no
    # order, so either may come first.
    reach_obj_2 = ap("object_2")  # reach(object_2)
    reach_obj_1 = ap("object_1")  # reach(object_1)
    c1 = ltl_eventually(reach_obj_2)  # Reach object_2 ...
    c2 = ltl_eventually(reach_obj_1)  # ... and reach object_1
    c3 = ltl_and(c1, c2)  # both must happen
    return c3


def example_2():
    """
    Go to object_3, then go to object_1.
    """
    # explanation of the instruction:
    # object_3 is visited first and object_1 afterwards. "Then" fixes the order, so object_1
    # must not be reached before object_3 has been reached.
    obj_3 = ap("object_3")  # at(object_3)
    obj_1 = ap("object_1")  # at(object_1)
    later = ltl_eventually(ltl_and(obj_3, ltl_eventually(obj_1)))  # object_3, later object_1
    not_before = ltl_until(ltl_not(obj_1), obj_3)  # no object_1 until object_3 is reached
    c = ltl_and(later, not_before)  # the visit order of the instruction
    return c


def example_3():
    """
    Go to object_4 and avoid object_2.
    """
    # explanation of the instruction:
    # object_4 must be reached at some point, and object_2 must never be approached, before or
    # after reaching object_4.
    goal = ap("object_4")  # at(object_4)
    avoid = ap("object_2")  # at(object_2)
    c1 = ltl_eventually(goal)  # Go to object_4
    c2 = ltl_always(ltl_not(avoid))  # never be at object_2
    c3 = ltl_and(c1, c2)  # both constraints hold
    return c3


def example_4():
    """
    Visit object_1, object_5 and object_2 in this order, and do not go near object_3.
    """
    # explanation of the instruction:
    # A sequence of three visits: object_1 first, then object_5, then object_2. Each later
    # object must not be reached before the one before it. object_3 is avoided throughout.
    order = [ap("object_1"), ap("object_5"), ap("object_2")]  # the visits, in order
    avoid = ap("object_3")  # at(object_3)
    task = ltl_eventually(order[-1])  # the last visit
    for i in range(len(order) - 2, -1, -1):  # wrap the earlier visits around it
        task = ltl_eventually(ltl_and(order[i], task))  # order[i], then the rest
    constraints = [task]  # every constraint of the task
    for i in range(len(order) - 1):  # no visit before its predecessor
        constraints.append(ltl_until(ltl_not(order[i + 1]), order[i]))  # order kept
    constraints.append(ltl_always(ltl_not(avoid)))  # never near object_3
    result = constraints[0]  # combine all constraints
    for c in constraints[1:]:  # one conjunction at a time
        result = ltl_and(result, c)  # every constraint must hold
    return result


def example_5():
    """
    Go to object_2 if you pass by object_6, otherwise go to object_4.
    """
    # explanation of the instruction:
    # A condition on the route: if object_6 is ever reached, object_2 must be reached as
    # well; if object_6 is never reached, object_4 must be reached instead.
    cond = ap("object_6")  # at(object_6)
    then_goal = ap("object_2")  # at(object_2)
    else_goal = ap("object_4")  # at(object_4)
    passed = ltl_eventually(cond)  # object_6 is reached at some point
    c1 = ltl_imply(passed, ltl_eventually(then_goal))  # if so, go to object_2
    c2 = ltl_imply(ltl_not(passed), ltl_eventually(else_goal))  # if not, go to object_4
    c3 = ltl_and(c1, c2)  # both cases are covered
    return c3


def example_6():
    """
    Stay away from object_1 until you have reached object_3, then go to object_1 or object_7.
    """
    # explanation of the instruction:
    # object_1 is forbidden only until object_3 is reached. After object_3, the robot goes to
    # either object_1 or object_7; one of the two is enough.
    obj_1 = ap("object_1")  # at(object_1)
    obj_3 = ap("object_3")  # at(object_3)
    obj_7 = ap("object_7")  # at(object_7)
    c1 = ltl_until(ltl_not(obj_1), obj_3)  # avoid object_1 until object_3
    either = ltl_or(obj_1, obj_7)  # object_1 or object_7
    c2 = ltl_eventually(ltl_and(obj_3, ltl_eventually(either)))  # after object_3, either one
    c3 = ltl_and(c1, c2)  # the whole task
    return c3


def example_7():
    """
    I want to relax after dinner: have it at object_1, then sit down to watch object_3.
    """
    # explanation of the instruction:
    # Dinner happens at object_1 and watching means being at object_3. "After dinner" fixes
    # the order: object_1 first, then object_3, and object_3 is not reached before object_1.
    table = ap("object_1")  # at(object_1): dinner
    tv = ap("object_3")  # at(object_3): watch
    later = ltl_eventually(ltl_and(table, ltl_eventually(tv)))  # table, later tv
    not_before = ltl_until(ltl_not(tv), table)  # no tv before the table
    c = ltl_and(later, not_before)  # dinner, then television
    return c


def example_8():
    """
    Keep visiting object_2 and object_5 again and again.
    """
    # explanation of the instruction:
    # A patrol: at every point in time, both objects are visited again in the future.
    obj_2 = ap("object_2")  # at(object_2)
    obj_5 = ap("object_5")  # at(object_5)
    c1 = ltl_always(ltl_eventually(obj_2))  # object_2 infinitely often
    c2 = ltl_always(ltl_eventually(obj_5))  # object_5 infinitely often
    c3 = ltl_and(c1, c2)  # patrol both
    return c3
