"""Study files: refusals before anything runs, and the expansion to cases."""

import subprocess
import sys

import pytest
from conftest import ROOT, calls, logging_aab, write_study

from aab_sweep.study import StudyError, expand, fmt_value, load_study, unit_draw

GOOD = """
[parameters]
rotor.clearance = [4e-4, 5e-4, 6e-4]
"pid.enabled" = { grid = [false, true], targets = ["A.pid.enabled", "B.pid.enabled"] }
rotor.friction = { uniform = [0.05, 0.3] }
rotor.unbalance = { loguniform = [1e-5, 1e-4] }

[sampling]
seed = 42
samples = 3
"""


def refused(tmp_path, fmu_dir, body, **kw) -> str:
    p = write_study(tmp_path, fmu_dir, body, **kw)
    with pytest.raises(StudyError) as e:
        load_study(p)
    return str(e.value)


@pytest.mark.parametrize("body, words", [
    # unknown parameter: checked against the FMU's modelDescription variables
    ('[parameters]\nrotor.clearence = [4e-4, 5e-4]\n', ["unknown parameter", "rotor.clearence", "RotorAMB", "clearence"]),
    ('[parameters]\n"A.pid.kpp" = [1e4]\n', ["unknown parameter", "A.pid.kpp", "ActiveAuxiliaryBearing"]),
    ('[parameters]\n"C.pid.kp" = [1e4]\n', ["unknown component", "`C`", "C.pid.kp"]),
    ('[parameters]\n"rotor.rotorA.x" = [1e-4]\n', ["rotor.rotorA.x", "not a parameter", "output"]),
    ('[fixed.A]\nbogus = 1.0\n[parameters]\nrotor.clearance = [4e-4]\n', ["unknown parameter", "A.bogus"]),
    # empty grids
    ('[parameters]\nrotor.clearance = []\n', ["parameters.rotor.clearance", "empty grid"]),
    ('[parameters]\nrotor.clearance = { linspace = [4e-4, 6e-4, 0] }\n', ["parameters.rotor.clearance", "empty grid"]),
    ('[parameters]\nrotor.friction = { uniform = [0.3, 0.3] }\n[sampling]\nseed = 1\nsamples = 2\n', ["rotor.friction", "empty range"]),
    # wrong types
    ('[parameters]\nrotor.clearance = ["0.5 mm"]\n', ["wrong type", "rotor.clearance", "Float64", "a string"]),
    ('[parameters]\n"A.pid.enabled" = [1, 0]\n', ["wrong type", "A.pid.enabled", "Boolean", "an integer"]),
    ('[parameters]\n"A.line.segments" = [4.5]\n', ["wrong type", "A.line.segments", "Int32"]),
    ('[parameters]\nrotor.speed = [true]\n', ["wrong type", "rotor.speed", "a boolean"]),
    ('[fixed.A]\n"pid.enabled" = "yes"\n[parameters]\nrotor.clearance = [4e-4]\n', ["wrong type", "A.pid.enabled", "fixed.A.pid.enabled"]),
    ('[parameters]\nrotor.clearance = 5e-4\n', ["parameters.rotor.clearance", "expected an array"]),
    # bounds from the modelDescription
    ('[parameters]\nrotor.clearance = [4e-4, 9e-4]\n', ["rotor.clearance", "above its maximum", "0.00075"]),
    # the rest of the file
    ('[parameters]\nrotor.friction = { uniform = [0.05, 0.3] }\n', ["sampling.seed", "missing"]),
    ('[parameters]\nrotor.clearance = { gird = [4e-4] }\n', ["parameters.rotor.clearance", "gird"]),
    ('[parameters]\n', ["parameters", "none given"]),
])
def test_bad_study_refused_with_a_message_naming_the_problem(tmp_path, fmu_dir, body, words):
    msg = refused(tmp_path, fmu_dir, body)
    for w in words:
        assert w in msg, msg


def test_bad_metric_map_and_simulation_refused(tmp_path, fmu_dir):
    msg = refused(tmp_path, fmu_dir, """
    [parameters]
    rotor.clearance = [4e-4, 5e-4]
    [[maps]]
    metric = "peak_contact_force_N"
    x = "rotor.clearance"
    y = "rotor.speed"
    """, metrics=["peak_contact_force_N", "max(rotor.nothing)", "loudness"])
    assert "3 problems" in msg, msg
    assert "max(rotor.nothing)" in msg and "no variable `nothing`" in msg
    assert "unknown metric `loudness`" in msg
    assert "maps[0].y" in msg and "rotor.speed" in msg
    p = tmp_path / "sim.toml"
    p.write_text(f'[system]\nfmu_dir = "{fmu_dir}"\n[simulation]\nstep = 1e-5\nalgorithm = "rk4"\n'
                 '[parameters]\nrotor.clearance = [4e-4]\n')
    with pytest.raises(StudyError) as e:
        load_study(p)
    assert "simulation.stop_time: missing" in str(e.value) and "`rk4`" in str(e.value)


def test_misplaced_top_level_key_gets_a_hint(tmp_path, fmu_dir):
    msg = refused(tmp_path, fmu_dir, '[parameters]\nrotor.clearance = [4e-4]\n[sampling]\nmetrics = ["steps"]\n')
    assert "sampling: unknown key `metrics`" in msg and "before the first [table]" in msg


