"""Verification cases of geometric (centrifugal) stiffness.

Three cases hold a nonlinear Exudyn model against linear models with and without the
geometric stiffness of the steady preload (``rotormbs verify geometric-stiffness``):

- :mod:`rotormbs.verify.kane`: the Kane, Ryan & Banerjee (1987) spin-up beam, its linear
  floating-frame models in :mod:`rotormbs.verify.floating_frame`;
- :mod:`rotormbs.verify.blade`: a blade clamped to a spinning hub, flap frequencies against
  the linear centrifugal-stiffness model and Wright et al. (1982);
- :mod:`rotormbs.verify.gimbal`: Likins' spring-restrained gimbal in a spinning housing
  (seed 002, eq. 3-21).

Exudyn is imported only inside the functions that build multibody models.
"""
