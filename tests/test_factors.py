"""The factor registry (sftrail.factors, sftrail.keys): every model key described, path labels
that read back to their values, clear errors for levels that cannot be factors."""

import json
import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from sftrail import factors, keys
from sftrail.config import ConfigError, default_config, number, set_value

FREE_MAPS = ("sea.states", "irregularity.spectra")


def leaves(cfg, prefix=""):
    for key, value in cfg.items():
        name = prefix + key
        if isinstance(value, dict):
            yield from leaves(value, name + ".")
        else:
            yield name


def test_every_model_key_is_described_and_every_description_is_a_key():
    cfg = default_config()
    names = list(leaves(cfg))
    for name in names:
        units, long_name, symbol = keys.describe(name)
        assert units and long_name and symbol, name
    for pattern in keys.KEYS:
        if "*" in pattern:
            assert any(keys.describe(n) == keys.KEYS[pattern] for n in names if n.startswith(pattern.split("*")[0])), pattern
        else:
            assert pattern in names, f"{pattern} is described but is not a key of the configuration"


def test_the_paper_factors_keep_their_path_labels_and_attributes():
    assert factors.path_label("speed", 200.0) == "200"
    assert factors.path_label("mooring_spacing", None) == "none"
    assert factors.path_label("mooring_spacing", "none") == "none"
    assert factors.path_label("mooring_spacing", math.inf) == "none"
    assert factors.path_label("heading", 22.5) == "22.5"
    assert factors.path_label("sea", "rough") == "rough"
    assert factors.factor("speed").attribute == "factor_speed_kmh"
    assert factors.factor("depth").units == "m"


@given(st.floats(min_value=-1e12, max_value=1e12, allow_nan=False, allow_infinity=False))
def test_an_extra_level_reads_back_to_its_value_through_the_command_line(value):
    """The label in the path is what the run receives with --set: it must give the level back."""
    label = factors.path_label("tunnel.damping_ratio", value)
    assert factors.LEVEL_TEXT.match(label)
    cfg = default_config()
    set_value(cfg, f"tunnel.damping_ratio={label}")
    assert number(cfg, "tunnel.damping_ratio") == pytest.approx(value, rel=1e-11, abs=1e-300)


def test_variants_are_sorted_and_parse_back():
    text = factors.variant({"tunnel.damping_ratio": 0.05, "hydrodynamics.drag_coefficient": 1.2})
    assert text == "/hydrodynamics.drag_coefficient=1.2/tunnel.damping_ratio=0.05"
    assert factors.parse_variant(text) == [("hydrodynamics.drag_coefficient", "1.2"), ("tunnel.damping_ratio", "0.05")]
    assert factors.variant({}) == "" and factors.parse_variant("") == []
    assert factors.variant({"irregularity.spectrum": "german-high"}) == "/irregularity.spectrum=german-high"


@pytest.mark.parametrize("key,value,says", [
    ("hydrodynamics.colour", 1.0, "not a model configuration key"),
    ("hydrodynamics", 1.0, "not a dotted model key"),
    ("sea.states", 1.0, "section or a list"),
    ("run.extra_points", 1.0, "section or a list"),
    ("sea.heading", 30.0, "paper factor 'heading'"),
    ("tunnel.depth", 40.0, "paper factor 'depth'"),
    ("hydrodynamics.drag_coefficient", "high", "must be a number"),
    ("hydrodynamics.drag_coefficient", True, "must be a number"),
    ("run.train", 1.0, "true or false"),
    ("irregularity.spectrum", 3.0, "must be a name"),
    ("irregularity.spectrum", "with space", "readable in a path"),
])
def test_levels_that_cannot_be_factors_are_named(key, value, says):
    with pytest.raises(ConfigError) as err:
        factors.check_level(default_config(), key, value, "study.sets.s")
    assert says in str(err.value) and key in str(err.value)


def test_levels_of_the_right_kind_pass():
    cfg = default_config()
    for key, value in (("hydrodynamics.drag_coefficient", 1.2), ("tunnel.youngs_modulus", 3.5e10),
                       ("irregularity.spectrum", "german-high"), ("run.train", False),
                       ("sea.states.rough.peak_period", 8.0), ("vehicle.suspension_per", "wheelset")):
        factors.check_level(cfg, key, value, "study.sets.s")


def test_levels_are_read_from_the_run_files_own_attributes():
    cfg = default_config()
    set_value(cfg, "hydrodynamics.drag_coefficient=1.2")
    attrs = {"factor_speed_kmh": 240.0, "config_json": json.dumps(cfg)}
    assert factors.level_value("speed", attrs) == 240.0
    assert factors.level_value("hydrodynamics.drag_coefficient", attrs) == 1.2
    assert factors.level_value("irregularity.spectrum", attrs) == "german-low"
    assert factors.level_value("tunnel.youngs_modulus", attrs) == 3.0e10   # '3.0e10' in YAML 1.1 is text


def test_labels_name_any_factor():
    assert factors.axis_label("speed") == "Train speed (km/h)"
    assert factors.axis_label("hydrodynamics.drag_coefficient") == "Drag coefficient"
    assert factors.axis_label("tunnel.damping_ratio") == "Tube damping ratio"
    assert factors.axis_label("track.pad_stiffness") == "Rail pad stiffness (N/m)"
    assert factors.legend("mooring_spacing", math.inf) == "no SFT (land)"
    assert factors.legend("hydrodynamics.drag_coefficient", 1.2) == "$C_d$ = 1.2"
    assert factors.legend("irregularity.wavelength_max", 305.0) == "$\\lambda_{max}$ = 305 m"
    assert factors.legend("irregularity.spectrum", "german-high") == "irregularity = german-high"
    with pytest.raises(ConfigError):
        factors.factor("colour")


def test_one_number_parser_reads_what_python_writes_and_nothing_else():
    """config.as_number: every float written by repr (and every int) reads back exactly; flags,
    None, lists and words are not numbers."""
    import math

    from hypothesis import given, strategies as st

    from sftrail.config import as_number

    @given(st.floats(allow_nan=False) | st.integers(-10**12, 10**12))
    def reads_back(value):
        assert as_number(value) == float(value)
        assert as_number(repr(value)) == float(value)

    reads_back()
    assert math.isnan(as_number("nan"))
    for not_a_number in (True, False, None, [1.0], "high", "", "1,2"):
        assert as_number(not_a_number) is None