def test_cli_refuses_a_bad_study_before_anything_runs(tmp_path, fmu_dir, aab):
    wrapper, log = logging_aab(tmp_path, aab)
    p = write_study(tmp_path, fmu_dir, '[parameters]\nrotor.clearence = [4e-4, 5e-4]\n"A.pid.enabled" = []\n')
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "aab_sweep", "run", str(p), "--out", str(out), "--aab", str(wrapper)],
                       capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert r.returncode == 2, r.stderr
    assert "rotor.clearence" in r.stderr and "A.pid.enabled" in r.stderr and "empty grid" in r.stderr
    assert r.stderr.startswith("aab-sweep: error:")
    assert not out.exists()
    assert calls(log) == []


def test_expansion_grids_random_and_linked_targets(tmp_path, fmu_dir):
    s = load_study(write_study(tmp_path, fmu_dir, GOOD))
    cases = expand(s)
    assert len(cases) == s.n_cases == 3 * 2 * 3
    # the first parameter varies slowest, the samples fastest
    assert [c.params["rotor.clearance"] for c in cases[:6]] == [4e-4] * 6
    assert [c.params["pid.enabled"] for c in cases[:6]] == [False] * 3 + [True] * 3
    # draw s is the same at every grid point (common random numbers), different across samples
    fr = [c.params["rotor.friction"] for c in cases]
    assert fr[:3] == fr[3:6] == fr[-3:] and len(set(fr[:3])) == 3
    assert all(0.05 <= f < 0.3 for f in fr)
    assert all(1e-5 <= c.params["rotor.unbalance"] < 1e-4 for c in cases)
    # linked targets: one column, both bearings set
    sets = dict(cases[4].sets)
    assert sets["A.pid.enabled"] == sets["B.pid.enabled"] == "true"
    assert sets["rotor.amb.failureTime"] == "0.0" and sets["rotor.clearance"] == "0.0004"
    # every case is different, and the expansion is reproducible
    assert len({c.case_id for c in cases}) == len(cases)
    again = expand(load_study(write_study(tmp_path, fmu_dir, GOOD)))
    assert [c.case_id for c in again] == [c.case_id for c in cases]
    assert [c.params for c in again] == [c.params for c in cases]
    # another seed: other draws, other cases
    other = expand(load_study(write_study(tmp_path, fmu_dir, GOOD.replace("seed = 42", "seed = 43"))))
    assert other[0].params["rotor.friction"] != cases[0].params["rotor.friction"]
    assert other[0].case_id != cases[0].case_id


def test_values_round_trip_and_draws_are_fixed_numbers():
    for v in [5e-4, 0.1 + 0.2, 1e-300, 123456789.125, -98.1]:
        assert float(fmt_value(v)) == v
    assert fmt_value(True) == "true" and fmt_value(4) == "4"
    # the draws depend on nothing but (seed, sample, name): no library, no RNG state
    assert unit_draw(42, 0, "rotor.friction") == unit_draw(42, 0, "rotor.friction")
    assert 0.0 <= unit_draw(1, 2, "x") < 1.0
    assert unit_draw(42, 0, "a") != unit_draw(42, 1, "a")


def test_linspace_logspace_and_nested_names(tmp_path, fmu_dir):
    s = load_study(write_study(tmp_path, fmu_dir, """
    [parameters.rotor]
    clearance = { linspace = [4e-4, 6e-4, 3] }
    unbalance = { logspace = [1e-5, 1e-3, 3] }
    """))
    assert [p.name for p in s.parameters] == ["rotor.clearance", "rotor.unbalance"]
    assert s.parameters[0].values == [4e-4, 5e-4, 6e-4]
    assert s.parameters[1].values[0] == 1e-5 and s.parameters[1].values[-1] == 1e-3
    assert abs(s.parameters[1].values[1] - 1e-4) < 1e-18
    assert s.n_cases == 9


def test_rotor_drop_wiring_couples_through_the_step_prediction_unless_told_otherwise(tmp_path, fmu_dir):
    body = "[parameters]\nrotor.clearance = [4e-4]\n"
    ij = set(load_study(write_study(tmp_path, fmu_dir, body)).connections)
    for b in "AB":
        assert (f"rotor.auxBearing{b}.meanContactForce.y", f"{b}.contactForce.y") in ij
        assert (f"{b}.stepPrediction.horizon", f"rotor.auxBearing{b}.stepPrediction.horizon") in ij
        assert (f"{b}.stepPrediction.compliance.x", f"rotor.auxBearing{b}.stepPrediction.compliance.x") in ij
        assert (f"rotor.auxBearing{b}.contactForce.y", f"{b}.contactForce.y") not in ij
    # 2 bearings x (horizon + 2 axes x (force, 4 predictions, displacement, velocity))
    assert len(ij) == 2 * (1 + 2 * 7)
    p = write_study(tmp_path, fmu_dir, body, name="c")
    p.write_text(p.read_text().replace('wiring = "rotor-drop"', 'wiring = "rotor-drop"\ncoupling = "contract"'))
    contract = set(load_study(p).connections)
    assert len(contract) == 2 * 2 * 3 and ("rotor.auxBearingB.contactForce.x", "B.contactForce.x") in contract
    # The interface-Jacobian coupling runs Gauss-Seidel at a fixed step only.
    p.write_text(p.read_text().replace('coupling = "contract"\n', "").replace("step = 1e-5", 'step = 1e-5\nalgorithm = "adaptive"'))
    with pytest.raises(StudyError) as e:
        load_study(p)
    assert "simulation.algorithm" in str(e.value) and 'coupling = "contract"' in str(e.value)
    p.write_text(p.read_text().replace('wiring = "rotor-drop"', 'wiring = "rotor-drop"\ncoupling = "tight"'))
    with pytest.raises(StudyError) as e:
        load_study(p)
    assert "system.coupling" in str(e.value) and "`tight`" in str(e.value)
