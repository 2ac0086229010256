"""Is the bound attained?  The checks of ``estimators.csv``: :mod:`standoff.checks.estimators`,
under the name earlier versions had."""
from .checks.estimators import *  # noqa: F401,F403
from .checks.estimators import __all__, _ratio_text, policy_text, verdict  # noqa: F401
