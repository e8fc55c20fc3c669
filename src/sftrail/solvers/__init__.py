"""What marches or solves the model: the paper's discretisation (reference), the fast solver
(fast), the tube's response in the frequency domain (frequency_response) and the records both
time-domain solvers return (records)."""


def run(model, exc, log=None):
    """The model run by its configured solver (``numerics.solver``): the fast one or the paper's
    reference, on the seeded inputs ``exc`` (model.excitation); a records.Solution."""
    from . import fast, reference   # here, not above: the records and the tube's solvers load without numba

    return (fast if model.numerics.solver == "fast" else reference).run(model, exc, log)
