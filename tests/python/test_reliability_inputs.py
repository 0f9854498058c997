"""Input checks of issue #9 not covered elsewhere, through `validate_case` (the path
the CLI's `validate` and `run` take before any output is written): angles in case files
are degrees, range-checked where a value in radians would be ambiguous; a frame dynamic
case needs dt > 0, t_end > t_start and an end time reachable in at most 1e9 steps. The
expected messages are the validators' contract (docs/reliability.md), not run output."""
import tomllib

import pytest

import slidebeam as sb


def example(name):
    return tomllib.loads(sb.example_text(name))


def input_error(case):
    with pytest.raises(sb.InputError) as info:
        sb.validate_case(case)
    return str(info.value)


@pytest.mark.parametrize("angle,expect", [
    (0.0, "mesh.angle: must be non-zero and within [-360, 360] degrees, got 0"),
    (400.0, "mesh.angle: must be non-zero and within [-360, 360] degrees, got 400"),
    (-361.0, "mesh.angle: must be non-zero and within [-360, 360] degrees, got -361"),
    (float("nan"), "mesh.angle: must be a finite number, got nan"),
])
def test_frame3d_arc_angle_is_degrees_and_range_checked(angle, expect):
    case = example("bend45")
    case["mesh"]["angle"] = angle
    assert input_error(case) == expect


def test_sliding_channel_angle_must_be_finite():
    for bad in (float("inf"), float("nan")):
        case = example("reverse-spaghetti")
        case["channel"] = {"angle": bad}
        with pytest.raises(sb.InputError, match=r"^channel\.angle: must be a finite number, got"):
            sb.validate_case(case)


@pytest.mark.parametrize("key,value,expect", [
    ("dt", 0.0, "analysis.dt: must be a finite number > 0, got 0"),
    ("dt", -1e-3, "analysis.dt: must be a finite number > 0, got -0.001"),
    ("dt", float("nan"), "analysis.dt: must be a finite number > 0, got nan"),
    ("dt", 1e-15, "analysis.dt: more than 1e9 steps to reach t_end: increase dt"),
    ("t_end", -1.0, "analysis.t_end: must be greater than the start time 0, got -1"),
    ("t_end", 0.0, "analysis.t_end: must be greater than the start time 0, got 0"),
    ("t_end", float("inf"), "analysis.t_end: must be a finite number, got inf"),
])
def test_frame_dynamic_time_span_is_checked(key, value, expect):
    case = example("cantilever-ramp")
    case["analysis"][key] = value
    assert input_error(case) == expect
