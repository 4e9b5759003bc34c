#!/usr/bin/env python3
"""A stand-in robot stack for ltlcg-robot's stdin/stdout mode (integration tests only).

Usage: stdin_robot.py X Y LTLCG_ROBOT [ARGS...]. Starts ltlcg-robot without --sim and drives
it the way a real robot stack would through pipes: writes odometry lines "t x y yaw" to its
stdin, reads one velocity command "v w" per line from its stdout, and integrates a unicycle
at 20 Hz from those commands. Exits with ltlcg-robot's exit status; prints the number of
commands and the final pose on stderr. With STDIN_ROBOT_STEP_S set, each step also takes that
many seconds of real time (a test that acts mid-run needs a robot that is not done at once).
"""
import math
import os
import subprocess
import sys
import time

x, y, yaw = float(sys.argv[1]), float(sys.argv[2]), 0.0
robot = subprocess.Popen(sys.argv[3:], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
                         bufsize=1)
t, dt, commands = 0.0, 0.05, 0
step_s = float(os.environ.get("STDIN_ROBOT_STEP_S", "0"))
for _ in range(20000):
    if step_s > 0:
        time.sleep(step_s)
    try:
        robot.stdin.write(f"{t:.3f} {x:.4f} {y:.4f} {yaw:.4f}\n")
        robot.stdin.flush()
    except BrokenPipeError:
        break
    line = robot.stdout.readline()
    if not line:
        break
    v, w = (float(f) for f in line.split())
    commands += 1
    x += v * math.cos(yaw) * dt
    y += v * math.sin(yaw) * dt
    yaw += w * dt
    t += dt
try:
    robot.stdin.close()
except BrokenPipeError:
    pass
rc = robot.wait(timeout=30)
print(f"stdin_robot: {commands} commands, final pose {x:.3f} {y:.3f} {yaw:.3f}", file=sys.stderr)
sys.exit(rc)
