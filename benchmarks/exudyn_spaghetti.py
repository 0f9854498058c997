"""Exudyn model of the reverse spaghetti of section 6.1.1 (issue #8), used by compare_exudyn.py
and exudyn_convergence.py. Not a variable-domain element: the whole strip is meshed with ANCF
Cable2D elements of fixed material length, a sliding clamp (ObjectJointSliding2D with
constrainRotation) sits at the channel exit x = 0, and the rear node (inside the channel) is
driven with x = x_rear0 + V t, its transverse position and slope held.

Mesh: the part of the strip that passes the exit during the run (and the rear part left inside at
t_end) has element length h; the part that is already free at t = 0 (length L0, never passes the
exit) has element length h_free (default h). The error of this model is dominated by the element
that spans the exit (a cubic cannot follow the curvature jump of the clamp: first order in h),
so a coarser free part costs little accuracy.

Initial state (the problem of bench_sliding.cpp): the static deflection under a transverse tip
load f2 (found here by a secant iteration so that Exudyn's own static tip deflection is
`deflection`, as slidebeam does per n), released at t = 0 with slidebeam's default "mesh"
initial velocity: the displacement field is held at fixed S = s/L (s from the exit), so a
material point at arc s has Dw/Dt = V (1 - s/L) w_s (and the same for the axial displacement);
the slope coordinates get the s-derivative of that field; inside the channel everything moves
with V. Derivatives of the static shape at the nodes by central differences of the nodal slopes.
"""
import time

E, A, I, RHO = 68.96e9, 4.3434e-5, 1.059e-11, 3144.3858
L0, V = 0.4255, 0.041
DEFLECTION = 0.01


class Settings:
    def __init__(self, t_end=10.0, dt=1e-3, h=0.02, h_free=None, rear_end=None, rho_inf=0.9, newmark=False,
                 abs_tol=1e-5, rel_tol=1e-8, modified_newton=True, max_iterations=25, adaptive_step=True,
                 output_dt=1e-3, threads=1, symbolic_drive=True, mesh_t_end=None):
        self.t_end, self.dt, self.h = t_end, dt, h
        self.h_free = h if h_free is None else h_free
        self.rear_end = max(0.02, 2.0 * h) if rear_end is None else rear_end  # part inside the channel at t_end (m)
        self.rho_inf, self.newmark = rho_inf, newmark
        self.abs_tol, self.rel_tol, self.modified_newton = abs_tol, rel_tol, modified_newton
        self.max_iterations, self.adaptive_step = max_iterations, adaptive_step
        self.output_dt, self.threads, self.symbolic_drive = output_dt, threads, symbolic_drive
        self.mesh_t_end = t_end if mesh_t_end is None else mesh_t_end  # mesh for this run length (tests)

    def describe(self):
        return dict(t_end=self.t_end, dt=self.dt, h=self.h, h_free=self.h_free, rear_end=self.rear_end,
                    rho_inf=self.rho_inf, newmark=self.newmark, abs_tol=self.abs_tol, rel_tol=self.rel_tol,
                    modified_newton=self.modified_newton, adaptive_step=self.adaptive_step,
                    symbolic_drive=self.symbolic_drive)


def _segments(length, h):
    n = max(1, int(round(length / h)))
    return [length / n] * n


