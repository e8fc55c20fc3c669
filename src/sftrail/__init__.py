"""sftrail: a high-speed train through a submerged floating tunnel in random waves.

The vertical train-track-tunnel model of Song, Dai and Lau (Ocean Engineering, 2024), as a
solver package and a command line (``sftrail``). What a notebook needs is here (docs/api.md)::

    import sftrail
    model = sftrail.build_model(settings=["run.speed=320", "tunnel.mooring_spacing=150"])
    run = sftrail.simulate(model)          # an xarray.Dataset, as the run file holds it

The names load their modules when first used, so ``import sftrail`` stays light.
"""

from __future__ import annotations

from importlib import import_module

from .version import __version__

# public name -> (module, attribute): loaded on first use (PEP 562)
_EXPORTS = {
    "Model": ("sftrail.params", "Model"),
    "load_config": ("sftrail.config", "load_config"),
    "ConfigError": ("sftrail.errors", "ConfigError"),
    "SimulationError": ("sftrail.errors", "SimulationError"),
    "excitation": ("sftrail.model.excitation", "excitation"),
    "run": ("sftrail.solvers", "run"),
    "open_results": ("sftrail.study.results", "open_results"),
}
_EXPORTS.update({name: ("sftrail.api", name) for name in
                 ("build_model", "simulate", "sea", "modes", "spectral", "passage_maxima", "design_chart")})

__all__ = ["__version__", *sorted(_EXPORTS)]


def __getattr__(name: str) -> object:
    try:
        module, attribute = _EXPORTS[name]
    except KeyError:
        raise AttributeError(f"module 'sftrail' has no attribute {name!r}") from None
    value = getattr(import_module(module), attribute)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
