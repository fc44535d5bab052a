"""The study-001 chute's geometry, read from the LAMMPS include files that define it.

``decks/include/chute_profile.in`` (incline, transition, run-out, width) and
``decks/include/chute_dam.in`` (the dam block) are the single source: this
module reads their ``variable NAME equal NUMBER`` lines, so the STL meshes of
the LIGGGHTS decks (``workflows/geometry/chute_mesh.py``) and the demo's plots cannot
drift from the LAMMPS walls. The bed curve is study 001, section 3.2: an
incline of ``incline`` m at ``angle``, a cylinder of radius
``transition / angle`` tangent to both planes, a horizontal run-out.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

PROJECT_ROOT = Path(__file__).resolve().parents[2]
BED_INCLUDE = PROJECT_ROOT / "decks/include/chute_profile.in"
DAM_INCLUDE = PROJECT_ROOT / "decks/include/chute_dam.in"

_NUMBER_VARIABLE = re.compile(r"^\s*variable\s+(\w+)\s+equal\s+([-+0-9.eE]+)\s*(#.*)?$")


def include_numbers(path: Path, names: tuple[str, ...]) -> dict[str, float]:
    """The numeric ``equal`` variables ``names`` of a LAMMPS include file; a missing one is an error."""
    found = {}
    for line in path.read_text().splitlines():
        m = _NUMBER_VARIABLE.match(line)
        if m:
            found[m.group(1)] = float(m.group(2))
    missing = [n for n in names if n not in found]
    if missing:
        raise ValueError(f"{path}: no numeric 'variable NAME equal VALUE' line for {', '.join(missing)}")
    return {n: found[n] for n in names}


@dataclass(frozen=True)
class ChuteGeometry:
    """Bed and dam of decks/include/chute_bed.in and chute_dam.in at one inclination."""

    angle_deg: float
    incline: float        # L1, arc length of the incline [m]
    transition: float     # LA, arc length of the cylindrical transition [m]
    runout: float         # L3, length of the horizontal run-out [m]
    half_width: float     # side walls at y = +-half_width [m]
    dam_width: float
    dam_height: float
    dam_depth: float      # reach of the dam below the bed [m]

    @classmethod
    def from_decks(cls, angle_deg: float) -> "ChuteGeometry":
        if not 0 < angle_deg < 90:
            raise ValueError(f"angle must be between 0 and 90 degrees, got {angle_deg}")
        bed = include_numbers(BED_INCLUDE, ("chute_L1", "chute_LA", "chute_L3", "chute_halfw"))
        dam = include_numbers(DAM_INCLUDE, ("block_wid", "block_h", "block_depth"))
        return cls(angle_deg, bed["chute_L1"], bed["chute_LA"], bed["chute_L3"], bed["chute_halfw"],
                   dam["block_wid"], dam["block_h"], dam["block_depth"])

    @property
    def theta(self) -> float:
        return math.radians(self.angle_deg)

    @property
    def radius(self) -> float:
        """Radius of the transition's cylinder."""
        return self.transition / self.theta

    @property
    def z_top(self) -> float:
        return self.radius * (1 - math.cos(self.theta)) + self.incline * math.sin(self.theta)

    @property
    def x_end_of_incline(self) -> float:
        return self.incline * math.cos(self.theta)

    @property
    def x_start_of_runout(self) -> float:
        return self.x_end_of_incline + self.radius * math.sin(self.theta)

    @property
    def x_end(self) -> float:
        return self.x_start_of_runout + self.runout

    @property
    def s_end(self) -> float:
        return self.incline + self.transition + self.runout

    def bed_point(self, s):
        """(x, z, phi) of the bed at arc length s from the top corner (chute_bed.in's bed_x, bed_z, bed_phi)."""
        s = np.asarray(s, dtype=float)
        th, r = self.theta, self.radius
        phi = np.where(s <= self.incline, th,
                       np.where(s > self.incline + self.transition, 0.0, th - (s - self.incline) / r))
        x = np.where(s <= self.incline, s * math.cos(th),
                     np.where(s > self.incline + self.transition,
                              self.x_start_of_runout + s - self.incline - self.transition,
                              self.x_start_of_runout - r * np.sin(phi)))
        z = np.where(s <= self.incline, self.z_top - s * math.sin(th),
                     np.where(s > self.incline + self.transition, 0.0, r * (1 - np.cos(phi))))
        return x, z, phi

    def bed_distance(self, x, z):
        """Signed distance of points (x, z) of the plane y = const from the bed, positive above it."""
        x, z = np.asarray(x, dtype=float), np.asarray(z, dtype=float)
        th = self.theta
        # the three pieces of chute_bed.in: incline up to the plane normal to it through
        # the upper tangent point, the arc, the run-out beyond the lower tangent point
        along = x * math.cos(th) - (z - self.z_top) * math.sin(th)
        above_incline = x * math.sin(th) + (z - self.z_top) * math.cos(th)
        centre_x, centre_z = self.x_start_of_runout, self.radius
        to_axis = np.hypot(x - centre_x, z - centre_z)
        return np.where(along <= self.incline, above_incline,
                        np.where(x >= centre_x, z, self.radius - to_axis))

    def dam_corners(self, thickness: float) -> np.ndarray:
        """The 8 corners of the dam block (decks/include/bed_block.in): upstream face at s = L1,
        standing normal to the bed, ``dam_depth`` below it; index bits (along, across, up)."""
        x0, z0, phi = (float(v) for v in self.bed_point(self.incline))
        down_slope = np.array([math.cos(phi), 0.0, -math.sin(phi)])
        normal = np.array([math.sin(phi), 0.0, math.cos(phi)])
        origin = np.array([x0, 0.0, z0])
        corners = []
        for along in (0.0, thickness):
            for across in (-self.dam_width / 2, self.dam_width / 2):
                for up in (-self.dam_depth, self.dam_height):
                    corners.append(origin + along * down_slope + np.array([0.0, across, 0.0]) + up * normal)
        return np.array(corners)
