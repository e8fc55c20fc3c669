"""What is computed from runs or from the model: ride comfort and running safety indices,
extreme values and statistics over seeds, the predicted maxima of a passage, design charts,
the wheel-rail receptances, global sensitivity, and the paper's statements."""
