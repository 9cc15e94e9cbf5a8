#!/usr/bin/env python3
"""Writes the cavity planter's multibody model (mbd/model.toml) from gear_law.py's table and the
placement of the machine over the soil bin. The default and paper-scale models differ only in
the placement: python3 make_model.py [SURFACE_Z [Y_CENTRE [X_WHEEL]]] > mbd/model.toml
(defaults 0.129 0.24 0.22: the default bin's settled surface, centre line and start)."""
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
S = float(sys.argv[1]) if len(sys.argv) > 1 else 0.129   # settled surface [m] (dem.bed.surface_z)
YC = float(sys.argv[2]) if len(sys.argv) > 2 else 0.24   # bin centre line [m]
xw = float(sys.argv[3]) if len(sys.argv) > 3 else 0.22   # wheel axle x at the start [m]
out = subprocess.run([sys.executable, os.path.join(HERE, "gear_law.py")], capture_output=True, text=True, check=True).stdout
table = out[out.index("table = ["):out.index("]\n#") + 1]
table = table.replace("table = [", "table = [   # gear_law.py: (input, crank) [rad] over one input turn")
RW, R, L = 0.16, 0.07, 0.16
zw = S + RW + 0.003
zc = S - 0.010 + R + L + 0.003
STOP = 0.040                  # m, sinkage at which the guide wheels start to carry the frame
xc = xw + 0.08
yl, yr, ywl, ywr = YC + 0.06, YC - 0.06, YC + 0.15, YC - 0.15
phiA = float(out.split("left: phase")[1].split("crank angle")[1].split("rad")[0])


def pin(phi):
    return (-R * math.sin(phi), -R * math.cos(phi))


