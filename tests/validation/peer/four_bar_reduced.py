#!/usr/bin/env python3
"""Peer reference for samples/four_bar.yaml: the same linkage as ONE ordinary differential
equation in the crank angle, integrated by SciPy (Debian python3-scipy 1.10.1). Run from the
repository root:
    /usr/bin/python3 tests/validation/peer/four_bar_reduced.py
Writes (committed) tests/validation/peer/scipy/four_bar_trajectory.csv and
four_bar_energy_drift.txt, read by tests/validation/closed_loop/four_bar_test.cc.

The equation is written here from planar kinematics, not from FlexDyn: closing the loop by hand
gives the coupler and rocker angles gamma(phi), psi(phi); velocity analysis gives the kinetic
energy T = 1/2 J(phi) phi_dot^2; with no forces Lagrange's equation is
    J(phi) phi_ddot + 1/2 J'(phi) phi_dot^2 = 0,
J' by complex-step differentiation (exact to round-off, so the equation conserves T exactly and
every energy error below is the integrator's). Two states: the minimal ODE, with no loop
constraint left to hold -- the best case any loop formulation can reach.

Outputs:
  * four_bar_trajectory.csv: phi, phi_dot every 0.5 s from Radau IIA at rtol 1e-13 (the
    reference trajectory); the largest difference to DOP853 at rtol 1e-13 is printed and written
    to the energy file, as the reference's own accuracy.
  * four_bar_energy_drift.txt: max |T - T0| / T0 on the 20 ms output grid over 10 s (the grid
    and metric of four_bar_test.cc) for LSODA (ODEPACK Adams/BDF), DOP853, RK45 and Radau at
    rtol 1e-8 ... 1e-12, atol 1e-14: what peer integrators give on this ODE at each tolerance.
"""
import os
import numpy as np
from scipy.integrate import solve_ivp

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "scipy")

a, b, c, d = 1.0, 3.0, 2.0, 3.0   # crank, coupler, rocker, ground (m), samples/four_bar.yaml
m_coupler = 3.0                   # kg
I_crank = 1.0 / 3.0               # slender rods: about the pivot ...
I_coupler_cm = 3.0 * 9.0 / 12.0   # ... about the centre
I_rocker = 2.0 * 4.0 / 3.0        # ... about the pivot
BRANCH = 1                        # assembly with gamma = 19.33 deg, psi = 94.85 deg at phi = 90 deg


def atan2_analytic(y, x):
    """atan2 that also takes complex arguments (for the complex step): arctan(y/x) on the
    branch of the real parts."""
    return np.arctan(y / x) + (np.pi if np.real(x) < 0 else 0.0)


def loop_angles(phi):
    """Coupler and rocker absolute angles closing the loop for crank angle phi."""
    cx, cy = a * np.cos(phi), a * np.sin(phi)          # crank tip C
    dx, dy = d - cx, -cy                               # C -> ground pivot D
    r = np.sqrt(dx * dx + dy * dy)
    gamma = atan2_analytic(dy, dx) + BRANCH * np.arccos((b * b + r * r - c * c) / (2 * b * r))
    ex, ey = cx + b * np.cos(gamma) - d, cy + b * np.sin(gamma)   # D -> coupler end E
    return gamma, atan2_analytic(ey, ex)


def effective_inertia(phi):
    """J(phi) = 2 T / phi_dot^2 from the velocity ratios of C + b e(gamma) = D + c e(psi)."""
    gamma, psi = loop_angles(phi)
    M = np.array([[-b * np.sin(gamma), c * np.sin(psi)], [b * np.cos(gamma), -c * np.cos(psi)]])
    ratios = np.linalg.solve(M, np.array([a * np.sin(phi), -a * np.cos(phi)]))
    v_cm = (np.array([-a * np.sin(phi), a * np.cos(phi)]) +
            0.5 * b * ratios[0] * np.array([-np.sin(gamma), np.cos(gamma)]))
    return I_crank + m_coupler * (v_cm @ v_cm) + I_coupler_cm * ratios[0] ** 2 + I_rocker * ratios[1] ** 2


def rhs(_t, y):
    phi, phi_dot = y
    J = effective_inertia(phi)
    dJ = np.imag(effective_inertia(phi + 1e-30j)) / 1e-30
    return [phi_dot, -0.5 * dJ / J * phi_dot * phi_dot]


def kinetic_energy(y):
    return 0.5 * effective_inertia(y[0]) * y[1] ** 2


def main():
    os.makedirs(OUT, exist_ok=True)
    y0 = [np.pi / 2, 1.0]   # the sample: crank at 90 deg, 1 rad/s
    gamma0, psi0 = loop_angles(y0[0])
    print("assembly at phi = 90 deg: gamma %.4f deg, psi %.4f deg" % (np.degrees(gamma0), np.degrees(psi0)))

    t_ref = np.arange(0.0, 10.0 + 1e-9, 0.5)
    radau = solve_ivp(rhs, (0, 10), y0, method="Radau", rtol=1e-13, atol=1e-14, t_eval=t_ref)
    dop = solve_ivp(rhs, (0, 10), y0, method="DOP853", rtol=1e-13, atol=1e-14, t_eval=t_ref)
    ref_spread = np.max(np.abs(radau.y - dop.y))
    print("reference: Radau vs DOP853 at rtol 1e-13: max difference %.2e" % ref_spread)
    with open(os.path.join(OUT, "four_bar_trajectory.csv"), "w") as f:
        f.write("t,phi,phi_dot\n")
        for k, t in enumerate(t_ref):
            f.write("%.17g,%.17g,%.17g\n" % (t, radau.y[0, k], radau.y[1, k]))

    t_grid = np.arange(0.0, 10.0 + 1e-9, 0.02)
    T0 = kinetic_energy(y0)
    lines = ["# four-bar reduced ODE, max |T - T0| / T0 on a 20 ms grid over 10 s, atol 1e-14",
             "# reference trajectory spread (Radau vs DOP853, rtol 1e-13): %.3e" % ref_spread,
             "# method rtol evaluations drift"]
    for method in ("LSODA", "DOP853", "RK45", "Radau"):
        for rtol in (1e-8, 1e-10, 1e-11, 1e-12):
            s = solve_ivp(rhs, (0, 10), y0, method=method, rtol=rtol, atol=1e-14, t_eval=t_grid)
            drift = max(abs(kinetic_energy(s.y[:, k]) - T0) for k in range(len(t_grid))) / T0
            lines.append("%s %g %d %.3e" % (method, rtol, s.nfev, drift))
            print(lines[-1])
    with open(os.path.join(OUT, "four_bar_energy_drift.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
