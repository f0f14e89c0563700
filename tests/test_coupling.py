"""Structure–rotor modal synthesis (seed 000_c61f2f4e690ad57b.txt) against independent paths.

The main reference is the direct model: the same lumped structure and the full rotor beam
model assembled in physical coordinates and solved by complex frequency response, with the
same Rayleigh damping, so that the synthesis must agree to round-off once all modes are kept.
"""

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

from rotormbs.errors import AnalysisError
from rotormbs.linear.assembly import assemble
from rotormbs.linear.coupling import (
    SPIN_SKEW,
    RayleighDamping,
    assemble_direct,
    convergence_study,
    couple,
    coupled_natural_frequencies,
    load_coupling_input,
    relative_error,
    rotor_free_modes,
    structure_modes_for,
)
from rotormbs.linear.structure import Joint, LumpedStructure, Spring
from rotormbs.model import Bearing
from rotormbs.units import rpm_to_rad_s

SPEED = rpm_to_rad_s(4500.0)
FREQS = np.linspace(0.5, 25.0, 99)
MEMBER, FAN = "front link", 0.12


MODELS = Path(__file__).resolve().parents[1] / "models"


@pytest.fixture(scope="module")
def example():
    return load_coupling_input(MODELS / "strom_fan.toml")


def test_example_frequencies_are_those_of_the_seed(example):
    """Seed 000, numerical example: structure 3, 7, 11 Hz (rotor rigid), rotor free-free
    10, 14, 17 Hz. The lateral structure modes are tuned to 3, 7, 11 Hz (0.5 %), the rotor's
    to within 3 % (each appears in x and in y)."""
    structure = example.structure.frequencies_hz
    assert structure[[0, 2, 4]] == pytest.approx([3.0, 7.0, 11.0], rel=5e-3)
    rotor = example.rotor.frequencies_hz
    assert rotor[[0, 2, 4]] == pytest.approx([10.0, 14.0, 17.0], rel=3e-2)
    assert rotor[1::2][:3] == pytest.approx(rotor[0::2][:3], rel=1e-9)


def test_free_free_modes_make_inertia_coupling_vanish(example):
    """Seed 000 eq. (14)-(15): A' m^R Phi = 0 for free-free modes, hence m^SR = 0; modes of
    the same rotor on bearings do not have the property (the coupling is of order one)."""
    rotor = example.rotor
    scale = np.sqrt(np.outer(np.diag(rotor.rigid_mass), rotor.generalised_masses))
    assert np.max(np.abs(rotor.inertia_coupling) / scale) < 1e-9
    coupled = couple(example.structure, rotor)
    assert np.max(np.abs(coupled.inertia_coupling)) < 1e-9 * np.max(np.abs(coupled.mass))

    model = rotor.system.model
    supported = dataclasses.replace(model, bearings=(
        Bearing(position=0.8, kxx=1e7, kyy=1e7), Bearing(position=1.4, kxx=1e7, kyy=1e7)))
    system = assemble(supported)
    import scipy.linalg as la

    _, shapes = la.eigh(system.stiffness.toarray(), system.mass.toarray())
    shapes = shapes[:, :6]
    assert np.array_equal(system.nodes_z, rotor.system.nodes_z)
    coupling = rotor.rigid_body_matrix.T @ (system.mass @ shapes)
    ratio = np.abs(coupling) / np.sqrt(np.outer(np.diag(rotor.rigid_mass), np.ones(6)))
    assert np.max(ratio) > 0.1


def test_rayleigh_damping_ratio_at_band_ends():
    damping = RayleighDamping.from_ratio(0.02, 3.0, 17.0)
    for f in (3.0, 17.0):
        assert damping.ratio_at(2 * np.pi * f) == pytest.approx(0.02, rel=1e-12)
    assert damping.ratio_at(2 * np.pi * 7.0) < 0.02


