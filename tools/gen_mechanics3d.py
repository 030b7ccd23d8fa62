#!/usr/bin/env python3
"""Generates the 3D mechanics component library (models/library/mechanics3d/) and the RRP robot
(models/robot-rrp/robot.bgm) as .bgm files; `ergon format` then puts them in canonical form.

Conventions (see docs/mechanics3d.md): vectors are 3-vector bonds. Translational ports carry the
velocity of a point in the base (inertial) frame and the force on the body; rotational ports the
angular velocity in the base frame and the torque. Power flows into a body through its ports.
Body frames are attached at the centre of mass; a body's orientation R (body -> base) is kept as a
unit quaternion state. Usage: tools/gen_mechanics3d.py BUILD_BIN_DIR
"""
import json
import math
import os
import subprocess
import sys


TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LIB = os.path.join(TOP, "models", "library", "mechanics3d")
ROBOT = os.path.join(TOP, "models", "robot-rrp")


def el(id, kind, x, y, **props):
    e = {"id": id, "kind": kind}
    e.update(props)
    e["position"] = [float(x), float(y)]
    return e


def bond(a, b):
    return {"from": a, "to": b}


def sig(a, b):
    return {"from": a, "to": b}


def par(name, value, unit, description):
    return {"name": name, "value": value, "unit": unit, "description": description}


R_NAMES = ["R11", "R12", "R13", "R21", "R22", "R23", "R31", "R32", "R33"]


def skew_times(Rsym, r):
    """Entries of R * skew(r) as expressions; Rsym[i][k] names, r = (rx, ry, rz) expressions."""
    rx, ry, rz = r
    S = [["0", f"-({rz})", f"({ry})"], [f"({rz})", "0", f"-({rx})"], [f"-({ry})", f"({rx})", "0"]]
    out = []
    for i in range(3):
        row = []
        for j in range(3):
            terms = [f"{Rsym[i][k]}*{S[k][j]}" for k in range(3) if S[k][j] != "0"]
            row.append(" + ".join(terms))
        out.append(row)
    return out


