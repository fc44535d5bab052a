from workflows.engines.runinfo import parse_variables

LISTING = """
Info-Info-Info
Variable information:
Variable[  0]: e,                style = index,            def = 0.2
Variable[  1]: scene,            style = string,           def = validation/collision
Variable[  9]: run_t0,           style = timer,            def = \x91\xe1
Variable[ 10]: x1,               style = equal,            def = -0.005-1e-6 -0.005001
Variable[ 12]: guard_kn,         style = equal,            def = 1e5 100000
Variable[ 13]: empty,            style = string,           def =
"""


def test_parse_variables_keeps_user_variables_and_drops_bookkeeping():
    found = parse_variables(LISTING)
    assert found == {"e": "0.2", "scene": "validation/collision",
                     "x1": "-0.005-1e-6 -0.005001", "empty": ""}