pl, pr = pin(phiA), pin(-phiA)
txt = f'''# Multibody model of the cavity-planter example (seed 003), written by make_model.py {S} {YC} {xw}:
# the 2BZ-2 vertical-insertion cavity planter reduced to what touches the soil and what moves it:
# the frame on two traction wheels, free to travel along x and to sink along z (no pitch), the
# guide wheels a vertical compliant contact (20 kN/m) that takes up load once the traction wheels
# have sunk 40 mm (so a soft bed cannot swallow the machine: it would reach the floor of the
# 0.12 m bed), both wheels driven at the traction speed (engine -> gearbox -> sprocket 5 -> universal joints, seed
# 003 Fig. 2e: a prescribed speed; the soil decides how far the machine goes, so slip is a
# result), and the forward-speed compensation mechanism (Fig. 2f) twice, 180 deg apart: input
# shaft at 11.50 rad/s (Table 4) -> non-circular gear pair -> crank (radius 70 mm) -> cavity
# former hung from the crank pin and kept vertical by the 1:1 chain (sprockets 7 -> 8: the former
# turns by minus the crank angle relative to the crank). Units SI; frames of DESIGN.md (x
# forward, y left, z up).
#
#   ground --travel (prismatic x, free)--> sled --lift (prismatic z, free)--> frame (20 kg); guide: road contact under the frame
#   frame --axle_l (revolute y, 3.2 rad/s)--> wheel_l;  axle_r coupled 1:1 to axle_l
#   frame --input (revolute y, 11.50 rad/s)--> shaft
#   shaft ==gear_l / gear_r (non-circular, gear_law.py)==> frame --hinge_l / hinge_r--> crank_l / crank_r
#   crank --pin_l / pin_r (revolute y; chain_l / chain_r ratio -1 to the hinge)--> former_l / former_r
#
# The gear law (gear_law.py, which prints the table below) makes the former tip's horizontal
# ground speed zero while the crank is within 70 deg of the bottom (the tip is in the soil within
# 60 deg), for the machine moving at omega_w R_w (no slip) with the input/wheel ratio 11.50/3.2
# (Table 4 case 3, 3.59). Dimensions not in the paper (assumed): traction wheel radius 0.16 m and
# width 0.10 m, crank radius 70 mm, duckbill 40 mm x 160 mm (dem/scenario.toml), machine mass
# 20 kg, track 0.30 m, formers 0.12 m apart. The wheels start 3 mm above the settled surface
# (z = {S} m); the crank centres are 0.08 m ahead of the wheel axle: the tip reaches 10 mm below
# the wheels' lowest point, deeper by their sinkage (the default soils, Tables 1-2 with soil-soil
# friction 0.02-0.1, let them sink tens of mm; README).
# Table 4's other ratios: --set mbd.axle_l.speed=4.44 (3.72, 2.81, 2.51) with input fixed.
gravity = [0.0, 0.0, -9.81]
coupled = ["wheel_l", "wheel_r", "former_l", "former_r"]

[solver]
dt_max = 2.5e-4               # s; the communication step is a multiple of it

[[body]]
name = "sled"                 # carries the travel coordinate
mass = 1.0
inertia = [0.01, 0.01, 0.01]
position = [{xw + 0.04:.4f}, {YC}, {zc:.4f}]
  [[body.marker]]
  name = "rail"
  z_axis = [1.0, 0.0, 0.0]
  [[body.marker]]
  name = "lift"
  z_axis = [0.0, 0.0, 1.0]

[[body]]
name = "frame"                # frame, engine, gearbox, seed box: 20 kg (assumed)
mass = 20.0
inertia = [1.0, 1.0, 1.0]
position = [{xw + 0.04:.4f}, {YC}, {zc:.4f}]
  [[body.marker]]
  name = "lift"
  z_axis = [0.0, 0.0, 1.0]
  [[body.marker]]
  name = "axle_l"
  position = [-0.04, 0.15, {zw - zc:.4f}]
  z_axis = [0.0, 1.0, 0.0]
  [[body.marker]]
  name = "axle_r"
  position = [-0.04, -0.15, {zw - zc:.4f}]
  z_axis = [0.0, 1.0, 0.0]
  [[body.marker]]
  name = "input"
  position = [0.04, 0.0, 0.0]
  z_axis = [0.0, 1.0, 0.0]
  [[body.marker]]
  name = "hinge_l"
  position = [0.04, 0.06, 0.0]
  z_axis = [0.0, 1.0, 0.0]
  [[body.marker]]
  name = "hinge_r"
  position = [0.04, -0.06, 0.0]
  z_axis = [0.0, 1.0, 0.0]
  [[body.marker]]
  name = "guide"              # where the guide wheels' load acts

[[body]]
name = "wheel_l"              # traction wheel, rubber, D 0.34 m over 12 lugs, width 0.10 m (assumed)
mass = 3.0
inertia = [0.02, 0.04, 0.02]
position = [{xw}, {ywl:.4f}, {zw:.4f}]
  [[body.marker]]
  name = "hub"
  z_axis = [0.0, 1.0, 0.0]

[[body]]
name = "wheel_r"
mass = 3.0
inertia = [0.02, 0.04, 0.02]
position = [{xw}, {ywr:.4f}, {zw:.4f}]
  [[body.marker]]
  name = "hub"
  z_axis = [0.0, 1.0, 0.0]

[[body]]
name = "shaft"                # input shaft of the non-circular gear pair (sprocket 6)
mass = 0.5
inertia = [0.001, 0.001, 0.001]
position = [{xc:.4f}, {YC}, {zc:.4f}]
  [[body.marker]]
  name = "hub"
  z_axis = [0.0, 1.0, 0.0]
'''
for side, y, p in (("l", yl, pl), ("r", yr, pr)):
    txt += f'''
[[body]]
name = "crank_{side}"              # driven non-circular gear + crank (sprocket 7), radius 70 mm
mass = 0.5
inertia = [0.001, 0.001, 0.001]
position = [{xc:.4f}, {y:.4f}, {zc:.4f}]
  [[body.marker]]
  name = "hub"
  z_axis = [0.0, 1.0, 0.0]
  [[body.marker]]
  name = "pin"
  position = [{p[0]:.10f}, 0.0, {p[1]:.10f}]
  z_axis = [0.0, 1.0, 0.0]

[[body]]
name = "former_{side}"             # cavity former (duckbill), reference point at the pin, tip 0.16 m below
mass = 1.0
inertia = [0.003, 0.003, 0.0005]
position = [{xc + p[0]:.10f}, {y:.4f}, {zc + p[1]:.10f}]
  [[body.marker]]
  name = "mount"
  z_axis = [0.0, 1.0, 0.0]
'''
txt += f'''
[[marker]]
name = "rail"
body = "ground"
position = [{xw + 0.04:.4f}, {YC}, {zc:.4f}]
z_axis = [1.0, 0.0, 0.0]

[[joint]]
name = "travel"               # free: the wheels' traction moves the machine
type = "prismatic"
i = "ground.rail"
j = "sled.rail"

[[joint]]
name = "lift"                 # free: the machine rests on its wheels (sinkage, soil drop)
type = "prismatic"
i = "sled.lift"
j = "frame.lift"

[[joint]]
name = "axle_l"
type = "revolute"
i = "frame.axle_l"
j = "wheel_l.hub"
driver = {{ speed = 3.2, ramp = [0.0, 0.1] }}   # rad/s (Table 4: 4.44, 3.72, 3.2, 2.81, 2.51)

[[joint]]
name = "axle_r"
type = "revolute"
i = "frame.axle_r"
j = "wheel_r.hub"

[[joint]]
name = "input"
type = "revolute"
i = "frame.input"
j = "shaft.hub"
driver = {{ speed = 11.5, ramp = [0.0, 0.1] }}  # rad/s (Table 4), same ramp as the wheels

[[joint]]
name = "hinge_l"
type = "revolute"
i = "frame.hinge_l"
j = "crank_l.hub"

[[joint]]
name = "hinge_r"
type = "revolute"
i = "frame.hinge_r"
j = "crank_r.hub"

[[joint]]
name = "pin_l"
type = "revolute"
i = "crank_l.pin"
j = "former_l.mount"

[[joint]]
name = "pin_r"
type = "revolute"
i = "crank_r.pin"
j = "former_r.mount"

[[road]]
name = "guide"                # the guide wheels: 20 kN/m once the frame has sunk 40 mm
at = "frame.guide"
stiffness = 2.0e4
damping = 400.0
free_height = {zc - STOP:.4f}
travel = "frame"
profile = {{ type = "table", points = [[-1.0, 0.0], [0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [5.0, 0.0]] }}

[[coupler]]
name = "axle"                 # both traction wheels at one speed (straight running)
type = "ratio"
input = "axle_l"
output = "axle_r"
ratio = 1.0

[[coupler]]
name = "chain_l"              # sprockets 7 -> 8, 1:1: the former keeps its orientation
type = "ratio"
input = "hinge_l"
output = "pin_l"
ratio = -1.0

[[coupler]]
name = "chain_r"
type = "ratio"
input = "hinge_r"
output = "pin_r"
ratio = -1.0
'''
for side, ph, note in (("l", "1.5707963268", "left starts 90 deg of input past the bottom"), ("r", "-1.5707963268", "right 180 deg behind the left")):
    txt += f'''
[[coupler]]
name = "gear_{side}"                # non-circular gear pair, input shaft -> crank ({note})
type = "noncircular"
input = "input"
output = "hinge_{side}"
phase = {ph}
{table}
'''
sys.stdout.write(txt)