class Model:
    """One Exudyn system; build() once, static(f2) any number of times, dynamic() once."""

    def __init__(self, exu, st):
        self.exu, self.st = exu, st
        exu.SetWriteToConsole(False)  # keep stdout clean for the JSON lines (solver failure banners)
        self.build()

    def build(self):
        exu, st = self.exu, self.st
        from exudyn.itemInterface import (MarkerBodyCable2DCoordinates, MarkerBodyRigid, MarkerNodeCoordinate,
                                          MarkerNodePosition, NodeGenericData, NodePoint2DSlope1,
                                          ObjectANCFCable2D, ObjectConnectorCoordinate, ObjectGround,
                                          ObjectJointSliding2D, Force, NodePointGround, SensorNode)
        passing = V * st.mesh_t_end + st.rear_end  # material that is inside the channel at t = 0
        lengths = _segments(passing, st.h) + _segments(L0, st.h_free)
        self.LB = sum(lengths)
        self.x_rear0 = L0 - self.LB
        self.ne = len(lengths)
        self.SC = exu.SystemContainer()
        mbs = self.mbs = self.SC.AddSystem()
        ground = mbs.AddObject(ObjectGround(referencePosition=[0, 0, 0]))
        x = self.x_rear0
        self.xref = [x]
        self.nodes = [mbs.AddNode(NodePoint2DSlope1(referenceCoordinates=[x, 0.0, 1.0, 0.0]))]
        for le in lengths:
            x += le
            self.xref.append(x)
            self.nodes.append(mbs.AddNode(NodePoint2DSlope1(referenceCoordinates=[x, 0.0, 1.0, 0.0])))
        cables = []
        for i, le in enumerate(lengths):
            cables.append(mbs.AddObject(ObjectANCFCable2D(length=le, massPerLength=RHO * A, bendingStiffness=E * I,
                                                          axialStiffness=E * A,
                                                          nodeNumbers=[self.nodes[i], self.nodes[i + 1]])))
        gnode = mbs.AddNode(NodePointGround(referenceCoordinates=[0, 0, 0]))
        mg = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=gnode, coordinate=0))
        self.state = {"dynamic": False}
        state = self.state

        def offset(mbs_, t, itemNumber, lOffset):  # rear node x = x_rear0 + V t once released
            return V * t if state["dynamic"] else 0.0

        self.offset = offset
        for c in (0, 1, 3):  # rear node: x driven, y and slope_y held
            mc = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=self.nodes[0], coordinate=c))
            if c == 0:
                # symbolic drive: no user function in the static solves (its "time" is the load
                # factor), the symbolic V t (an Exudyn expression tree, no Python call per
                # evaluation) set before the dynamic run
                self.drive = mbs.AddObject(ObjectConnectorCoordinate(
                    markerNumbers=[mg, mc], offsetUserFunction=0 if st.symbolic_drive else offset))
            else:
                mbs.AddObject(ObjectConnectorCoordinate(markerNumbers=[mg, mc]))
        mexit = mbs.AddMarker(MarkerBodyRigid(bodyNumber=ground, localPosition=[0, 0, 0]))
        cmarkers = [mbs.AddMarker(MarkerBodyCable2DCoordinates(bodyNumber=c)) for c in cables]
        offsets = [self.xref[i] - self.x_rear0 for i in range(self.ne)]
        s_exit = -self.x_rear0
        k0 = max(k for k in range(self.ne) if offsets[k] <= s_exit + 1e-12)
        if k0 < self.ne - 1 and abs(offsets[k0 + 1] - s_exit) < 1e-12:
            k0 += 1
        ndata = mbs.AddNode(NodeGenericData(initialCoordinates=[k0, s_exit - offsets[k0]], numberOfDataCoordinates=2))
        mbs.AddObject(ObjectJointSliding2D(markerNumbers=[mexit, cmarkers[k0]], slidingMarkerNumbers=cmarkers,
                                           slidingMarkerOffsets=offsets, nodeNumber=ndata, constrainRotation=True))
        mtip = mbs.AddMarker(MarkerNodePosition(nodeNumber=self.nodes[-1]))
        self.load = mbs.AddLoad(Force(markerNumber=mtip, loadVector=[0, 0, 0]))
        self.sensor = mbs.AddSensor(SensorNode(nodeNumber=self.nodes[-1], storeInternal=True,
                                               outputVariableType=exu.OutputVariableType.Position))
        mbs.Assemble()
        self.ss = self._settings()

    def _settings(self):
        exu, st = self.exu, self.st
        ss = exu.SimulationSettings()
        ss.linearSolver.solverType = exu.LinearSolverType.EigenSparse
        ss.parallel.numberOfThreads = st.threads
        ss.solution.file.write = False
        ss.displayComputationTime = False
        ss.displayStatistics = False
        ss.staticSolver.numberOfLoadSteps = 10
        ss.staticSolver.newton.absoluteTolerance = st.abs_tol * 1e-3
        ss.staticSolver.verboseMode = 0
        ti = ss.timeIntegration
        ti.verboseMode = 0
        ti.newton.absoluteTolerance = st.abs_tol
        ti.newton.relativeTolerance = st.rel_tol
        ti.newton.useModifiedNewton = st.modified_newton
        ti.newton.maxIterations = st.max_iterations
        ti.adaptiveStep = st.adaptive_step
        ti.generalizedAlpha.spectralRadius = st.rho_inf
        if st.newmark:
            ti.generalizedAlpha.useNewmark = True
            ti.generalizedAlpha.newmarkBeta = 0.25
            ti.generalizedAlpha.newmarkGamma = 0.5
        return ss

    def tip(self):
        return self.mbs.GetNodeOutput(self.nodes[-1], self.exu.OutputVariableType.Position)[1]

    def static(self, f2):
        exu, mbs = self.exu, self.mbs
        mbs.SetLoadParameter(self.load, "loadVector", [0, f2, 0])
        self.state["dynamic"] = False
        # The static absolute tolerance abs_tol * 1e-3 is below round-off for short elements
        # (h <~ 2e-3: EA/h ~ 1e9 N/m); retry with abs_tol * 1e-1, then * 10 (static tip to ~4e-6 relative).
        tols = [t for t in (self.st.abs_tol * 1e-3, self.st.abs_tol * 1e-1, self.st.abs_tol * 10.0)
                if t >= getattr(self.st, "static_tol", 0.0)]  # start at the tolerance that worked before
        for tol in tols:
            self.ss.staticSolver.newton.absoluteTolerance = tol
            mbs.systemData.SetODE2Coordinates(coordinates=[0.0] * mbs.systemData.ODE2Size(),
                                              configuration=exu.ConfigurationType.Initial)
            try:
                ok = exu.SolveStatic(mbs, self.ss, updateInitialValues=True)
            except RuntimeError:  # SolveStatic raises when Newton fails
                ok = False
            if ok:
                self.static_tol = tol
                return self.tip()
        raise RuntimeError("Exudyn static solve failed (f2 = %g)" % f2)

    def preload_for_deflection(self, deflection=DEFLECTION):
        """Secant on f2 from the linear cantilever P L^3/(3 EI), as bench_sliding.cpp does."""
        fa = 3.0 * E * I * deflection / L0 ** 3
        da = self.static(fa)
        fb = fa * deflection / da
        db = self.static(fb)
        for _ in range(10):
            if abs(db - deflection) <= 1e-7 * deflection:
                break
            fc = fb + (deflection - db) * (fb - fa) / (db - da)
            fa, da, fb = fb, db, fc
            db = self.static(fb)
        return fb, db

    def initial_velocity(self):
        """Slidebeam's "mesh" convention (module docstring) on the static state now in the system."""
        import numpy as np
        exu, mbs = self.exu, self.mbs
        u = np.array(mbs.systemData.GetODE2Coordinates())
        L = L0
        idx = [mbs.GetNodeODE2Index(nd) for nd in self.nodes]
        # nodal slopes r'_x = 1 + u1_s, r'_y = w_s of the static state
        sx = np.array([1.0 + u[i + 2] for i in idx])
        sy = np.array([u[i + 3] for i in idx])
        s = np.array(self.xref)  # material arc from the exit at t = 0 (reference x)
        v = np.zeros(len(u))
        n = len(s)
        for k in range(n):
            i = idx[k]
            v[i] = V
            if s[k] <= 1e-12:
                continue
            # u1_s = r'_x - 1, w_s = r'_y (per unit material length); second derivatives by central differences
            km, kp = max(k - 1, 0), min(k + 1, n - 1)
            dxx = (sx[kp] - sx[km]) / (s[kp] - s[km])
            dyy = (sy[kp] - sy[km]) / (s[kp] - s[km])
            f = 1.0 - s[k] / L
            v[i] += V * f * (sx[k] - 1.0)
            v[i + 1] = V * f * sy[k]
            v[i + 2] = V * (f * dxx - (sx[k] - 1.0) / L)
            v[i + 3] = V * (f * dyy - sy[k] / L)
        mbs.systemData.SetODE2Coordinates(coordinates=u, configuration=exu.ConfigurationType.Initial)
        mbs.systemData.SetODE2Coordinates_t(coordinates=v, configuration=exu.ConfigurationType.Initial)

    def dynamic(self, f2):
        """Static solve under f2, release, integrate to t_end. Returns (rows [(t, tip_y)], cpu_s, wall_s,
        static_tip, stats). The time covers the static solve and the dynamic run (not the secant)."""
        exu, st, mbs, ss = self.exu, self.st, self.mbs, self.ss
        w0, c0 = time.perf_counter(), time.process_time()
        y_static = self.static(f2)
        self.initial_velocity()
        mbs.SetLoadParameter(self.load, "loadVector", [0, 0, 0])
        self.state["dynamic"] = True
        if st.symbolic_drive and not hasattr(self, "_sym"):
            from exudyn.utilities import CreateSymbolicUserFunction

            def drive(mbs_, t, itemNumber, lOffset):
                return V * t

            self._sym = CreateSymbolicUserFunction(mbs, drive, "offsetUserFunction", self.drive)
            mbs.SetObjectParameter(self.drive, "offsetUserFunction", self._sym)
        ss.timeIntegration.numberOfSteps = int(round(st.t_end / st.dt))
        ss.timeIntegration.endTime = st.t_end
        ss.solution.sensors.writePeriod = max(st.output_dt, st.dt)
        try:
            ok = exu.SolveDynamic(mbs, ss, showHints=False)
        except RuntimeError:  # SolveDynamic raises when Newton fails below the minimum step
            ok = False
        wall, cpu = time.perf_counter() - w0, time.process_time() - c0
        data = mbs.GetSensorStoredData(self.sensor)
        rows = [(float(r[0]), float(r[2])) for r in data]
        stats = {"completed": bool(ok) and rows[-1][0] >= st.t_end - 1e-9}
        try:
            it = mbs.sys["dynamicSolver"].it
            stats.update(newton_iterations=int(it.newtonStepsCount), jacobians=int(it.newtonJacobiCount),
                         steps=int(it.currentStepIndex), rejected_modified_newton=int(it.rejectedModifiedNewtonSteps))
        except Exception:  # noqa: BLE001  (solver statistics are optional)
            pass
        return rows, cpu, wall, y_static, stats


