"""The colours of the step-through and the animation (Okabe-Ito, told apart in greyscale too).

One definition, used by :mod:`safenav.teaching.stepview` and
:mod:`safenav.teaching.animation`.

Examples
--------
>>> OPEN_COLOR, CLOSED_COLOR
('#F0E442', '#56B4E9')
"""

__all__ = ["BACKWARD_COLOR", "CLOSED_COLOR", "CURRENT_COLOR", "OPEN_COLOR"]

#: The open list (Okabe-Ito yellow).
OPEN_COLOR = "#F0E442"
#: The closed set, expanded cells (Okabe-Ito sky blue).
CLOSED_COLOR = "#56B4E9"
#: The current pick S_k (Okabe-Ito orange).
CURRENT_COLOR = "#E69F00"
#: Cells closed by bidirectional A*'s backward search (Okabe-Ito reddish purple).
BACKWARD_COLOR = "#CC79A7"
