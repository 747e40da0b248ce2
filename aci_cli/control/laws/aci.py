r"""``aci``: the paper's Object Translation law, the adaptive index alpha and v_trans (Eqs. 4-5)."""

from __future__ import annotations

import math

import numpy as np

from ...config.base import PositiveFloat, Strict


class AdaptiveBlend:
    r"""ACI: the admittance and the hand velocity blended by the adaptive index, :math:`v_{trans} =
    v_{adm} + \alpha v_h` (the paper, Sec. III.B.2, Eqs. 4-5).

    Over the window :math:`W_l` ending at the current time :math:`t_c`, compare how far the
    admittance would have moved the robot with how far the partner's hand moved (Eq. 4):

    .. math::

        \alpha = 1 - \frac{\| \int_{t_c - W_l}^{t_c} v_{adm}\, dt \|}
                          {\| \int_{t_c - W_l}^{t_c} v_h\, dt \| + \epsilon},
        \qquad \alpha \text{ saturated to } [0, 1],

    and mix the hand velocity in accordingly (Eq. 5):

    .. math::

        v_{trans} = v_{adm} + \alpha \, v_h .

    A rigid object transmits the partner's push, so :math:`v_{adm} \approx v_h` and
    :math:`\alpha \approx 0` (admittance alone); a slack rope transmits nothing, so
    :math:`v_{adm} \approx 0` and :math:`\alpha \approx 1` (the robot mirrors the hand).

    **The still partner (our choice; the paper leaves it open).** When the partner is still,
    both integrals are near zero and Eq. 4 gives :math:`\alpha \to 1`. On a rigid object that
    makes :math:`v_{trans} = v_{adm} + v_h` at the first push while the hand moves *with* the
    robot (:math:`v_h \approx v_{ee} \approx v_{trans}`): a positive-feedback loop of gain ~1,
    a transient runaway. So while the interface's still-partner rule holds
    (``obs.partner_still``), :math:`\alpha = 0`: the robot relies on the measured force alone.
    ``controller.translation.rest_displacement_m: 0`` restores Eq. 4 literally.

    The integrals are the interface's window (``obs.v_adm_integral``, ``obs.v_h_integral``,
    :class:`~aci_cli.control.translation.TranslationWindow`), with the paper's :math:`M, D`.

    Params: ``epsilon`` (:math:`\epsilon` of Eq. 4 [m]; default ``controller.translation.epsilon``).
    """

    class Params(Strict):
        epsilon: PositiveFloat

    def __init__(self, params: dict, dt: float):
        self.epsilon = float(self.Params(**params).epsilon)
        self.dt = float(dt)
        self.reset()

    def reset(self) -> None:
        self.alpha = 0.0

    def step(self, obs) -> tuple[np.ndarray, float]:
        if obs.partner_still:
            self.alpha = 0.0  # force only (see the class docstring)
        else:
            d_adm, d_h = obs.v_adm_integral, obs.v_h_integral
            disp_adm, disp_h = math.sqrt(d_adm.dot(d_adm)), math.sqrt(d_h.dot(d_h))
            self.alpha = min(1.0, max(0.0, 1.0 - disp_adm / (disp_h + self.epsilon)))  # Eq. 4
        return obs.v_adm + self.alpha * obs.v_h, self.alpha  # Eq. 5