@pytest.mark.parametrize("spin_axis", ["reference", "local"])
def test_synthesis_with_all_modes_equals_direct_model(example, spin_axis):
    """With all structure modes and all free-free rotor modes the basis spans the physical
    DOF: member loads and natural frequencies must equal the direct model's (round-off)."""
    damping = example.damping
    coupled = couple(example.structure, example.rotor, spin_axis, damping, ("fan",))
    direct = assemble_direct(example.lumped, example.rotor, spin_axis, damping, ("fan",))
    assert coupled.n_dofs == direct.n_dofs
    synthesis = coupled.member_load(MEMBER, SPEED, FREQS, FAN)
    reference = direct.member_load(MEMBER, SPEED, FREQS, FAN)
    assert relative_error(synthesis, reference) < 1e-7
    assert coupled_natural_frequencies(coupled)[:20] == pytest.approx(
        coupled_natural_frequencies(direct)[:20], rel=1e-7)


def test_synthesis_converges_to_direct_model_as_modes_are_added(example):
    """Synthesis error in the front-link load (largest error over 0.5-25 Hz, 99 points, over
    the largest load) vs the number of rotor modes, all 8 structure modes kept. Measured:
    0 rotor modes 2.0, 6: 0.50, 16: 0.014, 40: 0.0025, 60: 6.7e-4, all 100: 1.3e-9."""
    counts = [(8, 0), (8, 6), (8, 16), (8, 40), (8, 60), (8, example.rotor.n_modes)]
    rows = convergence_study(example.lumped, example.rotor, SPEED, FREQS, MEMBER, FAN,
                             "reference", example.damping, counts, ("fan",))
    errors = [row["relative_error"] for row in rows]
    assert all(later < earlier for earlier, later in zip(errors, errors[1:], strict=False))
    assert errors[0] > 0.5
    assert errors[3] < 0.05
    assert errors[-1] < 1e-7


def test_static_member_load_follows_the_lever_rule(example):
    """The pylon joint carries both links, so the static link loads are statically
    determinate: a unit force at the fan (z = 0.12 m) gives F_front = (1.4 - 0.12) / (1.4 -
    0.8) N in the front link whatever the flexibility; the dynamic load tends to it."""
    coupled = couple(example.structure, example.rotor.truncated(24), damping=example.damping)
    load = coupled.member_load(MEMBER, SPEED, np.array([0.0, 1e-3]), FAN)
    lever = (1.4 - 0.12) / (1.4 - 0.8)
    assert np.abs(load.static_load) == pytest.approx([lever, lever], rel=1e-9)
    assert load.amplification[0] == pytest.approx([1.0, 1.0], rel=1e-9)


def test_gyroscopic_matrix_symmetry(example):
    """Seed 000 eq. (43): with the spin vector along the rigid-body reference the gyroscopic
    matrix is not skew, G^SR + G^RS' = -I_2 (T^3 phi^R)' S B^(f) (derived in
    docs/coupling.md); with the spin about the disk's own axis it is skew."""
    structure, rotor = example.structure, example.rotor.truncated(6)
    local = couple(structure, rotor, "local", spinning_disks=("fan",))
    assert np.max(np.abs(local.gyroscopic + local.gyroscopic.T)) < 1e-12 * np.max(
        np.abs(local.gyroscopic))
    reference = couple(structure, rotor, "reference", spinning_disks=("fan",))
    g_sr = reference.block(reference.gyroscopic, "S", "R")
    g_rs = reference.block(reference.gyroscopic, "R", "S")
    fan = rotor.system.model.disks[0]
    psi = structure.rigid_body_shapes[0][[2, 3]]
    beta = rotor.shape_rows(fan.position)[[2, 3]]
    assert g_sr + g_rs.T == pytest.approx(-fan.Id * psi.T @ SPIN_SKEW @ beta, abs=1e-9)
    assert np.max(np.abs(g_sr + g_rs.T)) > 0.1 * np.max(np.abs(g_sr))
    assert np.max(np.abs(g_sr - g_rs.T)) > 0.1 * np.max(np.abs(g_sr))
    # The rotor-rotor block with the reference axis carries I_1 - I_2 (eq. 30, 42).
    g_rr = reference.block(reference.gyroscopic, "R", "R")
    assert g_rr == pytest.approx((fan.Ip - fan.Id) * beta.T @ SPIN_SKEW @ beta, abs=1e-9)


