#!/usr/bin/python3
"""tools/bench-carry-over.py's verdict per gait: a gait that falls on the other server only does
not carry over, whatever its speed before the fall; otherwise the speed ratio decides, for a curve
the ratio of the speeds along the arc.

  bench_carry_over_verdict_test.py SOURCE_DIR"""
import importlib.util
import sys

source = sys.argv[1]
sys.path.insert(0, f"{source}/tools")
spec = importlib.util.spec_from_file_location("bench_carry_over", f"{source}/tools/bench-carry-over.py")
bench = importlib.util.module_from_spec(spec)
spec.loader.exec_module(bench)


def walk(speed_m_s, fell_at_s=None):
    return {"forward_speed_m_s": speed_m_s, "fell": fell_at_s is not None,
            "fell_at_s": -1.0 if fell_at_s is None else fell_at_s}


def curve(forward_speed_m_s, speed_m_s, heading_drift_deg):
    return {**walk(forward_speed_m_s), "speed_m_s": speed_m_s, "heading_drift_deg": heading_drift_deg}


# A right curve on two servers (figures of configs/gaits/curve-right.toml): 0.758 and 0.781 m/s
# along the arc, but 0.331 and 0.256 m/s along the start heading, as it turned 7 deg more.
ours_curve, other_curve = curve(0.331, 0.642, -112.3), curve(0.256, 0.647, -119.1)
if abs(bench.arc_speed_m_s(ours_curve) - 0.758) > 0.001:
    sys.exit(f"arc speed {bench.arc_speed_m_s(ours_curve)}, expected 0.758")

cases = [
    (walk(0.234), walk(0.241, fell_at_s=6.7), "fell on the other server only, at 6.7 s"),
    (walk(0.8), walk(0.78), None),
    (walk(0.8), walk(0.70), "speed ratio 0.875"),
    (walk(0.5, fell_at_s=3.0), walk(0.5, fell_at_s=4.0), None),
    (walk(0.0), walk(0.3), "not measured"),
    ("trial failed: boom", walk(0.3), "not measured"),
]
curve_cases = [
    (ours_curve, other_curve, True, None),
    (ours_curve, other_curve, False, "speed ratio 0.773"),
    (ours_curve, {**other_curve, "speed_m_s": 0.5}, True, "speed ratio 0.796"),
]
failures = [f"shortfall({ours}, {other}) = {got!r}, expected {want!r}"
            for ours, other, want in cases
            if (got := bench.shortfall(ours, other, 0.9)) != want]
failures += [f"shortfall({ours}, {other}, curve={is_curve}) = {got!r}, expected {want!r}"
             for ours, other, is_curve, want in curve_cases
             if (got := bench.shortfall(ours, other, 0.9, is_curve)) != want]
if failures:
    sys.exit("\n".join(failures))
print(f"{len(cases) + len(curve_cases)} verdicts as expected")
