"""Bad input as a new user gives it: every failure that is the input's fault ends with exit
code 2 and one line on stderr naming the file, item and field (or the flag), what was
expected and what was got; numerical failures on extreme input are AnalysisErrors.
Messages are matched word for word."""

import os
from pathlib import Path

import pytest
import scipy.sparse.linalg as spla
from cli_run import cli

import rotormbs
from rotormbs.cli import COMMAND_MODULES
from rotormbs.errors import AnalysisError, ModelError, numerical_failures

MODELS = Path(__file__).resolve().parents[1] / "models"
FRISWELL = str(MODELS / "friswell_5_9_1.toml")
RUNUP_MODEL = str(MODELS / "friswell_runup.toml")

GOOD = """
[materials.steel]
E = 211e9
G = 81.2e9
rho = 7810

[[shaft]]
length = 1.0
outer_diameter = 0.05
material = "steel"

[[disk]]
position = 0.5
mass = 10.0
Ip = 0.1
Id = 0.05

[[bearing]]
position = 0.0
kxx = 1e6
kyy = 1e6

[[bearing]]
position = 1.0
kxx = 1e6
kyy = 1e6
"""


def model_file(tmp_path, text=GOOD, name="x.toml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


# --- model files ---------------------------------------------------------------------------


def test_model_that_is_not_utf8(tmp_path, capsys):
    path = tmp_path / "latin1.toml"
    path.write_bytes(GOOD.replace("steel", "st\xe4hl").encode("latin-1"))
    code, _, err = cli(capsys, ["modal", str(path), "--speed-rpm", "0", "--out",
                                str(tmp_path / "out")])
    offset = GOOD.index("steel") + 2
    assert code == 2
    assert err == (f"rotormbs modal: error: {path}: expected a model file in UTF-8 text, got "
                   f"byte 0xe4 at offset {offset} that is not UTF-8\n")


@pytest.mark.parametrize("old, new, message", [
    ("mass = 10.0", "mass = 1000000000000000000000000000000",
     "x.toml: disk 1: mass must be a number (in kg) written as a float (e.g. 1e+30) when it "
     "is this large, got the integer 1000000000000000000000000000000"),
    ("[[disk]]\nposition = 0.5\nmass = 10.0\nIp = 0.1\nId = 0.05",
     '[[disk]]\nposition = 0.5\nouter_diameter = 1e300\nwidth = 0.1\nmaterial = "steel"',
     "x.toml: disk 1: the numbers overflow or underflow in double precision (OverflowError: "
     "(34, 'Numerical result out of range')); a model value or option is far too large or "
     "too small"),
    ("[[bearing]]\nposition = 0.0\nkxx = 1e6\nkyy = 1e6",
     '[[bearing]]\nposition = 0.0\ntype = "amb"\ngap = 1e-300\nbias_current = 2.0\n'
     "pole_area = 4e-4\nturns = 200\nkp = 8000.0\nkd = 3.0",
     "x.toml: bearing 1: gap 1e-300 m: the magnet's position stiffness k_s (gap**3) and "
     "current gain k_i (gap**2) are not finite and non-zero in double precision, got k_s = "
     "-inf N/m, k_i = inf N/A; expected a gap of micrometres to millimetres"),
])
def test_extreme_model_values_are_model_errors(tmp_path, old, new, message):
    assert old in GOOD
    path = model_file(tmp_path, GOOD.replace(old, new))
    with pytest.raises(ModelError) as info:
        rotormbs.load_model(path)
    assert str(info.value).replace(str(path), "x.toml") == message


@pytest.mark.parametrize("old, new, analysis, message", [
    ("rho = 7810", "rho = 1e-300", "modal",
     "{path}: modal analysis: the numbers overflow or underflow in double precision "
     "(FloatingPointError: the state matrix has entries that are not finite); a model value "
     "or option is far too large or too small"),
    ("length = 1.0", "length = 1e300", "modal",
     "{path}: modal analysis: the numbers overflow or underflow in double precision "
     "(FloatingPointError: the mass matrix has entries that are not finite); a model value or "
     "option is far too large or too small"),
    ("outer_diameter = 0.05", "outer_diameter = 1e300", "campbell",
     "{path}: assembly: the numbers overflow or underflow in double precision "
     "(OverflowError: (34, 'Numerical result out of range')); a model value or option is far "
     "too large or too small"),
])
def test_overflow_in_an_analysis_is_an_analysis_error(tmp_path, old, new, analysis, message):
    text = GOOD.replace(old, new)
    if new == "rho = 1e-300":
        # one bearing made anisotropic: the undamped isotropic rotor's eigenvalues come from
        # rotormbs.linear.isotropic, whose Cholesky factors keep this massless shaft's
        # 1e150 rad/s modes finite; the general state matrix (M^-1 K) overflows
        text = text.replace("kyy = 1e6", "kyy = 2e6", 1)
    path = model_file(tmp_path, text)
    model = rotormbs.load_model(path)
    with pytest.raises(AnalysisError) as info:
        if analysis == "modal":
            rotormbs.modal(model, 0.0, n_modes=4)
        else:
            rotormbs.campbell(model, [0.0, 100.0], n_modes=2)
    assert str(info.value) == message.format(path=path)


def test_overflowing_speed_on_the_command_line(tmp_path, capsys):
    code, _, err = cli(capsys, ["modal", FRISWELL, "--speed-rpm", "1e300", "--out",
                                str(tmp_path)])
    assert code == 2
    assert err == ("rotormbs modal: error: --speed-rpm: expected speeds up to 1e+07 rpm "
                   "(faster than any machine rotor), got 1e+300 rpm\n")


@pytest.mark.parametrize("failure, message", [
    (spla.ArpackNoConvergence("No convergence (361 iterations, 0/20 eigenvectors "
                              "converged)", [], []),
     "modal analysis: the sparse eigen-solver did not converge (ARPACK error -1: No "
     "convergence (361 iterations, 0/20 eigenvectors converged)); the model's stiffness or "
     "mass values are extreme, or far apart"),
    (__import__("numpy").linalg.LinAlgError("The leading minor of order 2 of B is not "
                                            "positive definite."),
     "modal analysis: a matrix is not positive definite (The leading minor of order 2 of B "
     "is not positive definite.); a mass, inertia or stiffness is extreme or far apart from "
     "the others"),
    (MemoryError(), "modal analysis: not enough memory; ask for fewer points, speeds or modes"),
])
def test_numerical_library_failures_become_analysis_errors(failure, message):
    with pytest.raises(AnalysisError) as info, numerical_failures("modal analysis"):
        raise failure
    assert str(info.value) == message


def test_a_bug_is_not_hidden_as_bad_input():
    with pytest.raises(KeyError), numerical_failures("modal analysis"):
        raise KeyError("not a numerical failure")


# --- the output folder, checked before any computation --------------------------------------


@pytest.mark.parametrize("out, message", [
    ("{file}", "--out {file}: expected a folder, but it is a file"),
    ("{file}/sub", "--out {file}/sub: expected a folder, but it is under '{file}', which is "
                   "a file"),
    ("", "--out: expected a folder path, got ''"),
    ("/proc/rotormbs-out", "--out /proc/rotormbs-out: expected a writable folder, got No such "
                           "file or directory"),
])
@pytest.mark.parametrize("command", [
    ["modal", FRISWELL, "--speed-rpm", "0"],
    ["campbell", FRISWELL, "--speeds-rpm", "0:1000:3"],
    ["frf", FRISWELL, "--speed-rpm", "0", "--input", "0.5:x", "--output", "0.5:x",
     "--freq-hz", "1:10:3"],
    ["unbalance", RUNUP_MODEL, "--speeds-rpm", "0:1000:3", "--station", "0.5"],
    ["runup", RUNUP_MODEL, "--to-rpm", "100", "--duration", "0.01"],
])
def test_bad_output_folder(tmp_path, capsys, monkeypatch, command, out, message):
    import rotormbs.linear.assembly as assembly

    def no_computation(*args, **kwargs):
        raise AssertionError("computed before the output folder was checked")

    monkeypatch.setattr(assembly, "assemble", no_computation)
    monkeypatch.setattr("rotormbs.model.load_model", no_computation)
    afile = tmp_path / "afile"
    afile.write_text("")
    code, _, err = cli(capsys, command + ["--out", out.format(file=afile)])
    assert code == 2
    assert err == f"rotormbs {command[0]}: error: {message.format(file=afile)}\n"


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into any folder")
def test_unwritable_output_folder(tmp_path, capsys):
    locked = tmp_path / "locked"
    locked.mkdir(mode=0o500)
    code, _, err = cli(capsys, ["modal", FRISWELL, "--speed-rpm", "0", "--out", str(locked)])
    assert code == 2
    assert err == (f"rotormbs modal: error: --out {locked}: expected a writable folder, got "
                   "Permission denied\n")


# --- one vocabulary -------------------------------------------------------------------------


@pytest.mark.parametrize("args, message", [
    (["modal", FRISWELL, "--speeds-rpm", "0:100:5"],
     "rotormbs modal: error: --speeds-rpm: modal has no --speeds-rpm; --speed-rpm takes one "
     "speed S (rpm)\n"),
    (["campbell", FRISWELL, "--speed-rpm", "100"],
     "rotormbs campbell: error: --speed-rpm: campbell has no --speed-rpm; --speeds-rpm takes "
     "speeds S or START:STOP:N (rpm)\n"),
    (["frf", FRISWELL, "--speed-rpm", "0:100:5", "--input", "0.5:x", "--output", "0.5:x",
      "--freq-hz", "1:10:3"],
     "rotormbs frf: error: --speed-rpm: expected one speed >= 0 rpm, got the range "
     "'0:100:5'; START:STOP:N speeds are --speeds-rpm, of campbell, unbalance and validate\n"),
    (["frf", FRISWELL, "--speed-rpm", "0", "--input", "0.5:x", "--output", "0.5:x",
      "--freq-hz", "-5:100:50"],
     "rotormbs frf: error: --freq-hz: frequencies must not be negative, got '-5:100:50'\n"),
    (["modal", FRISWELL, "--speed-rpm", "-100"],
     "rotormbs modal: error: --speed-rpm: speeds must not be negative, got -100 rpm\n"),
    (["frf", FRISWELL, "--speed-rpm", "0", "--input", "0.5:x", "--output", "2.5:x",
      "--freq-hz", "1:10:3"],
     "rotormbs frf: error: --output: position 2.5 m is off the shaft (0 to 1.5 m)\n"),
    (["frf", FRISWELL, "--speed-rpm", "0", "--input", "turbo@0.5:x", "--output", "0.5:x",
      "--freq-hz", "1:10:3"],
     "rotormbs frf: error: --input: unknown body 'turbo'; the model has shaft\n"),
    (["unbalance", RUNUP_MODEL, "--speeds-rpm", "0:100:5", "--output", "0.5"],
     "rotormbs unbalance: error: --output: unbalance reports the orbit at a station: give "
     "--station POS (m); --output POS:DOF is a point of frf and modaltest\n"),
    (["unbalance", RUNUP_MODEL, "--speeds-rpm", "0:100:5", "--station", "0.5",
      "--unbalance", "2.5:1e-4:0"],
     "rotormbs unbalance: error: --unbalance: position 2.5 m is off the shaft (0 to 1.5 m)\n"),
    (["campbell", FRISWELL, "--speeds-rpm", "0:100:1000000000"],
     "rotormbs campbell: error: --speeds-rpm: expected START:STOP:N with STOP > START and "
     "2 <= N <= 100000 (e.g. 0:10000:51), got '0:100:1000000000'\n"),
])
def test_vocabulary_refusals(tmp_path, capsys, args, message):
    code, _, err = cli(capsys, args + ["--out", str(tmp_path / "out")])
    assert code == 2
    assert err == message


def test_version(capsys):
    code, out, _ = cli(capsys, ["--version"])
    assert code == 0 and out == f"rotormbs {rotormbs.__version__}\n"


def test_top_level_help_lists_every_command(capsys):
    code, out, _ = cli(capsys, ["--help"])
    assert code == 0
    listed = [line.split()[0] for line in out.split("commands:")[1].split("values,")[0]
              .splitlines()[2:] if line.startswith("    ") and not line.startswith("      ")]
    assert listed == list(COMMAND_MODULES)
    assert "--station [BODY@]POS" in out and "--speeds-rpm START:STOP:N" in out


def test_more_modes_than_the_model_has_is_said(tmp_path, capsys):
    code, _, err = cli(capsys, ["modal", FRISWELL, "--speed-rpm", "0", "--modes", "500",
                                "--out", str(tmp_path)])
    assert code == 0
    assert err == ("rotormbs modal: warning: --modes 500: the model has 28 oscillating modes; "
                   "28 are reported\n")