def test_rigid_rotor_gyroscopics_match_disk_matrix(example):
    """With no rotor modes both spin-axis choices reduce to the disk's own gyroscopic matrix
    (rotormbs.linear.elements.disk_matrices) carried by the rigid-body motion."""
    from rotormbs.linear.elements import disk_matrices
    from rotormbs.linear.structure import rigid_body_rows

    structure, rotor = example.structure, example.rotor.truncated(0)
    phi_r = structure.rigid_body_shapes[0]
    expected = np.zeros((structure.n_modes, structure.n_modes))
    for disk in rotor.system.model.disks:
        a = rigid_body_rows(disk.position, rotor.reference_position)
        expected += (a @ phi_r).T @ disk_matrices(disk.mass, disk.Ip, disk.Id).gyroscopic @ (
            a @ phi_r)
    for axis in ("reference", "local"):
        assert couple(structure, rotor, axis).gyroscopic == pytest.approx(expected, abs=1e-9)


def test_two_identical_rotors_by_extending_q(example):
    """Seed 000, concluding remark: more rotors by extending q. Two copies of the example
    rotor on two pylons of one wing: q = (q^S, q^R1, q^R2), and with all modes the
    synthesis equals the direct model of both rotors; loading one engine, the other's
    mirror link carries less than it."""
    joints = (Joint("wing", mass=40000.0),
              Joint("pylon 1", mass=600.0), Joint("front 1", rotor_position=0.8, rotor=0),
              Joint("rear 1", rotor_position=1.4, rotor=0),
              Joint("pylon 2", mass=600.0), Joint("front 2", rotor_position=0.8, rotor=1),
              Joint("rear 2", rotor_position=1.4, rotor=1))
    springs = [Spring("wing root", ("wing", "ground"), 2.0e7, 2.5e7)]
    for k in ("1", "2"):
        springs += [Spring(f"pylon-wing {k}", (f"pylon {k}", "wing"), 9.9e7, 1.29e7),
                    Spring(f"front link {k}", (f"pylon {k}", f"front {k}"), 1.556e7, 4.65e7),
                    Spring(f"rear link {k}", (f"pylon {k}", f"rear {k}"), 1.73e7, 4.76e7)]
    structure = LumpedStructure("two engines", joints, tuple(springs))
    rotors = (example.rotor, example.rotor)
    modes = structure_modes_for(structure, rotors)
    assert modes.n_rotors == 2
    damping = example.damping
    coupled = couple(modes, rotors, "reference", damping, ("fan",))
    assert coupled.n_dofs == modes.n_modes + 2 * example.rotor.n_modes
    direct = assemble_direct(structure, rotors, "reference", damping, ("fan",))
    freqs = FREQS[::3]
    loads = {}
    for member in ("front link 1", "front link 2"):
        synthesis = coupled.member_load(member, SPEED, freqs, FAN, rotor=0)
        loads[member] = direct.member_load(member, SPEED, freqs, FAN, rotor=0)
        assert relative_error(synthesis, loads[member]) < 1e-7
    loaded, other = loads["front link 1"], loads["front link 2"]
    assert np.max(np.abs(other.load)) < np.max(np.abs(loaded.load))
    truncated = couple(modes.truncated(10), (example.rotor.truncated(6),) * 2, "reference",
                       damping, ("fan",))
    assert truncated.n_dofs == 22


def test_tabulated_modes_give_the_same_result(example, tmp_path, models_dir):
    """A structure given as tabulated modes (JSON) gives the lumped model's synthesis."""
    example.structure.save(tmp_path / "airframe_modes.json")
    text = (models_dir / "strom_fan.toml").read_text(encoding="utf-8")
    head, _, tail = text.partition("[structure]")
    settings = "\n".join(line for line in tail.split("[[structure.joint]]")[0].splitlines()
                         if line.strip())
    (tmp_path / "tabulated.toml").write_text(
        head + "[structure]\n" + settings + '\nmodes_file = "airframe_modes.json"\n',
        encoding="utf-8")
    tabulated = load_coupling_input(tmp_path / "tabulated.toml")
    assert tabulated.lumped is None
    a = couple(*tabulated.modes_used(), damping=tabulated.damping, spinning_disks=("fan",))
    b = couple(*example.modes_used(), damping=example.damping, spinning_disks=("fan",))
    la, lb = (s.member_load(MEMBER, SPEED, FREQS, FAN) for s in (a, b))
    assert relative_error(la, lb) < 1e-12
    data = json.loads((tmp_path / "airframe_modes.json").read_text())
    assert set(data) == {"name", "frequencies_hz", "generalised_masses_kg", "joints", "rotors",
                         "interface", "springs"}


