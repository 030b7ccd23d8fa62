#!/usr/bin/env python3
"""Generates the mechanics3d example models of this directory from the mechanics3d library
(models/library/mechanics3d/, see tools/gen_mechanics3d.py for its ports and conventions):

  double-pendulum.bgm  two rods on revolute joints about x, gravity -z, undriven joints,
                       released at rest from the joint angles theta1_0, theta2_0
  tumbling-body.bgm    a free box with distinct principal inertias spinning near its
                       intermediate axis (the Dzhanibekov effect), no gravity

Every initial condition is written as an expression of the models' top-level parameters, so
`--set theta1_0=...` keeps the joints and the bodies consistent. `ergon format` then puts the
files in canonical form. Usage: generate.py [BUILD_BIN_DIR] (default build/bin).
"""
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))

R_NAMES = ["R11", "R12", "R13", "R21", "R22", "R23", "R31", "R32", "R33"]


def par(name, value, unit, description):
    return {"name": name, "value": value, "unit": unit, "description": description}


def comp(id, ref, x, y, **set_):
    e = {"id": id, "kind": "component", "ref": f"library:mechanics3d/{ref}.bgm"}
    if set_:
        e["set"] = set_
    e["position"] = [float(x), float(y)]
    return e


def bond(a, b):
    return {"from": a, "to": b}


def out(name, expr, unit):
    return {"name": name, "expr": expr, "unit": unit}


def dot3(a, b):
    """a[1]*b[1] + a[2]*b[2] + a[3]*b[3] for element-name prefixes a, b (1-based vectors)."""
    return " + ".join(f"{a}[{k}]*{b}[{k}]" for k in range(1, 4))


def kinetic(body):
    """Kinetic energy of a rigid-body instance from its momenta: p.p/(2m) + 1/2 w.(J w), with
    p = mass.p (base frame), J w = Irot.p and w = w.f (body axes)."""
    return f"({dot3(body + '.mass.p', body + '.mass.p')})/(2*m) + 0.5*({dot3(body + '.w.f', body + '.Irot.p')})"


