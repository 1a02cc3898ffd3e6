"""The rotor drop's command line: RotorAMB and two ActiveAuxiliaryBearing (A, B), AMB failure at
0.01 s, each bearing's contact force recorded."""

from __future__ import annotations

DROP_STOP = "0.05"
DROP_SHORT = "0.02"


def drop_args(rotor: str, bearing: str, pid: str = "true") -> list[str]:
    """Gauss-Seidel with the contract's connections."""
    a = ["--fmu", f"rotor={rotor}", "--fmu", f"A={bearing}", "--fmu", f"B={bearing}",
         "--set", "rotor.amb.failureTime=0.01"]
    for b in "AB":
        a += ["--set", f"{b}.pid.enabled={pid}"]
        for ax in "xy":
            a += ["--connect", f"rotor.auxBearing{b}.contactForce.{ax}={b}.contactForce.{ax}"]
            a += ["--connect", f"{b}.displacement.{ax}=rotor.auxBearing{b}.displacement.{ax}"]
            a += ["--connect", f"{b}.velocity.{ax}=rotor.auxBearing{b}.velocity.{ax}"]
            a += ["--record", f"rotor.auxBearing{b}.contactForce.{ax}"]
    return a


def drop_args_pred(rotor: str, bearing: str, pid: str = "true") -> list[str]:
    """The interface-Jacobian coupling (issue 15): each bearing's step prediction into the
    rotor's contact solve, the rotor's mean contact force over the step into the bearing."""
    a = ["--fmu", f"rotor={rotor}", "--fmu", f"A={bearing}", "--fmu", f"B={bearing}",
         "--set", "rotor.amb.failureTime=0.01"]
    for b in "AB":
        a += ["--set", f"{b}.pid.enabled={pid}"]
        a += ["--connect", f"{b}.stepPrediction.horizon=rotor.auxBearing{b}.stepPrediction.horizon"]
        for ax in "xy":
            a += ["--connect", f"rotor.auxBearing{b}.meanContactForce.{ax}={b}.contactForce.{ax}"]
            a += ["--connect", f"{b}.displacement.{ax}=rotor.auxBearing{b}.displacement.{ax}"]
            a += ["--connect", f"{b}.velocity.{ax}=rotor.auxBearing{b}.velocity.{ax}"]
            for q in ("displacement", "velocity", "compliance", "velocityCompliance"):
                a += ["--connect", f"{b}.stepPrediction.{q}.{ax}=rotor.auxBearing{b}.stepPrediction.{q}.{ax}"]
            a += ["--record", f"rotor.auxBearing{b}.contactForce.{ax}"]
    return a


def contact_step(h: str) -> str:
    """The rotor's contact substep as long as the communication step, at most its bound of 10 µs."""
    return str(min(float(h), 1e-5))
