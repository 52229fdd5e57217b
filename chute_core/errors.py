"""The one error type of bad input: the message names the scene, the field and what is allowed."""


class SceneError(ValueError):
    """An invalid scene or input file; the message names the scene (or file), the field and the
    allowed range."""