def test_rotor_with_bearings_is_refused(models_dir):
    from rotormbs.errors import ModelError
    from rotormbs.model import load_model

    with pytest.raises(ModelError, match="bearing 1: the coupled analysis needs a free-free"):
        rotor_free_modes(load_model(models_dir / "jeffcott.toml"))


def test_unknown_spinning_disk_is_refused(example):
    with pytest.raises(AnalysisError, match="spinning disk 'nose' is not a disk"):
        couple(example.structure, example.rotor.truncated(2), spinning_disks=("nose",))


STRUCTURE_HEAD = """
[materials.steel]
E = 2.1e11
nu = 0.3
rho = 7800

[[shaft]]
length = 1.0
outer_diameter = 0.1
material = "steel"
elements = 4

[structure]
member = "link"
force_position = 0.5
"""


@pytest.mark.parametrize(
    ("body", "message"),
    [
        ('[[structure.joint]]\nname = "a"\n', "structure: joint 1: mass must be positive for a "
         "joint that is neither fixed nor attached to the rotor, got 0 kg"),
        ('[[structure.joint]]\nname = "a"\nmass = 1.0\nspeed = 2\n',
         "structure: joint 1: unknown key 'speed'; valid keys: fixed, mass, name, "
         "rotor_position"),
        ('[[structure.joint]]\nname = "m"\nrotor_position = 0.2\nmass = 3.0\n',
         "structure: joint 1: mass 3 kg on an interface joint: its mass belongs to the rotor "
         "model, give it there (a disk) or on an adjacent joint"),
        ('[[structure.joint]]\nname = "m"\nrotor_position = 0.2\n[[structure.spring]]\n'
         'name = "link"\njoints = ["m", "pylon"]\nkx = 1e6\n',
         "structure: spring 1: joints: unknown joint 'pylon'; known: m, ground"),
        ('[[structure.joint]]\nname = "m"\nrotor_position = 0.2\n[[structure.spring]]\n'
         'name = "link"\njoints = ["m", "ground"]\nkx = -1e6\n',
         "structure: spring 1: kx must not be negative, got -1e+06 N/m"),
        ('[[structure.joint]]\nname = "m"\nrotor_position = 0.2\n[[structure.spring]]\n'
         'name = "strut"\njoints = ["m", "ground"]\nkx = 1e6\n',
         "structure: unknown spring 'link'; known: strut"),
    ],
)
def test_structure_errors_name_file_item_and_field(tmp_path, body, message):
    from rotormbs.errors import ModelError
    from rotormbs.linear.structure_input import load_structure

    path = tmp_path / "bad.toml"
    path.write_text(STRUCTURE_HEAD + body, encoding="utf-8")
    with pytest.raises(ModelError) as caught:
        load_structure(path)
    assert str(caught.value) == f"{path}: {message}"


def test_cli_couple_writes_json_and_plots(tmp_path):
    from rotormbs.cli import main

    out = tmp_path / "strom"
    code = main([
        "couple", str(MODELS / "strom_fan.toml"), "--freq-hz", "0.5:25:25",
        "--speed-rpm", "4500", "--rotor-modes", "12", "--out", str(out),
    ])
    assert code == 0
    data = json.loads((out / "couple.json").read_text())
    assert set(data["cases"]) == {"rigid engine", "flexible engine",
                                  "flexible engine, no gyroscopic",
                                  "flexible engine, half speed"}
    assert len(data["rotor_frequencies_hz"]) == 12
    assert data["convergence"][-1]["relative_error"] < 1e-7
    for name in ("interaction_lateral", "interaction_vertical", "gyroscopic_lateral",
                 "gyroscopic_vertical", "convergence"):
        assert (out / f"{name}.png").stat().st_size > 1000


def test_cli_couple_bad_speed_is_one_line(tmp_path, capsys):
    from rotormbs.cli import main

    code = main(["couple", str(MODELS / "strom_fan.toml"), "--freq-hz", "0.5:25:5",
                 "--speed-rpm", "0:100:3", "--out", str(tmp_path)])
    assert code == 2
    assert capsys.readouterr().err == (
        "rotormbs couple: error: --speed-rpm: expected one speed >= 0 rpm, got the range "
        "'0:100:3'; START:STOP:N speeds are --speeds-rpm, of campbell, unbalance and "
        "validate\n")


