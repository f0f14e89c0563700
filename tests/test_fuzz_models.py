"""Property: on mutated shipped models, the loader and the linear analyses raise only the
package's own errors (ModelError, AnalysisError), never a traceback of numpy, SciPy or
Python. Mutations replace one value of a model file (numbers from 1e-300 to 1e300, inf,
nan, huge integers, text, booleans, tables), delete one key, or corrupt the file's bytes.

Derandomised (the same examples on every run, so the default suite stays deterministic)
and without a deadline (a slow machine must not fail it); a few seconds in all.
"""

import copy
import math
import tomllib
import warnings
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import rotormbs
from rotormbs.errors import AnalysisError, ModelError
from rotormbs.model import model_from_dict

MODELS = Path(__file__).resolve().parents[1] / "models"
#: Small models whose analyses take milliseconds; the pump is fuzzed through its loader.
ANALYSED = ("friswell_5_9_1.toml", "jeffcott.toml", "amb_rotor.toml", "friswell_runup.toml")
LOADED = ANALYSED + ("mstmp.toml",)

PROPERTY = settings(max_examples=40, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow])


def _leaves(document, path=()):
    """Every (path, value) of a parsed TOML document."""
    if isinstance(document, dict):
        for key, value in document.items():
            yield from _leaves(value, path + (key,))
    elif isinstance(document, list) and document and isinstance(document[0], dict):
        for index, value in enumerate(document):
            yield from _leaves(value, path + (index,))
    else:
        yield path, document


DOCUMENTS = {name: tomllib.loads((MODELS / name).read_text()) for name in LOADED}
LEAVES = {name: [path for path, _ in _leaves(doc)] for name, doc in DOCUMENTS.items()}

DELETE = object()
values = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -1.0, 1e-300, 1e300, 1e-30, 1e30, -0.0, 10**30, -(10**30)]),
    st.integers(min_value=-(10**6), max_value=10**6),
    st.text(max_size=5),
    st.booleans(),
    st.just({}),
    st.just([]),
    st.just(DELETE),
)


@st.composite
def mutated(draw, names):
    name = draw(st.sampled_from(names))
    document = copy.deepcopy(DOCUMENTS[name])
    path = draw(st.sampled_from(LEAVES[name]))
    value = draw(values)
    parent = document
    for key in path[:-1]:
        parent = parent[key]
    if value is DELETE:
        del parent[path[-1]]
    else:
        parent[path[-1]] = value
    return name, document


def _analyse(model) -> None:
    """The linear analyses, each small: modes, a 3-speed Campbell diagram, an FRF and the
    unbalance response at the middle of the shaft."""
    middle = model.length / 2
    rotormbs.modal(model, 100.0, n_modes=4)
    rotormbs.campbell(model, np.linspace(0.0, 500.0, 3), n_modes=3)
    rotormbs.frf(model, 50.0, input=(middle, "x"), output=(middle, "y"),
                 frequencies_hz=np.linspace(1.0, 200.0, 5))
    if model.unbalances:
        rotormbs.unbalance_response(model, np.linspace(10.0, 500.0, 4), middle)


@PROPERTY
@given(mutated(ANALYSED))
def test_mutated_models_raise_only_the_package_errors(case):
    name, document = case
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        try:
            _analyse(model_from_dict(document, name))
        except (ModelError, AnalysisError) as err:
            assert "\n" not in str(err)


@settings(max_examples=40, deadline=None, derandomize=True, database=None)
@given(mutated(("mstmp.toml",)))
def test_mutated_pump_loads_or_raises_a_model_error(case):
    name, document = case
    try:
        model_from_dict(document, name)
    except ModelError as err:
        assert "\n" not in str(err) and str(err).startswith(name)


@settings(max_examples=60, deadline=None, derandomize=True, database=None)
@given(name=st.sampled_from(LOADED), data=st.data())
def test_corrupted_model_files_raise_a_model_error(tmp_path_factory, name, data):
    raw = bytearray((MODELS / name).read_bytes())
    for _ in range(data.draw(st.integers(1, 4))):
        raw[data.draw(st.integers(0, len(raw) - 1))] = data.draw(st.integers(0, 255))
    path = tmp_path_factory.mktemp("fuzz") / name
    path.write_bytes(bytes(raw))
    try:
        rotormbs.load_model(path)
    except ModelError as err:
        assert "\n" not in str(err) and str(err).startswith(str(path))


def test_the_mutations_reach_every_value():
    """Every shipped model contributes its values, and finite numbers dominate."""
    assert all(len(LEAVES[name]) > 10 for name in LOADED)
    numbers = [v for _, v in _leaves(DOCUMENTS["amb_rotor.toml"])
               if isinstance(v, float) and math.isfinite(v)]
    assert len(numbers) > 20


@pytest.mark.parametrize("name", ANALYSED)
def test_unmutated_models_analyse(name):
    _analyse(rotormbs.load_model(MODELS / name))
