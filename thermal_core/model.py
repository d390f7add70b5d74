"""The built model of one gearbox: geometry, thermal network and loss model, built once.

:class:`GearboxModel` is the one place where a gearbox is turned into what every
calculation needs, as PyBaMM's ``Simulation.build()`` keeps its built model on the
instance and pvlib's ``ModelChain`` holds its chosen models: ``simulate``, ``iso14179``,
the network export and the optimizer all take a model, so a gearbox is built once and
nothing is cached behind the user's back. What is reused across calls (the solver's
compiled structure of the network) lives on the model too.
"""

from __future__ import annotations

from collections import OrderedDict
from pathlib import Path

__all__ = ["GearboxModel", "as_model", "shared_compiled", "SHARED_TOPOLOGIES"]


class GearboxModel:
    """Geometry, network and loss model of one gearbox (build once, reuse everywhere).

    Parameters
    ----------
    gearbox : thermal_core.gearbox.Gearbox or str or Path
        A built gearbox, or a shipped configuration name / TOML path.
    shapes : tuple, optional
        ``(zonings, elements, profiles)`` already built for this gearbox (e.g. by the
        optimizer's screen), used instead of building them again (see
        :class:`thermal_core.geometry.GearboxGeometry`).

    Attributes
    ----------
    gearbox : Gearbox
        The structure and kinematics.
    geometry : thermal_core.geometry.GearboxGeometry
        Element volumes, housing, oil-air subspaces, housing segments, contacts.
    oil_layout : thermal_core.geometry.oil_layout.OilLayout
        The oil-air subspaces and gears as the oil model sees them (static immersion, sump
        stage).
    network : thermal_core.network.model.ThermalNetwork
        Nodes and links tables with the static link parameters.
    loss_model : thermal_core.losses.gearbox_losses.LossModel
        Component losses, with the geometry's static immersion as the default.
    allocator : thermal_core.losses.allocation.LossAllocator
        Component losses -> node powers.
    drive_unit : thermal_core.motor.model.DriveUnitModel or None
        Motor and inverter losses of the motor template (None: the gearbox alone).

    Raises
    ------
    GeometryError
        On colliding elements or elements outside the housing (see
        :class:`thermal_core.geometry.GearboxGeometry`).

    Examples
    --------
    >>> m = GearboxModel("vw_id3")
    >>> m.network.n, len(m.network.links)
    (94, 267)
    """

    def __init__(self, gearbox, shapes=None) -> None:
        from thermal_core.geometry import GearboxGeometry
        from thermal_core.geometry.oil_layout import oil_layout
        from thermal_core.losses.allocation import LossAllocator
        from thermal_core.losses.gearbox_losses import LossModel
        from thermal_core.network.build import build_network

        if isinstance(gearbox, (str, Path)):
            from thermal_core.gearbox import load_gearbox

            gearbox = load_gearbox(gearbox)
        self.gearbox = gearbox
        self.geometry = GearboxGeometry(gearbox, shapes=shapes)
        self.oil_layout = oil_layout(gearbox, self.geometry)
        self.network = build_network(gearbox, self.geometry, self.oil_layout)
        self.loss_model = LossModel(gearbox, immersion_m=self.oil_layout.static_immersion)
        self.allocator = LossAllocator(gearbox, self.loss_model.components,
                                       self.network.gear_oil_name)
        self.drive_unit = None
        if gearbox.config.drive_unit is not None:
            from thermal_core.motor.model import DriveUnitModel

            self.drive_unit = DriveUnitModel(gearbox.config)
        self._compiled: dict = {}

    @property
    def name(self) -> str:
        """The gearbox's name."""
        return self.gearbox.name

    @property
    def static_immersion_m(self) -> dict[str, float]:
        """Immersion depth of every gear in the sump at rest [m] (configured oil volume)."""
        return self.oil_layout.static_immersion

    @property
    def config(self):
        """The validated configuration."""
        return self.gearbox.config

    def compiled(self, problem, ordering: str = "auto"):
        """The solver's compiled structure for ``problem``: built once per topology and
        ordering in a process and shared by every model of that topology (the designs of
        one study differ in dimensions, not in nodes and links; :func:`shared_compiled`)."""
        key = (problem.topology_key(), ordering)
        net = self._compiled.get(key)
        if net is None:
            net = self._compiled[key] = shared_compiled(problem, ordering)
        return net

    def __repr__(self) -> str:
        return (f"GearboxModel({self.name!r}: {self.network.n} nodes, "
                f"{len(self.network.links)} links)")


#: Most topologies whose compiled structure a process keeps (least recently used dropped).
SHARED_TOPOLOGIES = 16

_SHARED: OrderedDict = OrderedDict()


def shared_compiled(problem, ordering: str = "auto"):
    """The :class:`~thermal_core.solver.CompiledNetwork` of ``problem``'s topology (ordering,
    sparsity, symbolic LU), built on first use and kept for the next problem of the same
    topology in this process (at most :data:`SHARED_TOPOLOGIES`). The structure depends only
    on the nodes, the link ends and the flow ends, never on the values of a problem."""
    from thermal_core.solver import CompiledNetwork

    key = (problem.topology_key(), ordering)
    net = _SHARED.get(key)
    if net is None:
        net = _SHARED[key] = CompiledNetwork(problem, ordering)
    _SHARED.move_to_end(key)
    while len(_SHARED) > max(SHARED_TOPOLOGIES, 1):
        _SHARED.popitem(last=False)
    return net


def as_model(gearbox_or_model) -> GearboxModel:
    """``gearbox_or_model`` if it is a :class:`GearboxModel`, else a model built from it."""
    if isinstance(gearbox_or_model, GearboxModel):
        return gearbox_or_model
    return GearboxModel(gearbox_or_model)