def test_example_trends_stated_in_docs(example):
    """docs/coupling.md, the example's trends (seed 000 Figs. 3-6), checked on the model
    file's settings: the gyroscopic matrix lowers the peak of the lowest structure mode
    (lateral, 3.0 Hz; rotor share of its energy 0 %) and raises the largest peak of the
    rotor-dominated band 9-13 Hz; the engine's pitch/yaw structure mode (6.3 Hz at rest)
    moves down progressively with speed (backward whirl), to about 3.6 Hz at 2250 rpm and
    2.0 Hz at 4500 rpm; interaction raises the load above 17 Hz."""
    from rotormbs.linear.coupling import coupling_study

    structure, rotor = example.modes_used()
    freqs = np.linspace(0.5, 25.0, 981)
    study = coupling_study(structure, rotor, SPEED, freqs, MEMBER, FAN, "reference",
                           example.damping, spinning_disks=("fan",))
    lateral = {name: case.amplification[:, 0] for name, case in study.cases.items()}
    near_3 = (freqs > 2.5) & (freqs < 3.1)
    assert lateral["flexible engine"][near_3].max() < lateral[
        "flexible engine, no gyroscopic"][near_3].max()
    band = (freqs > 9.0) & (freqs < 13.0)
    assert lateral["flexible engine"][band].max() > lateral[
        "flexible engine, no gyroscopic"][band].max()
    peaks = {name: freqs[np.argmax(values)] for name, values in lateral.items()}
    assert peaks["flexible engine, no gyroscopic"] == pytest.approx(6.25, abs=0.05)
    assert peaks["flexible engine, half speed"] == pytest.approx(3.58, abs=0.05)
    assert peaks["flexible engine"] == pytest.approx(2.05, abs=0.05)
    high = freqs > 17.0
    assert np.all(lateral["flexible engine"][high] > lateral["rigid engine"][high])


def test_reference_spin_axis_keeps_the_undamped_spectrum_neutral(example):
    """Although G is not skew with the seed's spin-vector assumption, the undamped example
    at 4500 rpm has all eigenvalues on the imaginary axis (no spurious growth or decay)."""
    import scipy.linalg as la

    structure, rotor = example.modes_used()
    coupled = couple(structure, rotor, "reference", None, ("fan",))
    n = coupled.n_dofs
    state = np.block([
        [np.zeros((n, n)), np.eye(n)],
        [-la.solve(coupled.mass, coupled.stiffness),
         -la.solve(coupled.mass, SPEED * coupled.gyroscopic)],
    ])
    values = la.eigvals(state)
    symmetric = 0.5 * (coupled.gyroscopic + coupled.gyroscopic.T)
    assert np.linalg.norm(symmetric) > 0.01 * np.linalg.norm(coupled.gyroscopic)
    assert np.max(np.abs(values.real) / np.abs(values)) < 1e-10


def test_low_gyroscopic_mode_whirls_backward(example):
    """docs/coupling.md: the engine's pitch/yaw mode that the fan's gyroscopic moment pulls
    down to about 2.05 Hz at 4500 rpm whirls backward (orbit sense of rotormbs.linear.dofs:
    h = -2 Im(conj(x) y) < 0 at the fan)."""
    import scipy.linalg as la

    structure, rotor = example.modes_used()
    coupled = couple(structure, rotor, "reference", None, ("fan",))
    n = coupled.n_dofs
    state = np.block([
        [np.zeros((n, n)), np.eye(n)],
        [-la.solve(coupled.mass, coupled.stiffness),
         -la.solve(coupled.mass, SPEED * coupled.gyroscopic)],
    ])
    values, vectors = la.eig(state)
    lowest = np.argmin(np.where(values.imag > 1e-6, values.imag, np.inf))
    assert values[lowest].imag / (2 * np.pi) == pytest.approx(2.05, abs=0.02)
    fan = coupled.rotor_rows(0, FAN)[:2] @ vectors[:n, lowest]
    sense = -2.0 * np.imag(np.conj(fan[0]) * fan[1]) / np.sum(np.abs(fan) ** 2)
    assert sense < -0.9