def double_pendulum():
    # Parameters [SI units]: two equal rods (thin solid cylinders) hanging along -z at angle 0.
    params = [
        par("m", 0.5, "kg", "mass of each rod"),
        par("L", 0.3, "m", "length of each rod (joint to joint)"),
        par("rad", 0.01, "m", "radius of the rods"),
        par("Jt", "m*(3*rad^2 + L^2)/12", "kg*m^2", "transverse inertia of a rod about its centre"),
        par("Ja", "m*rad^2/2", "kg*m^2", "axial inertia of a rod"),
        par("g", 9.81, "m/s^2", "gravity, along -z"),
        par("theta1_0", 0.5, "rad", "initial angle of joint 1 (rod 1 from -z towards +y, about x)"),
        par("theta2_0", 0.3, "rad", "initial angle of joint 2 (rod 2 relative to rod 1, about x)"),
    ]
    # Initial poses: rod 1 turned by theta1_0 about x, rod 2 by theta1_0 + theta2_0 (both joint
    # axes are x, and rod 1's x axis stays the base x axis). R_x(a) (0, 0, -l) = (0, l sin a,
    # -l cos a); quaternion of R_x(a): (cos(a/2), sin(a/2), 0, 0).
    a1, a2 = "theta1_0", "(theta1_0 + theta2_0)"
    J = [["Jt", 0.0, 0.0], [0.0, "Jt", 0.0], [0.0, 0.0, "Ja"]]
    rod = {"m": "m", "J": J, "g": [0.0, 0.0, "-g"], "ra": [0.0, 0.0, "L/2"], "rb": [0.0, 0.0, "-L/2"]}
    elements = [comp("base", "fixed-base", 0, 300)]
    # Rod 1: centre at R_x(theta1_0) (0, 0, -L/2), at rest.
    elements.append(comp("link1", "rigid-body", 300, 0, **rod,
                         r_init=[0.0, f"L/2*sin({a1})", f"-L/2*cos({a1})"],
                         q_init=[f"cos({a1}/2)", f"sin({a1}/2)", 0.0, 0.0]))
    # Rod 2: hangs from rod 1's far end R_x(theta1_0) (0, 0, -L), at rest.
    elements.append(comp("link2", "rigid-body", 600, 0, **rod,
                         r_init=[0.0, f"L*sin({a1}) + L/2*sin({a2})", f"-L*cos({a1}) - L/2*cos({a2})"],
                         q_init=[f"cos({a2}/2)", f"sin({a2}/2)", 0.0, 0.0]))
    # Joints about the parent's x axis, undriven: zero torque on the drive ports.
    elements += [comp("joint1", "revolute-joint", 150, 0, axis=[1.0, 0.0, 0.0], q_init="theta1_0"),
                 comp("joint2", "revolute-joint", 450, 0, axis=[1.0, 0.0, 0.0], q_init="theta2_0"),
                 {"id": "free1", "kind": "Se", "e": 0.0, "position": [150.0, 150.0]},
                 {"id": "free2", "kind": "Se", "e": 0.0, "position": [450.0, 150.0]}]
    # Rod 2's far end is free: zero force and torque.
    elements += [comp("tip_force", "free-end", 800, 0), comp("tip_torque", "free-end", 800, 100)]
    bonds = [bond("free1", "joint1.drive"), bond("free2", "joint2.drive"),
             bond("joint1.pa", "base.p"), bond("joint1.ra", "base.r"),
             bond("joint1.pb", "link1.a"), bond("joint1.rb", "link1.ra"),
             bond("joint2.pa", "link1.b"), bond("joint2.ra", "link1.rb"),
             bond("joint2.pb", "link2.a"), bond("joint2.rb", "link2.ra"),
             bond("tip_force.p", "link2.b"), bond("tip_torque.p", "link2.rb")]
    # Each joint reads its parent's orientation.
    signals = [{"from": f"base.{n}", "to": f"joint1.{n}"} for n in R_NAMES]
    signals += [{"from": f"link1.{n}", "to": f"joint2.{n}"} for n in R_NAMES]
    # Outputs: joint angles, energies, COM heights, rod orientations about x.
    outputs = [
        out("theta1", "joint1.value", "rad"),
        out("theta2", "joint2.value", "rad"),
        out("kinetic", f"{kinetic('link1')} + {kinetic('link2')}", "J"),
        out("potential", "m*g*link1.x3.out + m*g*link2.x3.out", "J"),
        out("energy", f"{kinetic('link1')} + {kinetic('link2')} + m*g*link1.x3.out + m*g*link2.x3.out", "J"),
        out("z1", "link1.x3.out", "m"),
        out("z2", "link2.x3.out", "m"),
        out("phi1", "atan2(link1.R32, link1.R22)", "rad"),
        out("phi2", "atan2(link2.R32, link2.R22)", "rad"),
        out("tip_y", "link2.xb2", "m"),
        out("tip_z", "link2.xb3", "m"),
        # Joint points: rod 1's point a stays at the base's origin, rod 2's point a on rod 1's b
        # (the joints constrain velocities; these show how well positions follow).
        out("gap1", "sqrt(link1.xa1^2 + link1.xa2^2 + link1.xa3^2)", "m"),
        out("gap2", "sqrt((link2.xa1 - link1.xb1)^2 + (link2.xa2 - link1.xb2)^2 + (link2.xa3 - link1.xb3)^2)", "m"),
    ]
    return {"name": "double-pendulum", "description": "A free double pendulum in 3D from the mechanics3d "
            "library: two rods on revolute joints about x, gravity along -z, undriven joints, released at "
            "rest from theta1_0, theta2_0; joint angles, energies and the rods' orientations.",
            "parameters": params, "elements": elements, "bonds": bonds, "signals": signals,
            "outputs": outputs, "run": {"t_end": 10.0, "step": 0.01, "rtol": 1e-08, "atol": 1e-10}}


