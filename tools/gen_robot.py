"""The paper's RRP robot (../shared/design/reference-robot.md) from the mechanics3d library."""
import math

L1, L2, L3 = 0.093, 0.045, 0.2
RHO = 2710.0


def matmul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(len(B))) for j in range(len(B[0]))] for i in range(len(A))]


def transpose(A):
    return [list(r) for r in zip(*A)]


def rz(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]


def rx(t):
    c, s = math.cos(t), math.sin(t)
    return [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]


def dh(a, alpha, d, theta):
    """Rotation and translation of A = Rz(theta) Tz(d) Tx(a) Rx(alpha)."""
    R = matmul(rz(theta), rx(alpha))
    p = [a * math.cos(theta), a * math.sin(theta), d]
    return R, p


def compose(T1, T2):
    R1, p1 = T1
    R2, p2 = T2
    R = matmul(R1, R2)
    p = [p1[i] + sum(R1[i][k] * p2[k] for k in range(3)) for i in range(3)]
    return R, p


def clean(x):
    return 0.0 if abs(x) < 1e-15 else float(repr(round(x, 15)))


def link_solids():
    """Mass, COM and inertia of each link in its DH frame (reference page table)."""
    # Link 1: cylinder r = 0.020, h = L1, axis y1, y1 in [-L1, 0].
    m1 = RHO * math.pi * 0.020 ** 2 * L1
    ax1 = m1 * 0.020 ** 2 / 2
    tr1 = m1 * (3 * 0.020 ** 2 + L1 ** 2) / 12
    # Link 2: box 0.075 x 0.030 x 0.030, x2 in [-L2 - 0.015, 0.015].
    m2 = RHO * 0.075 * 0.030 * 0.030
    I2x = m2 * (0.030 ** 2 + 0.030 ** 2) / 12
    I2y = m2 * (0.075 ** 2 + 0.030 ** 2) / 12
    # Link 3: cylinder r = 0.008, h = 0.300, axis z3, z3 in [-0.300, 0].
    m3 = RHO * math.pi * 0.008 ** 2 * 0.300
    ax3 = m3 * 0.008 ** 2 / 2
    tr3 = m3 * (3 * 0.008 ** 2 + 0.300 ** 2) / 12
    return [
        (m1, [0.0, -L1 / 2, 0.0], [[tr1, 0, 0], [0, ax1, 0], [0, 0, tr1]]),
        (m2, [-L2 / 2, 0.0, 0.0], [[I2x, 0, 0], [0, I2y, 0], [0, 0, I2y]]),
        (m3, [0.0, 0.0, -0.150], [[tr3, 0, 0], [0, tr3, 0], [0, 0, ax3]]),
    ]


