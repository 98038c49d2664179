# SPDX-License-Identifier: MIT
"""Reading a params.json of the DEM analysis (`gouge fit`), as `gouge slider --params FILE` reads it.

Two schemas:

- with a "relaxation" object: {"model": "time-controlled" | "slip-controlled" | "mixed", "c", "c_err", "k",
  "k_err", "why"} and the steady law "mu0", "s", "phi" (with their "_err") at the top level; c is the number of
  tau = c (H/d) sqrt(m/(P d)) (eq. 6), k that of D_c = k H;
- legacy: no "relaxation" object; the top-level "c" is the time-controlled (length-free) law.

read(file) returns the record `gouge slider` writes as summary.json's "law_source"; a missing or malformed key
raises gouge.InvalidParameter with field (the key), value and allowed. The rules are gouge::io's
(gouge/io/params.hpp), the reader of `gouge slider --params`: this module only converts.
"""
import json

from ._gouge import InvalidParameter, parse_params as _parse_params

__all__ = ["read", "parse", "MODELS", "EVOLUTION_OF_MODEL"]

MODELS = ("time-controlled", "slip-controlled", "mixed")
EVOLUTION_OF_MODEL = {"time-controlled": "length-free", "slip-controlled": "slip-controlled", "mixed": "mixed"}
_ERRORS = ("c_err", "k_err", "mu0_err", "s_err", "phi_err")


def _shown(value):
    """A value as the errors show it (gouge.slider.from_params names a missing model so)."""
    return "missing" if value is None else json.dumps(value)


def _law(text, file, require_model):
    """The record gouge::io reads from a params.json's text (the rules are the C++ reader's, written once)."""
    try:
        out = json.loads(_parse_params(text, str(file), require_model))
    except InvalidParameter as e:
        message = f"params '{file}': {e.field} = {e.value} is not allowed: allowed {e.allowed}"
        error = InvalidParameter(message)
        error.field, error.value, error.allowed, error.scope = e.field, e.value, e.allowed, "params"
        raise error from None
    for key in _ERRORS:
        if out.get(key) is not None:
            out[key] = float(out[key])
    out["evolution"] = EVOLUTION_OF_MODEL.get(out["model"])
    return out


def parse(p, file="<params>", require_model=True):
    """The law of a parsed params.json (a dict); see read()."""
    return _law(json.dumps(p), file, require_model)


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
    return _law(text, file, require_model)
