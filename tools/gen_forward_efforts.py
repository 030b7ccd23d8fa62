#!/usr/bin/env python3
"""Writes models/robot-rrp/forward-efforts/{tau1,tau2,F3}.csv, the efforts the kinematic robot
(models/robot-rrp/robot.bgm) needs along Eq. 3, sampled every 5 ms, for robot-forward.bgm to run
on its own. (The tests write finer tables from an independent Newton-Euler model instead.)
Usage: tools/gen_forward_efforts.py [BUILD_BIN_DIR]"""
import csv
import os
import subprocess
import sys
import tempfile

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
bin_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(TOP, "build", "bin")
out_dir = os.path.join(TOP, "models", "robot-rrp", "forward-efforts")
os.makedirs(out_dir, exist_ok=True)
with tempfile.TemporaryDirectory() as tmp:
    results = os.path.join(tmp, "robot.csv")
    subprocess.run([os.path.join(bin_dir, "ergon"), "run", os.path.join(TOP, "models", "robot-rrp", "robot.bgm"),
                    "--step", "0.005", "--quiet", "--out", results], check=True)
    rows = list(csv.reader(open(results)))
header = rows[0]
for name in ("tau1", "tau2", "F3"):
    column = header.index(name)
    with open(os.path.join(out_dir, name + ".csv"), "w") as f:
        f.write("t," + name + "\n")
        for row in rows[1:]:
            f.write(row[0] + "," + row[column] + "\n")
