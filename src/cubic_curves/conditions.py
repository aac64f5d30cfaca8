"""The names of the end conditions: one vocabulary for the symbolic and the numeric layer.

Each layer derives and computes on its own (one checks the other), but a condition is
called the same in both, so the words are defined here once; both layers may import this
module and nothing else of each other's.

>>> "not-a-knot" in EACH_END, "closed" in EACH_END
(True, False)
"""

END_CONDITIONS = ("natural", "clamped", "closed")
"""What every constructor with ``ends`` accepts (Catmull-Rom, the command line)."""
SPLINE_END_CONDITIONS = ("natural", "clamped", "closed", "not-a-knot", "second-derivative")
"""What `natural_tangents` accepts: these, or a pair (start, end) of `EACH_END`."""
EACH_END = ("natural", "clamped", "not-a-knot", "second-derivative")
"""What one end of a spline may be given on its own (a closed curve has no ends)."""
