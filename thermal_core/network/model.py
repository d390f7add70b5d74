"""The thermal network as data: a nodes table, a links table and the static link parameters.

Like scikit-rf's ``Circuit``, the network is its topology and nothing else: the nodes
(paper Fig. 6 standard node sets, ambient last), the links typed by the paper's Table 2
(:class:`~thermal_core.network.types.ConnectionType`), the static link parameters from
which :func:`~thermal_core.network.conductances.evaluate_conductances` computes the
conductances of any state, the enthalpy flows' ends and parameters, index arrays
into the nodes and the prescribed temperatures of boundary nodes. It holds no physics:
per-state quantities come from :func:`thermal_core.state.operating_state`.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import pandas as pd

from thermal_core.network.conductances import LinkTable

__all__ = ["ThermalNetwork"]


@dataclass(frozen=True, eq=False)
class ThermalNetwork:
    """Nodes, links and index arrays of one gearbox's thermal network."""

    nodes: pd.DataFrame
    links: pd.DataFrame
    link_table: LinkTable
    shafts: tuple[str, ...]
    oil_nodes: np.ndarray             # node indices of the oil spaces (oil-layout order)
    flow_from: np.ndarray
    flow_to: np.ndarray
    flow_kind: np.ndarray             # 0 mesh pumping, 1 axial exchange, 2 coolant loop
    flow_param: np.ndarray            # (k, 4): gear shaft col, d_a, d_f, b | interface area,
    #                                   r | capacity rate [W/K] of a coolant flow
    solid_capacity: np.ndarray        # (n,) [J/K] (oil spaces 0)
    bearing_node: np.ndarray          # rollers node per bearing (config order)
    seal_node: np.ndarray             # node per seal (config order)
    gear_oil_node: np.ndarray         # oil-space node per gear (config order)
    gear_oil_name: dict               # gear name -> oil-space node name
    component_nodes: np.ndarray       # nodes that count for the hotspot (elements)
    fixed_C: np.ndarray               # (n,) prescribed temperature [C], NaN: free node

    def with_fixed(self, T_C: np.ndarray) -> np.ndarray:
        """Node temperatures ``T_C`` (..., n) with the prescribed nodes at their values."""
        if not np.isfinite(self.fixed_C).any():
            return T_C
        return np.where(np.isnan(self.fixed_C), T_C, self.fixed_C)

    @property
    def nodes_with_ambient(self) -> pd.DataFrame:
        """The nodes table with the ambient as the last node (node_id n + 1), as exported."""
        amb = {c: np.nan for c in self.nodes.columns}
        amb.update(node_id=self.n + 1, name="ambient", kind="ambient", role="ambient", group=0,
                   element="", mass_kg=0.0)
        return pd.concat([self.nodes, pd.DataFrame([amb])], ignore_index=True)

    @cached_property
    def names(self) -> tuple[str, ...]:
        """Node names (ambient excluded); read once (the tables are not changed after the
        build)."""
        return tuple(self.nodes["name"].tolist())

    @cached_property
    def n(self) -> int:
        """Number of nodes (ambient excluded)."""
        return len(self.nodes)

    @property
    def link_a(self) -> np.ndarray:
        """First node index of every link (-1: the ambient)."""
        return self._ends[0]

    @property
    def link_b(self) -> np.ndarray:
        """Second node index of every link (-1: the ambient)."""
        return self._ends[1]

    @cached_property
    def _ends(self):
        amb = self.n  # links to the ambient name "ambient" map to -1
        a = self.links["node_a"].to_numpy() - 1
        b = self.links["node_b"].to_numpy() - 1
        return np.where(a == amb, -1, a), np.where(b == amb, -1, b)

    @cached_property
    def _index(self) -> dict[str, int]:
        return {n: i for i, n in enumerate(self.names)}

    def index_of(self, names) -> np.ndarray:
        """Node indices of node names."""
        return np.array([self._index[n] for n in names], dtype=np.int64)

    @cached_property
    def flow_plan(self):
        """The static part of the capacity flows (index arrays, mesh prefactors, the coolant
        loop's row), prepared once (:func:`thermal_core.network.enthalpy.flow_plan`)."""
        from thermal_core.network.enthalpy import flow_plan

        return flow_plan(self)

    @cached_property
    def shaft_column(self) -> dict[str, int]:
        """Shaft name -> column of the shaft-speed arrays."""
        return {s: i for i, s in enumerate(self.shafts)}

    @cached_property
    def connection_matrix(self) -> np.ndarray:
        """Symmetric (n+1) x (n+1) matrix of Table 2 type IDs, the ambient last (paper T_C)."""
        m = self.n + 1
        tc = np.zeros((m, m), dtype=np.int64)
        a = self.links["node_a"].to_numpy() - 1
        b = self.links["node_b"].to_numpy() - 1
        tc[a, b] = self.links["type_id"].to_numpy()
        tc[b, a] = self.links["type_id"].to_numpy()
        return tc
