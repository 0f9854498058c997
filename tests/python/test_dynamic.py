"""Dynamics from Python: the same integrators as the CLI. References: the cantilever
frequency beta_1^2 sqrt(EI/(rho A L^4)) (tests/REFERENCES.md) and the static elastica; load
histories given natively and as Python callables must give bit-identical runs."""
import math
import os
import signal
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import slidebeam as sb

BETA1 = 1.875104068711961  # tests/REFERENCES.md, cantilever


def cantilever(n=8, EA=1e4):
    m = sb.Model()
    nodes = m.add_straight_beam((0, 0), (1, 0), n, sb.Section(E=1.0, A=EA, I=1.0, rho=1.0 / EA))
    m.clamp(nodes[0])
    return m, nodes


def test_small_vibration_period_matches_euler_bernoulli():
    # Released from the static deflection under a tiny tip load (mostly mode 1), the tip
    # displacement's zero crossings give the period: 16 elements, 200 steps per period,
    # within 0.2 % of 2 pi / beta_1^2 (mode 2's few per cent shift the crossings slightly).
    m, nodes = cantilever(16)
    m.add_load(nodes[-1], fy=1e-6)
    u0 = sb.solve_static(m, increments=1).displacements[-1]
    free, _ = cantilever(16)
    T1 = 2 * math.pi / BETA1**2
    res = sb.solve_dynamic(free, dt=T1 / 200, t_end=4.2 * T1, u0=u0)
    y = res.displacements[:, -1, 1]
    crossings = [res.t[i - 1] + (res.t[i] - res.t[i - 1]) * y[i - 1] / (y[i - 1] - y[i])
                 for i in range(1, len(y)) if y[i - 1] > 0 >= y[i]]
    assert len(crossings) == 4
    period = (crossings[-1] - crossings[0]) / (len(crossings) - 1)
    assert abs(period / T1 - 1) < 2e-3


def test_python_callable_history_equals_native_history():
    runs = []
    for history in ({"kind": "ramp-constant", "t1": 0.5}, lambda t: min(t / 0.5, 1.0)):
        m, nodes = cantilever(4, EA=1e3)
        m.add_load(nodes[-1], fy=2.0, history=history)
        runs.append(sb.solve_dynamic(m, dt=0.01, t_end=1.0))
    assert np.array_equal(runs[0].displacements, runs[1].displacements)
    assert runs[0].tip()[-1, 2] > 0.3  # a large rotation was reached


def test_damped_run_settles_on_static_solution():
    m, nodes = cantilever(8, EA=1e3)
    m.add_load(nodes[-1], fy=3.0, history={"kind": "constant"})
    m.set_rayleigh_damping(2.0 * 0.3 * BETA1**2, 0.0)  # zeta ~ 0.3 in mode 1
    dyn = sb.solve_dynamic(m, dt=0.02, t_end=25.0, integrator="generalized-alpha", rho_inf=0.8, record_every=50)
    m2, n2 = cantilever(8, EA=1e3)
    m2.add_load(n2[-1], fy=3.0)
    stat = sb.solve_static(m2, increments=10, max_cutbacks=6)
    assert np.allclose(dyn.tip()[-1], stat.tip()[-1], atol=1e-6)


def test_bad_dynamic_input():
    m, nodes = cantilever(2)
    with pytest.raises(sb.InputError, match="analysis.dt: must be a finite number > 0, got -1"):
        sb.solve_dynamic(m, dt=-1.0, t_end=1.0)
    with pytest.raises(sb.InputError, match="integrator"):
        sb.solve_dynamic(m, dt=0.1, t_end=1.0, integrator="euler")
    with pytest.raises(sb.InputError, match=r"v0: must have shape \(3, 3\)"):
        sb.solve_dynamic(m, dt=0.1, t_end=1.0, v0=np.zeros((2, 3)))
    with pytest.raises(sb.InputError, match="history.kind: 'rampp' is not allowed"):
        m.add_load(nodes[-1], fy=1.0, history={"kind": "rampp"})


def test_ctrl_c_raises_keyboard_interrupt_with_partial_result(tmp_path):
    script = tmp_path / "long_run.py"
    script.write_text(textwrap.dedent("""
        import sys
        import slidebeam as sb
        m = sb.Model()
        nodes = m.add_straight_beam((0, 0), (1, 0), 200, sb.Section(E=1.0, A=1e3, I=1.0, rho=1e-3))
        m.clamp(nodes[0])
        m.add_load(nodes[-1], fy=1.0, history={"kind": "constant"})
        print("started", flush=True)
        try:
            sb.solve_dynamic(m, dt=1e-4, t_end=1e4, record_every=1000)
        except KeyboardInterrupt as e:
            print("interrupted", len(e.partial.t), e.partial.t[-1], flush=True)
            sys.exit(0)
        print("finished?!", flush=True)
        sys.exit(1)
    """))
    proc = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "started"
    import time

    time.sleep(1.5)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=20)
    assert proc.returncode == 0, err
    words = out.split()
    assert words[0] == "interrupted"
    assert int(words[1]) >= 1 and float(words[2]) >= 0.0


def test_energy_residual_keyword_in_a_linear_dynamic_run():
    # A linear mass-spring (m = 1, k = 1000, load F = 1 from rest): every Newmark step is a
    # linear solve, so with the absolute energy test "updated" stops at iteration 1 and
    # "current" at iteration 2 (see test_static); both histories are the same linear
    # trapezoidal-rule solution, compared with its closed form: the average-acceleration
    # rule advances the free vibration about u_s = F/k by the Cayley rotation of angle
    # 2 atan(w dt / 2) per step.
    m = sb.Model()
    n = m.add_node(0.0, 0.0)
    m.fix(n, "u2")
    m.fix(n, "theta")
    m.add_spring(n, "u1", 1000.0)
    m.add_point_mass(n, 1.0)
    m.add_load(n, fx=1.0, history={"kind": "constant"})  # (None would be the ramp F t)
    kw = dict(dt=0.01, t_end=0.5, absolute_energy_tolerance=1e-14)
    cur = sb.solve_dynamic(m, **kw)
    upd = sb.solve_dynamic(m, energy_residual="updated", **kw)
    assert set(cur.iterations[1:]) == {2}
    assert set(upd.iterations[1:]) == {1}
    w = math.sqrt(1000.0)
    phase = 2.0 * math.atan(w * 0.01 / 2.0) * np.arange(len(cur.t))
    exact = 1e-3 * (1.0 - np.cos(phase))
    for r in (cur, upd):
        assert np.abs(r.displacements[:, n, 0] - exact).max() < 1e-15
