"""Energy balance of an undamped free spin of the multibody (beam) rotor."""

from pathlib import Path

import numpy as np
import pytest

import rotormbs
from rotormbs.profiles import SpeedProfile

pytestmark = pytest.mark.exudyn
MODELS = Path(__file__).resolve().parents[1] / "models"


def _free_spin(spectral_radius):
    """Friswell rotor (undamped bearings) spinning freely at 300 rad/s: the drive is
    switched off (zero stiffness and damping), a short lateral force pulse at the first
    disk sets it whirling. Returns time and total energy (kinetic of beams and disks,
    strain of beams, bearing springs) after the pulse."""
    import exudyn as exu
    import exudyn.utilities as ut

    from rotormbs.mbs.options import MultibodyOptions
    from rotormbs.mbs.runup import IntegratorSettings, LateralPulse, simulate_runup

    model = rotormbs.load_model(MODELS / "friswell_5_9_1.toml")
    pulse = 2e-3
    built = {}
    energy_outputs = {
        "BeamGeometricallyExact3D": ("KineticEnergy", "PotentialEnergy"),
        "RigidBody": ("KineticEnergy",),
        "ConnectorCartesianSpringDamper": ("PotentialEnergy",),
    }

    def setup(rotor):
        mbs = rotor.mbs
        mbs.SetObjectParameter(rotor.drive, "stiffness", 0.0)
        mbs.SetObjectParameter(rotor.drive, "damping", 0.0)
        built["rotor"], built["sensors"] = rotor, []
        for item in range(mbs.systemData.NumberOfObjects()):
            kind = mbs.GetObject(item)["objectType"]
            sensor = ut.SensorObject if kind.startswith("Connector") else ut.SensorBody
            for output in energy_outputs.get(kind, ()):
                built["sensors"].append(mbs.AddSensor(sensor(
                    **({"objectNumber": item} if sensor is ut.SensorObject else
                       {"bodyNumber": item}), storeInternal=True,
                    outputVariableType=getattr(exu.OutputVariableType, output))))

    speed = 300.0
    profile = SpeedProfile(kind="ramp", final_speed=speed, start_speed=speed, ramp_time=1e-9)
    result = simulate_runup(model, profile, 0.25,
                            IntegratorSettings(step=2e-4, spectral_radius=spectral_radius),
                            progress=False, setup=setup, pulse=LateralPulse(0.5, 0.5, pulse),
                            options=MultibodyOptions(shaft="beam"))
    assert result.complete, result.message
    mbs = built["rotor"].mbs
    data = [mbs.GetSensorStoredData(s) for s in built["sensors"]]
    time = data[0][:, 0]
    total = np.sum([d[:, 1] for d in data], axis=0)
    after = time > 2 * pulse
    return time[after], total[after], result


def test_undamped_free_spin_conserves_energy():
    """Undamped, undriven spin after a kick: the total energy (about 5e4 J, nearly all spin)
    stays constant within 1e-5 relative over 0.25 s (about 12 revolutions; measured
    3.6e-7) and can only decrease (generalised-alpha's numerical dissipation at spectral
    radius 0.9; at 0.99 and 1.0 Newton failed on this beam, as the field notes report for
    joints); the spin speed stays constant (no drive, no damping)."""
    time, energy, result = _free_spin(0.9)
    drift = np.max(np.abs(energy - energy[0])) / energy[0]
    assert drift < 1e-5, drift
    assert energy[-1] <= energy[0] * (1 + 1e-12)
    assert np.ptp(result.speed[result.time > 0.01]) / 300.0 < 1e-3