def tumbling_body():
    # Parameters [SI units]: a solid box a x b x c, so that Jx < Jy < Jz (y intermediate).
    params = [
        par("m", 2.0, "kg", "mass of the box"),
        par("a", 0.3, "m", "edge along the body x axis"),
        par("b", 0.2, "m", "edge along the body y axis"),
        par("c", 0.1, "m", "edge along the body z axis"),
        par("Jx", "m*(b^2 + c^2)/12", "kg*m^2", "principal inertia about x (smallest)"),
        par("Jy", "m*(a^2 + c^2)/12", "kg*m^2", "principal inertia about y (intermediate)"),
        par("Jz", "m*(a^2 + b^2)/12", "kg*m^2", "principal inertia about z (largest)"),
        par("Omega", 5.0, "rad/s", "initial spin about the intermediate axis y"),
        par("eps", 0.01, "rad/s", "initial perturbation of the angular velocity about x and z"),
    ]
    # The body, initially at the origin with body axes = base axes, spinning at
    # w = (eps, Omega, eps): h_init = J w (body axes). No gravity.
    elements = [comp("body", "rigid-body", 300, 0, m="m", J=[["Jx", 0.0, 0.0], [0.0, "Jy", 0.0], [0.0, 0.0, "Jz"]],
                     g=[0.0, 0.0, 0.0], h_init=["Jx*eps", "Jy*Omega", "Jz*eps"])]
    # Nothing acts on it: every port closed by a free end.
    elements += [comp("free_a", "free-end", 100, 0), comp("free_b", "free-end", 100, 200),
                 comp("free_ra", "free-end", 500, 0), comp("free_rb", "free-end", 500, 200)]
    bonds = [bond("free_a.p", "body.a"), bond("free_b.p", "body.b"),
             bond("free_ra.p", "body.ra"), bond("free_rb.p", "body.rb")]
    # Outputs: body-axes angular velocity, kinetic energy, base-frame angular momentum R (J w),
    # the quaternion.
    R = [[f"body.R{i}{j}" for j in range(1, 4)] for i in range(1, 4)]
    h = [f"body.Irot.p[{k}]" for k in range(1, 4)]
    outputs = [out(f"w{n}", f"body.w.f[{k}]", "rad/s") for k, n in ((1, "x"), (2, "y"), (3, "z"))]
    outputs.append(out("kinetic", "0.5*(" + dot3("body.w.f", "body.Irot.p") + ")", "J"))
    for i, n in enumerate(("x", "y", "z")):
        outputs.append(out(f"H{n}", " + ".join(f"{R[i][k]}*{h[k]}" for k in range(3)), "kg*m^2/s"))
    outputs += [out(f"q{k}", f"body.q{k}.out", "") for k in range(4)]
    return {"name": "tumbling-body", "description": "A free rigid box with distinct principal inertias "
            "spinning near its intermediate axis: it flips periodically (the Dzhanibekov effect) while its "
            "kinetic energy and base-frame angular momentum stay constant.",
            "parameters": params, "elements": elements, "bonds": bonds, "outputs": outputs,
            # Tolerances 1e-10: the quaternion's norm collects the local errors of the
            # integration (about 10 rtol) until kq pulls it back; |q| - 1 stays within 1e-9.
            "run": {"t_end": 20.0, "step": 0.01, "rtol": 1e-10, "atol": 1e-10}}


def write(doc, path, bin_dir):
    doc = {"format": "ergon-bgm", "version": 1, **doc}
    with open(path, "w") as f:
        json.dump(doc, f, indent=2)
    subprocess.run([os.path.join(bin_dir, "ergon"), "format", path], check=True)


def main():
    bin_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(TOP, "build", "bin")
    write(double_pendulum(), os.path.join(HERE, "double-pendulum.bgm"), bin_dir)
    write(tumbling_body(), os.path.join(HERE, "tumbling-body.bgm"), bin_dir)


if __name__ == "__main__":
    main()
