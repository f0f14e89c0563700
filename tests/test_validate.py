"""Cross-validation of the two models (linear FE vs nonlinear Exudyn)."""

import json
from pathlib import Path

import pytest

import rotormbs

pytestmark = pytest.mark.exudyn
MODELS = Path(__file__).resolve().parents[1] / "models"


def test_campbell_identified_from_transients_matches_linear():
    """Friswell 5.9.1, first pair at rest and at 1240 rpm: frequencies identified from kicked
    transients of the nonlinear model (matrix pencil on x + i y) within 1 % of the linear
    Campbell diagram, and the sign of each identified pole gives the same whirl direction
    as the linear model's orbit test (the check matches by signed frequency)."""
    from rotormbs.validate import campbell_checks

    model = rotormbs.load_model(MODELS / "friswell_5_9_1.toml")
    checks, _, _ = campbell_checks(model, [0.0, 130.0], n_modes=2)
    assert len(checks) == 4
    failed = [c for c in checks if not c.passed]
    assert not failed, failed


def test_validate_cli_quick(tmp_path, capsys):
    """The quick validation passes, writes the JSON schema and the report, and says on
    stderr which stage it is in."""
    from rotormbs.cli import main

    code = main(["validate", str(MODELS / "friswell_5_9_1.toml"), "--quick", "--speeds-rpm",
                 "0", "--out", str(tmp_path)])
    data = json.loads((tmp_path / "validation.json").read_text())
    assert code == 0
    assert {"name", "quantity", "linear", "multibody", "error", "tolerance", "passed"} == set(
        data["checks"][0])
    assert all(c["passed"] for c in data["checks"])
    assert (tmp_path / "report.md").read_text().startswith("# Validation: ")
    err = capsys.readouterr().err
    assert "validate: Campbell: kicked constant-speed transients at 1 speed" in err
    assert "validate: FRF at 0 rpm" in err
    # the same transients in two worker processes give the same checks, bit for bit
    assert main(["validate", str(MODELS / "friswell_5_9_1.toml"), "--quick", "--speeds-rpm",
                 "0", "--out", str(tmp_path / "jobs"), "--jobs", "2"]) == 0
    assert json.loads((tmp_path / "jobs" / "validation.json").read_text()) == data
    assert "2 transients in 2 worker processes" in capsys.readouterr().err


@pytest.mark.slow
def test_runup_peak_converges_to_critical_speed():
    """Jeffcott rotor: run-up peaks at sweep rates 1e-3 and 2.5e-4 (dOmega/dt / w_c^2)
    extrapolated to zero rate within 2 % of the linear first forward critical speed."""
    from rotormbs.validate import runup_peak_check

    checks, data = runup_peak_check(rotormbs.load_model(MODELS / "jeffcott.toml"))
    assert checks[0].passed, (checks, data)


@pytest.mark.slow
@pytest.mark.parametrize("name, extra", [
    ("friswell_5_9_1", []),
    ("jeffcott", []),
    ("mstmp", ["--speeds-rpm", "0:36000:3", "--jobs", "2"]),  # 20 min on 2 cores
    ("journal_rotor", ["--jobs", "2"]),  # committed from one process: the same numbers
])
def test_committed_report_regenerates(tmp_path, name, extra):
    """docs/validation/NAME is reproducible: the same command gives the same checks, all
    passing, with multibody values equal to the committed ones within 1e-6 relative
    (same code, same steps: the runs are deterministic)."""
    from rotormbs.cli import main

    committed = json.loads((MODELS.parent / "docs" / "validation" / name
                            / "validation.json").read_text())
    code = main(["validate", str(MODELS / f"{name}.toml"), "--out", str(tmp_path)] + extra)
    fresh = json.loads((tmp_path / "validation.json").read_text())
    assert code == 0
    assert [c["name"] for c in fresh["checks"]] == [c["name"] for c in committed["checks"]]
    for new, old in zip(fresh["checks"], committed["checks"], strict=True):
        assert new["passed"]
        assert new["multibody"] == pytest.approx(old["multibody"], rel=1e-6)


def test_validate_jobs_must_be_a_positive_count(tmp_path, capsys):
    """--jobs 0 ends with exit code 2 and one line naming the flag and the value got."""
    from rotormbs.cli import main

    with pytest.raises(SystemExit) as info:
        main(["validate", str(MODELS / "jeffcott.toml"), "--out", str(tmp_path),
              "--jobs", "0"])
    assert info.value.code == 2
    assert capsys.readouterr().err == (
        "rotormbs validate: error: argument --jobs: expected a whole number >= 1, got '0'\n")
    assert not (tmp_path / "validation.json").exists()


def test_validate_refuses_speeds_for_a_journal_rotor(tmp_path, capsys):
    """A rotor in journal bearings is checked at speeds its linear threshold sets: given
    speeds end the command with one line naming the model, before any transient."""
    from rotormbs.cli import main

    model = MODELS / "journal_rotor.toml"
    code = main(["validate", str(model), "--speeds-rpm", "0:3000:2", "--out", str(tmp_path)])
    assert code == 2  # bad input
    assert capsys.readouterr().err == (
        f"rotormbs validate: error: {model}: a rotor in journal bearings is checked at "
        "speeds set by its linear stability threshold (0.4, 0.8 and 1.1 times it and a "
        "run-up through it), so speeds cannot be given\n")
    assert not (tmp_path / "validation.json").exists()


def test_measured_frf_peak_is_found_anywhere_within_the_frequency_tolerance():
    """A lightly damped measured peak 0.4 % below the linear one (14 rad/s at a bin
    spacing of 1.4 rad/s; the pump's 572 Hz peak at 36,000 rpm lies 0.9 % below) is the
    peak compared, not the point at the edge of a narrower search; with a 0.1 % tolerance
    the search stays at the edge of its band."""
    import numpy as np

    from rotormbs.validate.response import measured_peak

    omegas = np.arange(3400.0, 3800.0, 1.43)
    linear_peak, measured_at = 3596.7, 3582.3
    measured = 1.0 / np.abs(omegas**2 - measured_at**2 + 2j * 0.004 * measured_at * omegas)
    i = int(np.argmin(np.abs(omegas - linear_peak)))
    j = measured_peak(omegas, measured, i, 0.01)
    assert abs(omegas[j] - measured_at) <= 1.43 / 2
    narrow = measured_peak(omegas, measured, i, 0.001)
    assert omegas[i] - omegas[narrow] == pytest.approx(0.001 * omegas[i], abs=1.43)
