# SPDX-License-Identifier: MIT
"""Reading a params.json of the DEM analysis (`gouge fit`), as `gouge slider --params FILE` reads it.

Two schemas:

- with a "relaxation" object: {"model": "time-controlled" | "slip-controlled" | "mixed", "c", "c_err", "k",
  "k_err", "why"} and the steady law "mu0", "s", "phi" (with their "_err") at the top level; c is the number of
  tau = c (H/d) sqrt(m/(P d)) (eq. 6), k that of D_c = k H;
- legacy: no "relaxation" object; the top-level "c" is the time-controlled (length-free) law.

read(file) returns the record `gouge slider` writes as summary.json's "law_source"; a missing or malformed key
raises gouge.InvalidParameter with field (the key), value and allowed.
"""
import json
import math

from ._gouge import InvalidParameter

__all__ = ["read", "parse", "MODELS", "EVOLUTION_OF_MODEL"]

MODELS = ("time-controlled", "slip-controlled", "mixed")
EVOLUTION_OF_MODEL = {"time-controlled": "length-free", "slip-controlled": "slip-controlled", "mixed": "mixed"}
_STEADY_MEANING = "mu_ss = mu0 + s I^phi, eq. 14"


def _raise(field, value, allowed, file):
    message = f"params '{file}': {field} = {value} is not allowed: allowed {allowed}"
    error = InvalidParameter(message)
    error.field, error.value, error.allowed, error.scope = field, value, allowed, "params"
    raise error


def _shown(value):
    return "missing" if value is None else json.dumps(value)


def _number(node, prefix, key, positive, meaning, file):
    value = node.get(key)
    if value is None or isinstance(value, bool) or not isinstance(value, (int, float)):
        _raise(prefix + key, _shown(value), f"a number ({meaning})", file)
    if positive and not value > 0:
        _raise(prefix + key, _shown(value), f"> 0 ({meaning})", file)
    return float(value)


def _error(node, prefix, key, file):
    value = node.get(key)
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not value >= 0:
        _raise(prefix + key, _shown(value), "a number >= 0 or null (a standard error)", file)
    return float(value)


def parse(p, file="<params>", require_model=True):
    """The law of a parsed params.json (a dict); see read()."""
    if not isinstance(p, dict):
        _raise("params", _shown(p), "a JSON object (a params.json of the DEM analysis)", file)
    out = {"params_file": str(file)}
    if "relaxation" in p:
        rel = p["relaxation"]
        allowed_models = ", ".join(f'"{m}"' for m in MODELS)
        if not isinstance(rel, dict):
            _raise("relaxation", _shown(rel), '{"model": ..., "c" or "k", "why": ...}', file)
        model = rel.get("model")
        if model is None and not require_model:
            pass
        elif model is None or not isinstance(model, str) or model not in MODELS:
            _raise("relaxation.model", _shown(model), allowed_models, file)
        why = rel.get("why")
        if why is not None and not isinstance(why, str):
            _raise("relaxation.why", _shown(why), "a text (why this model)", file)
        out["schema"] = "relaxation"
        if model in ("time-controlled", "mixed"):
            out["c"] = _number(rel, "relaxation.", "c", True, "tau = c (H/d) sqrt(m/(P d)), eq. 6", file)
            out["c_err"] = _error(rel, "relaxation.", "c_err", file)
        if model in ("slip-controlled", "mixed"):
            out["k"] = _number(rel, "relaxation.", "k", True, "D_c = k H", file)
            out["k_err"] = _error(rel, "relaxation.", "k_err", file)
        why = why if why is not None else "(the file gives no reason)"
    else:
        model = "time-controlled"
        why = ("the file has no \"relaxation\" object (the legacy schema): its top-level c is the time-controlled, "
               "length-free law")
        out["schema"] = "legacy"
        out["c"] = _number(p, "", "c", True, "tau = c (H/d) sqrt(m/(P d)), eq. 6", file)
        out["c_err"] = _error(p, "", "c_err", file)
    steady = {key: _number(p, "", key, False, _STEADY_MEANING, file) for key in ("mu0", "s", "phi")}
    for key in ("mu0_err", "s_err", "phi_err"):
        out[key] = _error(p, "", key, file)
    fit = p.get("power_fit")
    if isinstance(fit, dict) and fit.get("well_determined", True) is False:
        _raise("power_fit.well_determined", "false",
               f"true: the mu_ss(I) power-law fit (mu0 = {steady['mu0']:g}, s = {steady['s']:g}, "
               f"phi = {steady['phi']:g}) is not well determined; give the steady law yourself", file)
    out["model"] = model
    out["why"] = why
    out.update(steady)
    out["evolution"] = EVOLUTION_OF_MODEL.get(model)
    return out


def read(file, require_model=True):
    """The friction law a params.json names, as a dict.

    Keys: params_file, schema ("relaxation" or "legacy"), model (time-controlled, slip-controlled or mixed),
    evolution (the gouge.friction evolution law's name), why, c and c_err (time-controlled and mixed), k and k_err
    (slip-controlled and mixed), mu0, s, phi and their _err. Errors are None where the file gives none.
    require_model=False accepts a "relaxation" object whose model is null (an analysis without a verdict on the
    relaxation, as `gouge fit` writes for a campaign with too few usable cases): model and evolution are then
    None and only the steady law is read; from_params() refuses such a record.
    Raises OSError when the file cannot be read and gouge.InvalidParameter for a malformed file.
    """
    with open(file, encoding="utf-8") as f:
        text = f.read()
    try:
        p = json.loads(text)
    except json.JSONDecodeError as e:
        _raise("params", f"'{file}'", f"a JSON file ({e})", file)
    return parse(p, file, require_model)
