# SPDX-License-Identifier: MIT
"""The friction laws of gouge::friction, their methods vectorized over numpy arrays.

Steady laws mu_ss(I): Constant(mu_d), Power(mu0, s, phi) (eq. 14), Midi(mu_1, mu_2, I0); methods mu_ss(I),
dmu_ss_dI(I). Evolution laws: LengthFree(tau) (eq. 8), SlipControlled(D_c), Mixed(D_c, tau); methods rate(mu,
mu_ss, v), drate_dmu(v), drate_dmu_ss(v), drate_dv(mu, mu_ss, v), relaxation_slip(v). Rate-and-state:
RateStateParams(a, b, D_c, V_star, mu_star) with mu(V, theta), mu_classic, theta_ss, mu_ss, psi; Aging() and
Slip() with rate(V, theta, params) (make_state_evolution(name)); slip_rate(form, a, V_star, mu, psi) inverts
mu(V, psi) in either form of rate_state_forms(). Law(steady, evolution) is gouge::friction::AnyLaw; make_steady(name, **p) and
make_evolution(name, **p) build a law by name (steady_names(), evolution_names()). Granular scales:
relaxation_time (eq. 6), inertial_number, slider_numbers.
"""
from ._gouge import friction as _m

Constant = _m.Constant
Power = _m.Power
Midi = _m.Midi
LengthFree = _m.LengthFree
SlipControlled = _m.SlipControlled
Mixed = _m.Mixed
RateStateParams = _m.RateStateParams
Aging = _m.Aging
Slip = _m.Slip
Law = _m.Law
SliderNumbers = _m.SliderNumbers
steady_names = _m.steady_names
evolution_names = _m.evolution_names
make_steady = _m.make_steady
make_evolution = _m.make_evolution
paper_law = _m.paper_law
paper_c = _m.paper_c
relaxation_time = _m.relaxation_time
inertial_number = _m.inertial_number
slider_numbers = _m.slider_numbers
make_state_evolution = _m.make_state_evolution
rate_state_forms = _m.rate_state_forms
slip_rate = _m.slip_rate

STEADY_LAWS = (Constant, Power, Midi)
EVOLUTION_LAWS = (LengthFree, SlipControlled, Mixed)

__all__ = ["Constant", "Power", "Midi", "LengthFree", "SlipControlled", "Mixed", "RateStateParams", "Aging", "Slip",
           "Law", "SliderNumbers", "steady_names", "evolution_names", "make_steady", "make_evolution", "paper_law",
           "paper_c", "relaxation_time", "inertial_number", "slider_numbers", "make_state_evolution", "rate_state_forms",
           "slip_rate", "STEADY_LAWS", "EVOLUTION_LAWS"]
