"""Checks shared by the tests of a rotor's start accelerations."""

import numpy as np


def assert_blade_nodes_centripetal(rotor, model, accelerations, speed: float) -> None:
    """Every off-axis Lie-group node of ``rotor`` (the blade nodes; a turbo or shaft node
    on the axis is left out) starts with the centripetal acceleration of a rigid spin at
    ``speed`` (rad/s) to 1e-3 of it, and there are as many as ``model``'s blade rows have
    nodes."""
    import exudyn as exu

    mbs, checked = rotor.mbs, 0
    for node in range(mbs.systemData.NumberOfNodes()):
        if str(mbs.GetNode(node)["nodeType"]) != "RigidBodyRotVecLG":
            continue
        x, y, _ = mbs.GetNodeOutput(node, exu.OutputVariableType.Position)
        if np.hypot(x, y) < 1e-9:
            continue  # a shaft or turbo node on the axis
        first = mbs.GetNodeODE2Index(node)
        centripetal = -speed**2 * np.array([x, y, 0.0])
        assert np.max(np.abs(accelerations[first:first + 3] - centripetal)) < (
            1e-3 * speed**2 * np.hypot(x, y))
        checked += 1
    assert checked == sum(row.groups * (row.elements * 2 + 1) for row in model.blade_rows)
