"""Isotropic linear-elastic material of a solid body."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rotormbs.errors import ModelError

__all__ = ["SolidMaterial"]


@dataclass(frozen=True)
class SolidMaterial:
    """Isotropic linear-elastic material.

    Parameters
    ----------
    youngs_modulus : float
        Young's modulus (Pa).
    poissons_ratio : float
        Poisson's ratio (-), in (-1, 0.5).
    density : float
        Mass density (kg/m^3).
    """

    youngs_modulus: float
    poissons_ratio: float
    density: float

    def __post_init__(self):
        if not self.youngs_modulus > 0.0:
            raise ModelError(f"material: youngs_modulus must be > 0 Pa, got {self.youngs_modulus}")
        if not -1.0 < self.poissons_ratio < 0.5:
            raise ModelError(
                f"material: poissons_ratio must be in (-1, 0.5), got {self.poissons_ratio}"
            )
        if not self.density > 0.0:
            raise ModelError(f"material: density must be > 0 kg/m^3, got {self.density}")

    def elasticity_matrix(self) -> np.ndarray:
        """6x6 isotropic elasticity matrix (Pa), Voigt order xx, yy, zz, yz, xz, xy.

        Shear strains are engineering strains (gamma = 2 epsilon).
        """
        e, nu = self.youngs_modulus, self.poissons_ratio
        lame_lambda = e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu))
        shear_modulus = e / (2.0 * (1.0 + nu))
        d = np.zeros((6, 6))
        d[:3, :3] = lame_lambda
        d[np.arange(3), np.arange(3)] += 2.0 * shear_modulus
        d[np.arange(3, 6), np.arange(3, 6)] = shear_modulus
        return d
