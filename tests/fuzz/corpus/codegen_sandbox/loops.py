def seq(objs, strict=False):
    f = None
    for o in reversed(objs):
        f = ltl_eventually(ap(o) if f is None else ltl_and(ap(o), f))
    return f

def question():
    objs = [f"object_{i}" for i in range(1, 4)]
    pairs = list(zip(objs, objs[1:]))
    guards = [ltl_until(ltl_not(ap(b)), ap(a)) for a, b in pairs if a != b]
    names = "{}_{}".format("x", len(objs)).upper().lower()
    parts = []
    for i, g in enumerate(guards):
        if i % 2 == 0:
            parts.append(g)
        else:
            parts += [ltl_next(g)]
    return ltl_and(seq(objs), *parts, ltl_or([ap(names), ap('y')]), ltl_equiv(True, ap('z')))