def rigid_body():
    """A rigid body with two point ports a, b and two rotational ports ra, rb."""
    Rs = [[R_NAMES[3 * i + j] for j in range(3)] for i in range(3)]
    elements, bonds, signals = [], [], []
    # External ports.
    elements += [el("a", "port", 0, 0, dim=3), el("b", "port", 0, 200, dim=3),
                 el("ra", "port", 600, 0, dim=3), el("rb", "port", 600, 200, dim=3)]
    # Translation: COM velocity in the base frame, mass, gravity.
    elements += [el("v", "1", 200, 100, dim=3), el("mass", "I", 200, 20, dim=3, I="m", p0="p_init"),
                 el("gravity", "Se", 120, 20, dim=3, e=["m*g[1]", "m*g[2]", "m*g[3]"])]
    bonds += [bond("gravity", "v"), bond("v", "mass")]
    # Rotation: body-frame angular velocity, inertia about the COM, gyroscopic torque w x (J w).
    elements += [el("w", "1", 400, 100, dim=3), el("Irot", "I", 400, 20, dim=3, I="J", p0="h_init"),
                 el("gyro", "R", 480, 20, dim=3, inputs=["p1", "p2", "p3"],
                    e=["f[2]*p3 - f[3]*p2", "f[3]*p1 - f[1]*p3", "f[1]*p2 - f[2]*p1"])]
    bonds += [bond("w", "Irot"), bond("w", "gyro")]
    for k in range(1, 4):
        signals.append(sig(f"Irot.p[{k}]", f"gyro.p{k}"))
    # Rotational ports: base-frame angular velocity w0 = R w, shared by ra and rb.
    elements += [el("w0", "1", 600, 100, dim=3),
                 el("toBody", "MTF", 500, 100, m=[[Rs[j][i] for j in range(3)] for i in range(3)],
                    inputs=R_NAMES)]
    bonds += [bond("ra", "w0"), bond("rb", "w0"), bond("w0", "toBody.p1"), bond("toBody.p2", "w")]
    for n in R_NAMES:
        signals.append(sig(f"rot_{n}", f"toBody.{n}"))
    # Point ports: v_P = v_C + R (w x r_P), force at P acts on the COM and as a torque r x F.
    for p, y in (("a", 0), ("b", 200)):
        r = [f"r{p}[1]", f"r{p}[2]", f"r{p}[3]"]
        elements += [el(f"{p}0", "0", 100, y, dim=3),
                     el(f"arm_{p}", "MTF", 300, y, m=skew_times(Rs, r), inputs=R_NAMES)]
        bonds += [bond(p, f"{p}0"), bond(f"{p}0", "v"), bond("w", f"arm_{p}.p1"), bond(f"arm_{p}.p2", f"{p}0")]
        for n in R_NAMES:
            signals.append(sig(f"rot_{n}", f"arm_{p}.{n}"))
    # Orientation: quaternion q' = 1/2 q (x) (0, w), with a pull back to |q| = 1.
    qd = ["0.5*(-q1*w1 - q2*w2 - q3*w3)", "0.5*(q0*w1 + q2*w3 - q3*w2)",
          "0.5*(q0*w2 - q1*w3 + q3*w1)", "0.5*(q0*w3 + q1*w2 - q2*w1)"]
    for k in range(4):
        elements += [el(f"dq{k}", "expr", 700, 40 * k, inputs=["q0", "q1", "q2", "q3", "w1", "w2", "w3"],
                        expr=f"{qd[k]} + kq*(1 - (q0^2 + q1^2 + q2^2 + q3^2))*q{k}"),
                     el(f"q{k}", "integrator", 800, 40 * k, x0=f"q_init[{k + 1}]")]
        signals.append(sig(f"dq{k}", f"q{k}"))
        for j in range(4):
            signals.append(sig(f"q{j}", f"dq{k}.q{j}"))
        for j in range(1, 4):
            signals.append(sig(f"w.f[{j}]", f"dq{k}.w{j}"))
    # Rotation matrix from the (normalised) quaternion, as signal outputs R11..R33.
    Rq = {"R11": "q0^2 + q1^2 - q2^2 - q3^2", "R12": "2*(q1*q2 - q0*q3)", "R13": "2*(q1*q3 + q0*q2)",
          "R21": "2*(q1*q2 + q0*q3)", "R22": "q0^2 - q1^2 + q2^2 - q3^2", "R23": "2*(q2*q3 - q0*q1)",
          "R31": "2*(q1*q3 - q0*q2)", "R32": "2*(q2*q3 + q0*q1)", "R33": "q0^2 - q1^2 - q2^2 + q3^2"}
    for n, (name, ex) in enumerate(Rq.items()):
        elements += [el(f"rot_{name}", "expr", 900, 30 * n, inputs=["q0", "q1", "q2", "q3"],
                        expr=f"({ex})/(q0^2 + q1^2 + q2^2 + q3^2)"),
                     el(name, "output", 1000, 30 * n)]
        signals.append(sig(f"rot_{name}", name))
        for j in range(4):
            signals.append(sig(f"q{j}", f"rot_{name}.q{j}"))
    # Position of the COM (integrated velocity) and of the points a and b.
    for k in range(1, 4):
        elements.append(el(f"x{k}", "integrator", 200, 300 + 40 * k, x0=f"r_init[{k}]"))
        signals.append(sig(f"v.f[{k}]", f"x{k}"))
    for p in ("a", "b"):
        for i in range(1, 4):
            ex = f"c + R{i}1*r{p}[1] + R{i}2*r{p}[2] + R{i}3*r{p}[3]"
            elements += [el(f"pos_{p}{i}", "expr", 300, 300 + 40 * i, inputs=["c", f"R{i}1", f"R{i}2", f"R{i}3"], expr=ex),
                         el(f"x{p}{i}", "output", 400, 300 + 40 * i)]
            signals.append(sig(f"x{i}", f"pos_{p}{i}.c"))
            for j in range(1, 4):
                signals.append(sig(f"rot_R{i}{j}", f"pos_{p}{i}.R{i}{j}"))
            signals.append(sig(f"pos_{p}{i}", f"x{p}{i}"))
    params = [par("m", 1.0, "kg", "mass"),
              par("J", [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], "kg*m^2",
                  "inertia tensor about the centre of mass, body axes"),
              par("g", [0.0, 0.0, -9.81], "m/s^2", "gravity, base frame"),
              par("ra", [0.0, 0.0, 0.0], "m", "point a relative to the centre of mass, body axes"),
              par("rb", [0.0, 0.0, 0.0], "m", "point b relative to the centre of mass, body axes"),
              par("r_init", [0.0, 0.0, 0.0], "m", "initial centre of mass, base frame"),
              par("q_init", [1.0, 0.0, 0.0, 0.0], "", "initial orientation, unit quaternion (w, x, y, z), body to base"),
              par("p_init", [0.0, 0.0, 0.0], "kg*m/s", "initial momentum m v, base frame"),
              par("h_init", [0.0, 0.0, 0.0], "kg*m^2/s", "initial angular momentum about the centre of mass J w, body axes"),
              par("kq", 1.0, "1/s", "rate at which the quaternion is pulled back to unit length")]
    return {"name": "rigid-body", "description": "Rigid body in 3D: Newton-Euler dynamics with vector bonds, "
            "point ports a and b (base-frame velocity, force), rotational ports ra and rb (base-frame angular "
            "velocity, torque), orientation as a unit quaternion, positions of a and b as outputs xa1..xb3 and "
            "the rotation matrix as outputs R11..R33.",
            "parameters": params, "elements": elements, "bonds": bonds, "signals": signals}


