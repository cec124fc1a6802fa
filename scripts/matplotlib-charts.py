#!/usr/bin/python3
"""The export benchmark's yardstick: three of Ascent's charts drawn the way a student would script them,
with NumPy and Matplotlib, as 1200 x 800 PNG files.

  example-4.1-velocity-altitude.png   V(t) and h(t) of Example 4.1: the burn, then the coast to apogee
  example-4.2-velocity-altitude.png   V(t) and h(t) of Example 4.2: the two burns
  payload-ratio-map.png               V_f / Isp against the payload ratio for several structural ratios

Usage: matplotlib-charts.py OUTDIR [SAMPLES]
"""
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

g = 9.80665
outdir = sys.argv[1] if len(sys.argv) > 1 else "."
samples = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
os.makedirs(outdir, exist_ok=True)


def burn(t, launch_mass, mass_flow, isp, v_start=0.0, h_start=0.0):
    """Velocity and altitude of a vertical burn in constant gravity (the closed form)."""
    mass = launch_mass - mass_flow * t
    v = v_start + isp * np.log(launch_mass / mass) - g * t
    h = h_start + v_start * t + isp / mass_flow * (mass * np.log(mass / launch_mass) + mass_flow * t) - g * t * t / 2
    return v, h


def velocity_altitude(t, v, h, title, name):
    fig, left = plt.subplots()
    left.plot(t, v, label="V(t)")
    left.set_xlabel("t [s]")
    left.set_ylabel("V [m/s]")
    right = left.twinx()
    right.plot(t, h / 1000.0, "r", label="h(t)")
    right.set_ylabel("h [km]")
    left.set_title(title)
    left.grid(True)
    write(fig, name)


def write(fig, name):
    fig.set_size_inches(12, 8)
    fig.savefig(os.path.join(outdir, name), dpi=100)
    plt.close(fig)


# Example 4.1: one stage (m0 4000 kg, payload 100 kg, eps 0.2, Isp 1200 m/s, 40 kg/s), burn and coast.
m0, payload, eps, isp, flow = 4000.0, 100.0, 0.2, 1200.0, 40.0
burn_time = (1 - eps) * (m0 - payload) / flow
v_burnout, h_burnout = burn(burn_time, m0, flow, isp)
t = np.linspace(0.0, burn_time + v_burnout / g, samples)
burning, coasting = t[t <= burn_time], t[t > burn_time] - burn_time
v1, h1 = burn(burning, m0, flow, isp)
v2 = v_burnout - g * coasting
h2 = h_burnout + v_burnout * coasting - g * coasting**2 / 2
velocity_altitude(t, np.concatenate([v1, v2]), np.concatenate([h1, h2]), "Example 4.1",
                  "example-4.1-velocity-altitude.png")

# Example 4.2: two stages (launch mass, mass flow, Isp, burn time of each), one burn after the other.
times, velocities, altitudes = [], [], []
start_t = start_v = start_h = 0.0
for launch_mass, stage_flow, stage_isp, stage_time in ((10000.0, 200.0, 3000.0, 31.36),
                                                       (2160.0, 60.0, 2300.0, 1568.0 / 60.0)):
    tau = np.linspace(0.0, stage_time, samples // 2)
    v, h = burn(tau, launch_mass, stage_flow, stage_isp, start_v, start_h)
    times.append(start_t + tau)
    velocities.append(v)
    altitudes.append(h)
    start_t, start_v, start_h = start_t + stage_time, v[-1], h[-1]
velocity_altitude(np.concatenate(times), np.concatenate(velocities), np.concatenate(altitudes), "Example 4.2",
                  "example-4.2-velocity-altitude.png")

# The payload-ratio map: V_f / Isp = ln((1 + lambda) / (eps + lambda)), with the book's design point.
ratio = np.linspace(0.0, 0.5, samples)
fig, axes = plt.subplots()
for structural in (0.05, 0.1, 0.15, 0.2, 0.25, 0.3):
    axes.plot(ratio, np.log((1 + ratio) / (structural + ratio)), label=f"eps = {structural}")
axes.plot([0.05], [np.log(1.05 / 0.15)], "kx", markersize=12)
axes.set_xlabel("lambda [-]")
axes.set_ylabel("V_f / I_sp [-]")
axes.legend()
axes.grid(True)
write(fig, "payload-ratio-map.png")
