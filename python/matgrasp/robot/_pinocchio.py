"""Pinocchio, imported on first use with a clear message when it is missing (the robot extra).
Its own module so that model.py and ik.py can both use it without importing each other."""


def pinocchio():
    try:
        import pinocchio as pin
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("matgrasp.robot needs Pinocchio: pip install pin (or matgrasp[robot])") from e
    return pin
