def question():
    x = ltl_release(ap('a'), ap('b'))
    while True:
        pass
    return ltl_until(a, b, c)
