"""glpose: multi-camera upper-body pose estimation with particle swarm optimisation.

Implements Ivekovic & Trucco, *Human Body Pose Estimation with PSO* (IEEE CEC 2006): a
layered subdivision body model (skeleton of 12 joints, 20 DOF; Catmull-Clark skin), binary
silhouettes from calibrated cameras, and silhouette-overlap fitness (eq. 9).
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("glpose")
except PackageNotFoundError:  # running from a source checkout that was never installed
    __version__ = "0.0.0+source"

__all__ = ["__version__"]
