#!/usr/bin/env python3
"""Generates the one mechanics3d example model of this directory still on the earlier library
(models/library/mechanics3d/rigid-body.bgm and free-end.bgm, see tools/gen_mechanics3d.py for
their ports and conventions); the other models here are written by hand on the frame library:

  tumbling-body.bgm    a free box with distinct principal inertias spinning near its
                       intermediate axis (the Dzhanibekov effect), no gravity

It goes when the frame library has a free joint. Every initial condition is written as an
expression of the model's top-level parameters. `ergon format` then puts the file in
canonical form. Usage: generate.py [BUILD_BIN_DIR] (default build/bin).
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
    write(tumbling_body(), os.path.join(HERE, "tumbling-body.bgm"), bin_dir)


if __name__ == "__main__":
    main()
