#!/usr/bin/env python3
"""The non-circular gear law of the forward-speed compensation (examples/cavity-planter).

Crank of radius r carrying the cavity former (kept vertical by the 1:1 chain, sprockets 7-8 of
seed 003 Fig. 2f), crank angle phi about +y (phi = 0: tip lowest; phi grows as the tip moves
backward at the bottom), driven by the non-circular gear from the input shaft turning at Omega
(seed 003 Table 4: 11.50 rad/s); the machine moves at v = omega_w R_w (no slip; Table 4's
traction wheel speed 3.2 rad/s, ratio 3.59). The tip's ground speed is v - r cos(phi) phi_dot,
so zero horizontal speed ("zero speed" of the compensation, seed 003 Section 2.1) over the
window |phi| <= phi_w needs d phi/d x = kappa / cos(phi), kappa = v / (Omega r), i.e.
sin(phi) = kappa x (x the input angle from the window centre). Outside the window a cubic
Hermite arc (matching value and slope at both ends) completes one output turn per input turn.
The law depends only on the ratio input/wheel (3.59), so it holds at any speed and during the
start-up ramp. Prints the coupler table (input, output) [rad] over x in [-pi, pi] and the
initial pin offsets for the phases used in mbd/model.toml.

Usage: python3 gear_law.py
"""
import math

OMEGA = 11.50          # rad/s, input shaft (Table 4)
OMEGA_W = 3.20         # rad/s, traction wheel (Table 4, case 3, ratio 3.59)
R_W = 0.16             # m, traction wheel radius (assumed; not in the paper)
R = 0.07               # m, crank radius (assumed)
PHI_W = math.radians(75.0)   # compensated half window: the tip's lowest 51.9 mm of travel
N = 120                # table intervals over one turn (3 deg)

V = OMEGA_W * R_W
KAPPA = V / (OMEGA * R)
X_W = math.sin(PHI_W) / KAPPA
M = KAPPA / math.cos(PHI_W)


def half_law(x):
    """The law on 0 <= x <= pi [rad]."""
    if x <= X_W:
        return math.asin(KAPPA * x)
    # Hermite from (X_W, PHI_W) to (2 pi - X_W, 2 pi - PHI_W), slope M at both ends.
    length = 2 * math.pi - 2 * X_W
    rise = 2 * math.pi - 2 * PHI_W
    t = (x - X_W) / length
    h00, h10, h01, h11 = 2 * t**3 - 3 * t**2 + 1, t**3 - 2 * t**2 + t, -2 * t**3 + 3 * t**2, t**3 - t**2
    return PHI_W * h00 + M * length * h10 + (PHI_W + rise) * h01 + M * length * h11


def law(x):
    """Crank angle phi [rad] at input angle x [rad] (odd, f(x + 2 pi) = f(x) + 2 pi)."""
    k = math.floor((x + math.pi) / (2 * math.pi))
    y = x - 2 * math.pi * k
    base = half_law(y) if y >= 0 else -half_law(-y)
    return base + 2 * math.pi * k


def main():
    print(f"# v = {V:.4f} m/s, kappa = {KAPPA:.5f}, window |x| <= {X_W:.5f} rad, end slope {M:.4f}")
    pts = [(-math.pi + 2 * math.pi * i / N) for i in range(N + 1)]
    print("table = [")
    line = []
    for x in pts:
        line.append(f"[{x:.10f}, {law(x):.10f}]")
        if len(line) == 3:
            print("  " + ", ".join(line) + ",")
            line = []
    if line:
        print("  " + ", ".join(line) + ",")
    print("]")
    for name, phase in (("left", math.pi / 2), ("right", -math.pi / 2)):
        phi = law(phase)
        print(f"# {name}: phase {phase:.10f} rad, crank angle {phi:.10f} rad ({math.degrees(phi):.3f} deg),"
              f" pin offset from the crank centre x = {-R * math.sin(phi):.10f}, z = {-R * math.cos(phi):.10f} m")
    # Slope range (for the record).
    sl = [(law(x + 1e-6) - law(x - 1e-6)) / 2e-6 for x in [(-math.pi + 2 * math.pi * i / 720) for i in range(721)]]
    print(f"# ratio d phi / d x from {min(sl):.4f} to {max(sl):.4f}")


if __name__ == "__main__":
    main()
