"""Study 001's claim: rotation control keeps a poured heap of spheres (mu = 0.7) steep."""

from workflows.checks.reference import load
from workflows.checks.validation import heap_angles


def test_rotation_control_steepens_the_heap_by_at_least_8_degrees(out):
    reference = load("heap")
    angles = heap_angles(out, seed=reference["seed"])
    print(f"angle of repose: free rotation {angles['free']:.1f} deg, "
          f"rotation/retard (CS3 bb) {angles['retarded']:.1f} deg")
    # the free heap's angle is the reference seed's (tests/reference/heap.yaml), within the seeds' scatter
    free = reference["quantities"]["angle_free"]
    assert abs(angles["free"] - free["reference"]) <= free["tolerance"]
    assert angles["retarded"] - angles["free"] >= 8.0
