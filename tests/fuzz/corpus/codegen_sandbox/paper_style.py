from ltl_operators import ap # ap(obj)
from ltl_operators import ltl_and, ltl_or, ltl_not, ltl_until, ltl_eventually, ltl_always, ltl_imply
prefix = True

def question():
    """
    Go to object_1, then object_2, and never visit object_3.
    """
    # explanation of the instruction:
    reach_obj_1 = ap("object_1") # reach(object_1)
    reach_obj_2 = ap("object_2") # reach(object_2)
    c1 = ltl_until(ltl_not(reach_obj_2), reach_obj_1)
    c2 = ltl_eventually(reach_obj_2)
    c3 = ltl_always(ltl_not(ap("object_3")))
    return ltl_and(c1, c2, c3)
