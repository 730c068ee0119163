"""The one error an animation's bad input raises. May import: nothing."""


class AnimationInputError(ValueError):
    """The recording or the robot description cannot make an animation: the message names what
    is missing or does not match. Nothing has been written."""