def robot():
    # DH frames at the home pose (theta1 = theta2 = d3 = 0).
    T1 = dh(0.0, math.pi / 2, L1, math.pi / 2)
    T2 = compose(T1, dh(L2, math.pi / 2, 0.0, math.pi / 2))
    T3 = compose(T2, dh(0.0, 0.0, L3, 0.0))
    frames = [T1, T2, T3]
    joint_points = {"j1": [0.0, 0.0, 0.0], "j2": [0.0, 0.0, L1], "j3": list(T2[1])}
    tip = list(T3[1])
    # Bodies: frames parallel to the base at home, origin at the COM.
    bodies = []
    for (m, c, J), (R, p) in zip(link_solids(), frames):
        com = [p[i] + sum(R[i][k] * c[k] for k in range(3)) for i in range(3)]
        Jb = matmul(matmul(R, J), transpose(R))
        bodies.append((m, com, Jb))
    ends = [("j1", "j2"), ("j2", "j3"), ("j3", None)]
    elements, bonds, signals, parameters = [], [], [], []
    parameters += [
        {"name": "L1", "value": L1, "unit": "m", "description": "height of joint 2 above joint 1"},
        {"name": "L2", "value": L2, "unit": "m", "description": "offset of the prismatic axis along link 2"},
        {"name": "L3", "value": L3, "unit": "m", "description": "length from joint 3 to the tip at d3 = 0"},
        {"name": "g", "value": 9.81, "unit": "m/s^2", "description": "gravity, along -z0"},
        {"name": "theta1_amp", "value": -160.0 * math.pi / 180, "unit": "rad", "description": "amplitude of theta1 (Eq. 3)"},
        {"name": "theta2_amp", "value": -30.0 * math.pi / 180, "unit": "rad", "description": "amplitude of theta2 (Eq. 3)"},
        {"name": "d3_amp", "value": -0.150, "unit": "m", "description": "amplitude of d3 (Eq. 3)"},
        {"name": "omega", "value": math.pi / 10, "unit": "rad/s", "description": "angular frequency of Eq. 3"},
    ]
    elements.append({"id": "base", "kind": "component", "ref": "library:mechanics3d/fixed-base.bgm", "position": [0.0, 300.0]})
    for i, ((m, com, J), (a_name, b_name)) in enumerate(zip(bodies, ends), start=1):
        ra = [clean(joint_points[a_name][k] - com[k]) for k in range(3)]
        rb_point = joint_points[b_name] if b_name else tip
        rb = [clean(rb_point[k] - com[k]) for k in range(3)]
        elements.append({"id": f"link{i}", "kind": "component", "ref": "library:mechanics3d/rigid-body.bgm",
                         "set": {"m": clean(m), "J": [[clean(x) for x in row] for row in J],
                                 "g": [0.0, 0.0, "-g"], "ra": ra, "rb": rb,
                                 "r_init": [clean(x) for x in com]},
                         "position": [300.0 * i, 0.0]})
    axes = {1: [0.0, 0.0, 1.0], 2: [1.0, 0.0, 0.0], 3: [0.0, 1.0, 0.0]}
    kinds = {1: "revolute", 2: "revolute", 3: "prismatic"}
    parents = {1: "base", 2: "link1", 3: "link2"}
    rates = {1: "theta1_amp*omega*cos(omega*t)", 2: "theta2_amp*omega*cos(omega*t)", 3: "d3_amp*omega*cos(omega*t)"}
    for i in (1, 2, 3):
        elements.append({"id": f"joint{i}", "kind": "component", "ref": f"library:mechanics3d/{kinds[i]}-joint.bgm",
                         "set": {"axis": axes[i]}, "position": [300.0 * i - 150.0, 0.0]})
        elements.append({"id": f"drive{i}", "kind": "Sf", "f": rates[i], "position": [300.0 * i - 150.0, 150.0]})
        bonds.append({"from": f"drive{i}", "to": f"joint{i}.drive"})
        parent = parents[i]
        if parent == "base":
            bonds += [{"from": f"joint{i}.pa", "to": "base.p"}, {"from": f"joint{i}.ra", "to": "base.r"}]
        else:
            bonds += [{"from": f"joint{i}.pa", "to": f"{parent}.b"}, {"from": f"joint{i}.ra", "to": f"{parent}.rb"}]
        bonds += [{"from": f"joint{i}.pb", "to": f"link{i}.a"}, {"from": f"joint{i}.rb", "to": f"link{i}.ra"}]
        for n in ["R11", "R12", "R13", "R21", "R22", "R23", "R31", "R32", "R33"]:
            signals.append({"from": f"{parent}.{n}", "to": f"joint{i}.{n}"})
    # Link 3's far end is the free tip.
    elements += [{"id": "tip_force", "kind": "component", "ref": "library:mechanics3d/free-end.bgm", "position": [1000.0, 0.0]},
                 {"id": "tip_torque", "kind": "component", "ref": "library:mechanics3d/free-end.bgm", "position": [1000.0, 100.0]}]
    bonds += [{"from": "tip_force.p", "to": "link3.b"}, {"from": "tip_torque.p", "to": "link3.rb"}]
    # Eq. 2 of the paper (the tip from the joint values) as expression blocks, for Fig. 3b.
    eq2 = {
        "x": "(L2*sin(t2) - (L3 + d3)*cos(t2))*sin(t1)",
        "y": "(-L2*sin(t2) + (L3 + d3)*cos(t2))*cos(t1)",
        "z": "L1 + L2*cos(t2) + (L3 + d3)*sin(t2)",
    }
    for k, (axis, formula) in enumerate(eq2.items()):
        elements.append({"id": f"eq2_{axis}", "kind": "expr", "expr": formula, "inputs": ["t1", "t2", "d3"],
                         "position": [1200.0, 100.0 * k]})
        for i, name in ((1, "t1"), (2, "t2"), (3, "d3")):
            signals.append({"from": f"joint{i}.value", "to": f"eq2_{axis}.{name}"})
    # The visual model (ergon-visual, coupled by `ergon run --visual`): the joint values go
    # out at each output time, the tip computed by its scene comes back.
    elements.append({"id": "visual", "kind": "ipc", "inputs": ["theta1", "theta2", "d3"],
                     "returns": ["px", "py", "pz"], "script": "robot.visual", "position": [1200.0, 400.0]})
    for i, name in ((1, "theta1"), (2, "theta2"), (3, "d3")):
        signals.append({"from": f"joint{i}.value", "to": f"visual.{name}"})
    outputs = [
        {"name": "theta1", "expr": "joint1.value", "unit": "rad"},
        {"name": "theta2", "expr": "joint2.value", "unit": "rad"},
        {"name": "d3", "expr": "joint3.value", "unit": "m"},
        {"name": "tau1", "expr": "drive1.e", "unit": "N*m"},
        {"name": "tau2", "expr": "drive2.e", "unit": "N*m"},
        {"name": "F3", "expr": "drive3.e", "unit": "N"},
        {"name": "px", "expr": "link3.xb1", "unit": "m"},
        {"name": "py", "expr": "link3.xb2", "unit": "m"},
        {"name": "pz", "expr": "link3.xb3", "unit": "m"},
        {"name": "ex", "expr": "link3.xb1 - eq2_x", "unit": "m"},
        {"name": "ey", "expr": "link3.xb2 - eq2_y", "unit": "m"},
        {"name": "ez", "expr": "link3.xb3 - eq2_z", "unit": "m"},
        {"name": "pxv", "expr": "visual.px", "unit": "m"},
        {"name": "pyv", "expr": "visual.py", "unit": "m"},
        {"name": "pzv", "expr": "visual.pz", "unit": "m"},
    ]
    # The paper's Fig. 3a-c.
    plots = [
        {"name": "fig3a", "title": "Joint torques and force (Fig. 3a)", "x_label": "t [s]",
         "y_label": "tau1, tau2 [N m]; F3 [N]",
         "series": [{"y": "tau1"}, {"y": "tau2"}, {"y": "F3"}]},
        {"name": "fig3b", "title": "Tip from the model minus Eq. 2 (Fig. 3b)", "x_label": "t [s]",
         "y_label": "error [m]",
         "series": [{"y": "ex", "label": "px - Eq. 2"}, {"y": "ey", "label": "py - Eq. 2"},
                    {"y": "ez", "label": "pz - Eq. 2"}]},
        {"name": "fig3c", "title": "Tip: dynamic model against the visual model (Fig. 3c)", "x_label": "t [s]",
         "y_label": "tip [m]",
         "series": [{"y": "px"}, {"y": "py"}, {"y": "pz"},
                    {"y": "pxv", "label": "px (visual)"}, {"y": "pyv", "label": "py (visual)"},
                    {"y": "pzv", "label": "pz (visual)"}]},
    ]
    return {"name": "robot-rrp", "description": "The RRP manipulator of Damic and Cohodar Husic: two revolute "
            "joints and one prismatic joint driven along Eq. 3 by flow sources; joint efforts and the tip "
            "position from the model's own kinematics.",
            "parameters": parameters, "elements": elements, "bonds": bonds, "signals": signals,
            "outputs": outputs, "plots": plots, "run": {"t_end": 20.0, "step": 0.01, "rtol": 1e-10, "atol": 1e-11}}
