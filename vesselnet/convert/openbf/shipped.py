"""The networks of the repository's ``networks/`` folder made by the converter.

:data:`SHIPPED_NETWORKS` lists each network with its openBF model in
``reference-data/`` and the options of its conversion;
:func:`regenerate_shipped` rewrites them (``python -m
vesselnet.convert.openbf --regenerate``).  :func:`read_positions` reads the
node drawing positions some of them carry.
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from .reader import converged_cycles
from .writer import convert_file

__all__ = ["ShippedNetwork", "SHIPPED_NETWORKS", "regenerate_shipped", "read_positions"]


@dataclass(frozen=True)
class ShippedNetwork:
    """A network file of the repository made by this converter.

    ``out`` is relative to the repository's ``networks/`` folder, ``model``
    and ``conv`` to the ``reference-data/`` folder; ``options`` go to
    :func:`convert_file`.
    """

    out: str
    model: str
    options: Mapping = field(default_factory=dict)
    #: openBF's ``.conv`` file of the run that produced the reference results,
    #: relative to ``reference-data/``: the network then runs as many cycles
    #: as openBF did (:func:`converged_cycles`) instead of the model's cap.
    conv: str | None = None
    #: A table of node drawing positions (:func:`read_positions`), relative to the
    #: repository's ``networks/`` folder: written as the nodes' ``position``.
    positions: str | None = None


def _strip_segment_suffix(label: str) -> str:
    """An openBF label without its segment suffix.

    >>> _strip_segment_suffix("Basilar Artery I seg_0")
    'Basilar Artery I'
    """
    return re.sub(r" seg_\d+$", "", label)


_BOILEAU = ("Boileau E et al., A benchmark study of numerical schemes for one-dimensional "
            "arterial blood flow modelling, Int J Numer Meth Biomed Eng 2015;31:e02732")

#: The networks under ``networks/`` produced by :func:`regenerate_shipped`.
SHIPPED_NETWORKS = (
    ShippedNetwork("openbf/single-artery.yaml",
                   "openbf-results-single-artery/single-artery.yml", {
                       "description": "openBF's regression case test/single-artery (openBF "
                       "1.5, Apache-2.0): one vessel (upper thoracic aorta geometry) with a "
                       "periodic inflow and a three-element windkessel. openBF's converged "
                       "last cycle is in reference-data/openbf-results-single-artery "
                       "(code-to-code reference; compare at mid-vessel).",
                   }, conv="openbf-results-single-artery/single-artery.conv"),
    ShippedNetwork("openbf/bifurcation.yaml",
                   "openbf-results-bifurcation/bifurcation.yml", {
                       "description": "openBF's regression case test/bifurcation (openBF 1.5, "
                       "Apache-2.0): an aorta splitting into two identical iliacs, each with a "
                       "three-element windkessel; static-pressure junction. openBF's last cycle "
                       "is in reference-data/openbf-results-bifurcation.",
                   }, conv="openbf-results-bifurcation/bifurcation.conv"),
    ShippedNetwork("openbf/conjunction.yaml",
                   "openbf-results-conjunction/conjunction.yml", {
                       "description": "openBF's regression case test/conjunction (openBF 1.5, "
                       "Apache-2.0): two vessels in series with a jump of radius and stiffness, "
                       "joined with total-pressure continuity as openBF does, non-reflecting "
                       "outlet (Rt = 0). openBF's last cycle is in "
                       "reference-data/openbf-results-conjunction.",
                   }, conv="openbf-results-conjunction/conjunction.conv"),
    ShippedNetwork("openbf/aspirator.yaml",
                   "openbf-results-aspirator/aspirator.yml", {
                       "description": "openBF's regression case test/aspirator (openBF 1.5, "
                       "Apache-2.0): two inlets merging into one vessel (2:1 anastomosis, static "
                       "pressure); in1 carries the iliac-bifurcation inflow, in2 draws a "
                       "constant 1 ml/s out (its table has period 1.0 s, in1's 1.1 s); "
                       "non-reflecting outlet. openBF's last cycle is in "
                       "reference-data/openbf-results-aspirator.",
                   }, conv="openbf-results-aspirator/aspirator.conv"),
    ShippedNetwork("openbf/adan56.yaml", "openbf-results-adan56/adan56.yml", {
        "description": "ADAN56 (Blanco et al. 2015, as in Boileau et al. 2015), the openBF 1.x / "
        "jaxFlowSim non-tapered variant (radius = Boileau's Rp, Pext = 0, profile 9): 77 "
        "segments, 30 bifurcations, 16 conjunctions (total pressure) and 31 windkessels. "
        "openBF's converged 16th cycle is in reference-data/openbf-results-adan56 "
        "(code-to-code reference).",
    }, conv="openbf-results-adan56/adan56.conv"),
    ShippedNetwork("boileau2015/cca.yaml", "boileau2015-common-carotid/cca.yaml", {
        "name": "boileau2015-cca",
        "description": f"{_BOILEAU}, benchmark 2: a common carotid artery with a periodic "
        "inflow and an RCR outlet whose R1 equals the characteristic impedance. Paper values "
        "(Xiao et al. 2014): radius 3.0 mm and wall 0.3 mm at the diastolic pressure 10.9 kPa, "
        "which is the reference pressure and the initial state; openBF's cca.yaml gives the "
        "unloaded R0 = 2.6485 mm, h0 = 0.24 mm instead (2.6 % stiffer). Profile 2 as in "
        "openBF's file (not confirmed from the paper). Reference solutions are in the paper's "
        "supplement (not included).",
        "vessel_overrides": {"common_carotid_artery": {"R0": 3.0e-3, "h0": 0.3e-3,
                                                       "Pext": 10900.0}},
    }),
    ShippedNetwork("boileau2015/uta.yaml", "boileau2015-upper-thoracic-aorta/uta.yaml", {
        "name": "boileau2015-uta",
        "description": f"{_BOILEAU}, benchmark 3: the upper thoracic aorta with a periodic "
        "inflow (with backflow) and an RCR outlet. Geometry as in openBF's uta.yaml (unloaded "
        "R0 = 9.87 mm, h0 = 0.82 mm at p = 0): the diastolic-reference values that reproduce it "
        "(r = 12 mm, h = 1.2 mm at about 9.47 kPa) are inferred, not confirmed from the paper, "
        "so they are not used. Reference solutions are in the paper's supplement (not "
        "included).",
    }),
    ShippedNetwork("boileau2015/ibif.yaml", "boileau2015-aortic-bifurcation/ibif.yaml", {
        "name": "boileau2015-ibif",
        "description": f"{_BOILEAU}, benchmark 4: an aorta splitting into two identical iliac "
        "arteries with RCR outlets (static-pressure junction). Paper values (Table 3, Xiao et "
        "al. 2014) at the diastolic pressure 9.5 kPa (reference pressure and initial state): "
        "aorta r = 8.6 mm, h = 1.032 mm, E = 500 kPa; iliacs r = 6.0 mm, h = 0.72 mm, E = "
        "700 kPa. openBF's ibif.yaml has unloaded radii with h0 = 0.90/0.68 mm, 12-13 % "
        "stiffer. Reference solutions are in the paper's supplement (not included).",
        "vessel_overrides": {
            "parent": {"R0": 8.6e-3, "h0": 1.032e-3, "Pext": 9500.0},
            "d1": {"R0": 6.0e-3, "h0": 0.72e-3, "Pext": 9500.0},
            "d2": {"R0": 6.0e-3, "h0": 0.72e-3, "Pext": 9500.0},
        },
    }),
    ShippedNetwork("boileau2015/adan56.yaml", "boileau2015-adan56/adan56.yaml", {
        "name": "boileau2015-adan56",
        "description": f"{_BOILEAU}, benchmark 6: ADAN56 (Blanco et al. 2015), 56 arteries in "
        "77 segments with linear taper Rp -> Rd, radii at the reference pressure 10 kPa, E = "
        "225 kPa, 31 RCR outlets, aortic-root inflow. Wall thickness from openBF's empirical "
        "law at Rp, one value per segment, as in the STARFiSh template of the benchmark (openBF "
        "2.x evaluates it per node, but its radius slope makes that h(Rp) too, and it runs the "
        "segments nearly untapered; the taper here is the paper's). Open: density 1060 "
        "(openBF) or 1040 kg/m^3 (STARFiSh). Reference solutions are in the paper's supplement "
        "(not included).",
    }),
    ShippedNetwork("alastruey2007/circle_of_willis.yaml",
                   "alastruey2007-circle-of-willis/circle_of_willis.yaml", {
                       "name": "alastruey2007-circle-of-willis",
                       "description": "Alastruey J et al., Modelling the circle of Willis to "
                       "assess the effects of anatomical variations and occlusions on cerebral "
                       "flows, J Biomech 2007;40:1794-1805: aortic arch, arm, neck and cerebral "
                       "arteries with the complete circle of Willis (closed loops; the "
                       "vertebrals merge into the basilar), 33 segments, 11 RCR outlets whose "
                       "total resistance R_T is split as R1 = Z0, R2 = R_T - Z0. Data from "
                       "openBF's models/alastruey2007 (Apache-2.0); wall thickness from openBF's "
                       "empirical law (the paper's Table 1 not checked).",
                   }, positions="alastruey2007/circle_of_willis-positions.csv"),
    ShippedNetwork("matthys2007/invitro_37.yaml",
                   "matthys2007-37-artery-invitro/invitro_model.yaml", {
                       "name": "matthys2007-invitro-37",
                       "description": "Matthys KS et al., Pulse wave propagation in a model "
                       "human arterial network: assessment of 1-D numerical simulations against "
                       "in vitro measurements, J Biomech 2007;40:3476-3486 (Boileau 2015 "
                       "benchmark 5): 37 silicone tubes with the measured aortic-root inflow and "
                       "16 purely resistive terminals (openBF's placeholder Cc = 1e-13 dropped). "
                       "Data from openBF's models/matthys2007 (Apache-2.0): E is tuned for "
                       "openBF's empirical wall law, not the silicone modulus, and the wall "
                       "thickness comes from that law; the paper's Table 1 was not available. "
                       "Measurements are not included.",
                   }),
    ShippedNetwork("charlton2019/pwdb-116.yaml", "charlton2019-pwdb-116-artery/config.yml", {
        "name": "charlton2019-pwdb-116",
        "description": "Charlton PH et al., Modeling arterial pulse waves in healthy aging: a "
        "database for in silico evaluation of hemodynamics and pulse wave indexes, Am J Physiol "
        "Heart Circ Physiol 2019;317:H1062-H1085 (PWDB), virtual subject 1 (25-year baseline: "
        "heart rate 72.9 /min, stroke volume 66.3 ml, the aortic inflow of inlet.dat with "
        "period 0.822 s): the 116-artery adult network of Mynard & Smolich 2015 (Ann Biomed Eng "
        "43:1443-1460) with the complete circle of Willis, separate M1 and superior/inferior M2 "
        "segments of the middle cerebral arteries, the external carotids and the hands; 46 RCR "
        "outlets draining to 33.2 mmHg. Data from openBF's models/Charlton2019 conversion (MIT "
        "and CC BY 4.0 data, Apache-2.0 conversion), which does not reproduce the PWDB's "
        "visco-elastic Nektar1D runs exactly; the wall here is elastic. The 'Heart function' "
        "section of the file (HR, SV, LVET, PFT, RFV) describes the inflow and is not read. "
        "Vessel names are openBF's labels without the ' seg_0' suffix. The run stops at the "
        "first cycle whose pressures differ from the previous cycle's by less than 1e-3 of "
        "their pulse pressure (run.until_periodic).",
        "ignore_keys": ("Heart function",),
        "vessel_names": _strip_segment_suffix,
        "run_options": {"save_at": [], "probe_interval": 1.0e-3,
                        "until_periodic": {"tolerance": 1.0e-3, "quantity": "p",
                                           "min_cycles": 2}},
    }, positions="charlton2019/pwdb-116-positions.csv"),
)


_NETWORKS = Path(__file__).resolve().parents[3] / "networks"


def read_positions(path) -> dict[str, list[float]]:
    """Node drawing positions from a table ``node,x,y`` (``#`` comment lines, one header row).

    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "p.csv"
    >>> _ = f.write_text("# where to draw\\nnode,x,y\\nn1,0,0.5\\nn2, 0.1 ,0.5\\n")
    >>> read_positions(f)
    {'n1': [0.0, 0.5], 'n2': [0.1, 0.5]}

    Raises
    ------
    ValueError
        On a row that is not ``name,x,y`` with finite numbers, or a repeated node.
    """
    out: dict[str, list[float]] = {}
    header = True
    for lineno, line in enumerate(Path(path).read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        fields = [f.strip() for f in line.split(",")]
        if header:
            header = False
            if fields != ["node", "x", "y"]:
                raise ValueError(f"{path}:{lineno}: the header must be 'node,x,y'")
            continue
        try:
            name, x, y = fields
            xy = [float(x), float(y)]
        except ValueError:
            raise ValueError(f"{path}:{lineno}: not a row 'node,x,y': {line.strip()!r}") from None
        if not all(math.isfinite(c) for c in xy):
            raise ValueError(f"{path}:{lineno}: the position must be finite numbers")
        if name in out:
            raise ValueError(f"{path}:{lineno}: node {name!r} is listed twice")
        out[name] = xy
    return out


def _default_reference_dir() -> Path:
    env = os.environ.get("VESSELNET_REFERENCE_DATA")
    if env:
        return Path(env)
    repo = Path(__file__).resolve().parents[3]
    return repo / "reference-data"


def regenerate_shipped(reference_dir=None, networks_dir=None, *, only=None) -> list[Path]:
    """(Re)write the networks of :data:`SHIPPED_NETWORKS` with their inlet tables.

    Parameters
    ----------
    reference_dir : path-like, optional
        The ``reference-data`` folder; default ``$VESSELNET_REFERENCE_DATA``
        or the repository's ``reference-data/``.
    networks_dir : path-like, optional
        Where to write; default the repository's ``networks/`` folder.
    only : iterable of str, optional
        Restrict to these ``out`` paths.

    Returns
    -------
    list of pathlib.Path
        The network files written.
    """
    ref = Path(reference_dir) if reference_dir is not None else _default_reference_dir()
    nets = (Path(networks_dir) if networks_dir is not None
            else Path(__file__).resolve().parents[3] / "networks")
    written = []
    for item in SHIPPED_NETWORKS:
        if only is not None and item.out not in only:
            continue
        options = dict(item.options)
        if item.conv is not None:
            options["cycles"] = converged_cycles(ref / item.conv)
        if item.positions is not None:
            options["node_positions"] = read_positions(_NETWORKS / item.positions)
        written.append(convert_file(ref / item.model, nets / item.out,
                                    source=f"reference-data/{item.model}", **options))
    return written