def joint(kind):
    """Revolute or prismatic joint between a parent A (ports pa, ra) and a child B (pb, rb)."""
    elements, bonds, signals = [], [], []
    elements += [el("pa", "port", 0, 0, dim=3), el("pb", "port", 400, 0, dim=3),
                 el("ra", "port", 0, 200, dim=3), el("rb", "port", 400, 200, dim=3),
                 el("drive", "port", 200, 300)]
    for i, n in enumerate(R_NAMES):
        elements.append(el(n, "input", -100, 20 * i))
    # The axis in the base frame: R_A a.
    axis = [[f"R{i}1*axis[1] + R{i}2*axis[2] + R{i}3*axis[3]"] for i in range(1, 4)]
    elements.append(el("ax", "MTF", 200, 250, m=axis, inputs=R_NAMES))
    for n in R_NAMES:
        signals.append(sig(n, f"ax.{n}"))
    bonds.append(bond("drive", "ax.p1"))
    # The joint variable: integral of the joint rate.
    elements += [el("q", "integrator", 300, 300, x0="q_init"), el("value", "output", 350, 300)]
    signals += [sig("drive.f", "q"), sig("q", "value")]
    if kind == "revolute":
        # Points coincide; angular velocities differ by the axis times the joint rate.
        elements += [el("jt", "1", 200, 0, dim=3), el("ja", "1", 100, 200, dim=3), el("jr", "0", 200, 200, dim=3)]
        bonds += [bond("jt", "pa"), bond("jt", "pb"), bond("ja", "ra"), bond("ja", "jr"),
                  bond("ax.p2", "jr"), bond("jr", "rb")]
        desc = ("Revolute joint: the child B turns relative to the parent A about `axis` (parent body axes) "
                "through the joint point; `drive` carries the joint rate and torque, `value` the angle.")
        unit = "rad"
    else:
        # Rotations locked; the child's point slides along the axis: v_B = v_A + R a d' + w x (R a d).
        elements += [el("jr", "1", 200, 200, dim=3), el("ja", "1", 100, 0, dim=3), el("jt", "0", 200, 0, dim=3),
                     el("lever", "MTF", 200, 100, inputs=R_NAMES + ["d"],
                        m=skew_lever())]
        bonds += [bond("jr", "ra"), bond("jr", "rb"), bond("ja", "pa"), bond("ja", "jt"),
                  bond("ax.p2", "jt"), bond("jr", "lever.p1"), bond("lever.p2", "jt"), bond("jt", "pb")]
        for n in R_NAMES:
            signals.append(sig(n, f"lever.{n}"))
        signals.append(sig("q", "lever.d"))
        desc = ("Prismatic joint: the child B slides relative to the parent A along `axis` (parent body axes); "
                "`drive` carries the joint rate and force, `value` the displacement.")
        unit = "m"
    params = [par("axis", [0.0, 0.0, 1.0], "", "unit axis in the parent's body axes"),
              par("q_init", 0.0, unit, "initial joint value")]
    return {"name": f"{kind}-joint", "description": desc, "parameters": params, "elements": elements,
            "bonds": bonds, "signals": signals}


