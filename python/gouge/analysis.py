# SPDX-License-Identifier: MIT
"""The fits of gouge::analysis on numpy arrays, so that exported DEM curves can be refitted.

Relaxations: fit_relaxation, fit_two_relaxations, fit_modes (one or two modes with window checks and flags,
ModeFitOptions), half_relaxation_slip (HalfRelaxationOptions). Laws: fit_power_law, fit_proportional,
fit_offset_power (eq. 14), fit_midi; batch_mean. Errors across layers: cluster_jackknife(n, estimator).
Scaling across cases: ScalingPoint (or scaling_points from arrays), fit_joint_power_law, fit_time_controlled,
fit_slip_controlled, fit_mixed, compare_hypotheses, time_controlled_slip, cluster_ids, scaling_jackknife.
Every result is an object with the C++ struct's fields; as_dict(result) turns one into plain Python data.
"""
import numpy as _np

from ._gouge import analysis as _m

FitQuality = _m.FitQuality
RelaxationFit = _m.RelaxationFit
TwoRelaxationFit = _m.TwoRelaxationFit
PowerLawFit = _m.PowerLawFit
ProportionalFit = _m.ProportionalFit
OffsetPowerFit = _m.OffsetPowerFit
MidiFit = _m.MidiFit
MeanEstimate = _m.MeanEstimate
Flags = _m.Flags
Mode = _m.Mode
WindowRefit = _m.WindowRefit
ModeFitOptions = _m.ModeFitOptions
ModeFit = _m.ModeFit
HalfRelaxationOptions = _m.HalfRelaxationOptions
HalfRelaxation = _m.HalfRelaxation
ClusterSubset = _m.ClusterSubset
JackknifeResult = _m.JackknifeResult
ScalingPoint = _m.ScalingPoint
Estimate = _m.Estimate
JointPowerLawFit = _m.JointPowerLawFit
HypothesisFit = _m.HypothesisFit
HypothesisComparison = _m.HypothesisComparison
fit_relaxation = _m.fit_relaxation
fit_two_relaxations = _m.fit_two_relaxations
fit_power_law = _m.fit_power_law
fit_proportional = _m.fit_proportional
fit_offset_power = _m.fit_offset_power
fit_midi = _m.fit_midi
batch_mean = _m.batch_mean
flag_names = _m.flag_names
fit_modes = _m.fit_modes
half_relaxation_slip = _m.half_relaxation_slip
cluster_jackknife = _m.cluster_jackknife
fit_joint_power_law = _m.fit_joint_power_law
time_controlled_slip = _m.time_controlled_slip
fit_time_controlled = _m.fit_time_controlled
fit_slip_controlled = _m.fit_slip_controlled
fit_mixed = _m.fit_mixed
compare_hypotheses = _m.compare_hypotheses
cluster_ids = _m.cluster_ids
scaling_jackknife = _m.scaling_jackknife

_RESULTS = (FitQuality, RelaxationFit, TwoRelaxationFit, PowerLawFit, ProportionalFit, OffsetPowerFit, MidiFit,
            MeanEstimate, Flags, Mode, WindowRefit, ModeFit, HalfRelaxation, ClusterSubset, JackknifeResult,
            ScalingPoint, Estimate, JointPowerLawFit, HypothesisFit, HypothesisComparison, ModeFitOptions,
            HalfRelaxationOptions)


def _fields(obj):
    return [k for k, v in vars(type(obj)).items() if isinstance(v, property) and not k.startswith("_")]


def as_dict(result):
    """A result (or a list of them) as plain dicts, lists and numbers (numpy arrays become lists)."""
    if isinstance(result, _RESULTS):
        return {k: as_dict(getattr(result, k)) for k in _fields(result)}
    if isinstance(result, (list, tuple)):
        return [as_dict(r) for r in result]
    if isinstance(result, _np.ndarray):
        return result.tolist()
    return result


def _repr(self):
    inner = ", ".join(f"{k}={getattr(self, k)!r}" for k in _fields(self) if not isinstance(getattr(self, k), _np.ndarray))
    return f"{type(self).__name__}({inner})"


for _cls in _RESULTS:
    _cls.__repr__ = _repr


def scaling_points(V2, P, H, D, D_err, clusters=None):
    """ScalingPoints from arrays of equal length (DEM units); clusters: None, one id per point, or a list of id
    lists per point."""
    V2, P, H, D, D_err = (_np.broadcast_to(_np.asarray(a, dtype=float), _np.shape(D)) for a in (V2, P, H, D, D_err))
    points = []
    for k in range(len(D)):
        ids = [] if clusters is None else clusters[k]
        ids = [int(ids)] if _np.ndim(ids) == 0 else [int(i) for i in ids]
        points.append(ScalingPoint(float(V2[k]), float(P[k]), float(H[k]), float(D[k]), float(D_err[k]), ids))
    return points


__all__ = [name for name in dir() if not name.startswith("_") and name != "as_dict"] + ["as_dict"]