def errors(rows, ref, t_end):
    """Accuracy of a tip history against the reference (both [(t, y)]):
    e_hist = max over the reference grid of |y(t) - y_ref(t)| / max |y_ref| (0 <= t <= t_end),
    e_amp  = (A - A_ref) / A_ref with A = max |y| over t_end - 2 s <= t <= t_end,
    e_hist_1s = e_hist over 0 <= t <= 1 s only. Incomplete runs: None."""
    import bisect
    if rows[-1][0] < t_end - 1e-9:
        return None
    rows = [r for r in rows if r[0] <= t_end + 1e-9]
    ref = [r for r in ref if r[0] <= t_end + 1e-9]
    ts = [r[0] for r in rows]
    amp = max(abs(y) for _, y in ref)
    dev = dev1 = 0.0
    for t, yr in ref:
        k = bisect.bisect_left(ts, t - 1e-12)
        if k >= len(ts):
            break
        if abs(ts[k] - t) <= 1e-12 or k == 0:
            y = rows[k][1]
        else:
            (t0, y0), (t1, y1) = rows[k - 1], rows[k]
            y = y0 + (y1 - y0) * (t - t0) / (t1 - t0)
        dev = max(dev, abs(y - yr))
        if t <= 1.0 + 1e-9:
            dev1 = max(dev1, abs(y - yr))
    last = lambda rr: max(abs(y) for t, y in rr if t >= t_end - 2.0 - 1e-9)
    a, ar = last(rows), last(ref)
    return {"e_hist": dev / amp, "e_hist_1s": dev1 / amp, "e_amp": (a - ar) / ar, "amp_last2": a}


def read_tip_csv(path):
    """(t, tip_deflection) rows of a slidebeam CSV (the CLI's or bench_sliding --tip)."""
    rows = []
    with open(path) as f:
        c = next(f).strip().split(",").index("tip_deflection")
        for s in f:
            p = s.split(",")
            rows.append((float(p[0]), float(p[c])))
    return rows