def skew_lever():
    """-skew(c) with c = R a d: the velocity w x c of the sliding point relative to the parent point."""
    c = [f"(R{i}1*axis[1] + R{i}2*axis[2] + R{i}3*axis[3])*d" for i in range(1, 4)]
    # -skew(c) = [[0, c3, -c2], [-c3, 0, c1], [c2, -c1, 0]]
    return [["0", c[2], f"-{c[1]}"], [f"-{c[2]}", "0", c[0]], [c[1], f"-{c[0]}", "0"]]


def fixed_base():
    elements = [el("p", "port", 0, 0, dim=3), el("r", "port", 0, 100, dim=3),
                el("still", "Sf", 100, 0, dim=3, f=[0.0, 0.0, 0.0]),
                el("locked", "Sf", 100, 100, dim=3, f=[0.0, 0.0, 0.0])]
    bonds = [bond("still", "p"), bond("locked", "r")]
    signals = []
    for n in R_NAMES:
        value = 1.0 if n in ("R11", "R22", "R33") else 0.0
        elements += [el(f"c_{n}", "expr", 200, 0, expr=str(value)), el(n, "output", 300, 0)]
        signals.append(sig(f"c_{n}", n))
    return {"name": "fixed-base", "description": "The fixed base: a point port p and a rotational port r "
            "that do not move, and the identity orientation as outputs R11..R33.",
            "elements": elements, "bonds": bonds, "signals": signals}


def free_end():
    elements = [el("p", "port", 0, 0, dim=3), el("nothing", "Se", 100, 0, dim=3, e=[0.0, 0.0, 0.0])]
    return {"name": "free-end", "description": "Closes a port that nothing acts on: zero force or torque.",
            "elements": elements, "bonds": [bond("nothing", "p")]}


def write(doc, path, bin_dir):
    doc = dict(doc)
    doc = {"format": "ergon-bgm", "version": 1, **doc}
    with open(path, "w") as f:
        json.dump(doc, f, indent=2)
    subprocess.run([os.path.join(bin_dir, "ergon"), "format", path], check=True)


def main():
    bin_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(TOP, "build", "bin")
    os.makedirs(LIB, exist_ok=True)
    write(rigid_body(), os.path.join(LIB, "rigid-body.bgm"), bin_dir)
    write(joint("revolute"), os.path.join(LIB, "revolute-joint.bgm"), bin_dir)
    write(joint("prismatic"), os.path.join(LIB, "prismatic-joint.bgm"), bin_dir)
    write(fixed_base(), os.path.join(LIB, "fixed-base.bgm"), bin_dir)
    write(free_end(), os.path.join(LIB, "free-end.bgm"), bin_dir)
    import gen_robot  # noqa: E402  (beside this file)
    write(gen_robot.robot(), os.path.join(ROBOT, "robot.bgm"), bin_dir)


if __name__ == "__main__":
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    main()
