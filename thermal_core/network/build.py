"""Automatic generation of the thermal network from the geometry (paper section 3.3).

Standard node sets (paper Fig. 6): gear -> flank, tooth ("sprocket"), body; bearing ->
inner ring, rollers, outer ring; seal -> one node; shaft -> segments split at element and
zone boundaries; one node per oil-air subspace ``O<i>,<pos>``; one node per housing
segment ``H<i>,<pos>``; the ambient last. Every touching pair of the geometry's contact
table becomes a link typed with the paper's Table 2 (:mod:`.types`); the connection
matrix ``T_C`` is the symmetric n x n matrix of type IDs (0: no connection).

One node per element part, oil-air subspace and housing segment of the geometry's region
registry, the ambient last; one link per contact (paper Fig. 9), typed by
:func:`thermal_core.network.types.type_of`. The static link parameters of
:class:`~thermal_core.network.conductances.LinkTable` come from the contact table (area,
conduction length, surface radius, orientation and characteristic length of ambient
faces, fin data of shaft ends) and from the elements (materials, shafts, gear and bearing
dimensions). Rules that are modelling choices:

* the rotating part of a link sets the surface speed of its convection; a bearing's
  rollers and the flow at its outer ring move at the cage speed
  (:data:`thermal_core.network.links.CAGE_FACTOR_NOTE`); a seal's oil side at its shaft's
  surface speed; the housing wall of an oil space is swept by the fastest gear (largest
  tip speed) bounding that space, or its shaft when it holds no gear;
* the flank correlation (plate normal to the flow) uses the tooth height as plate size,
  the rollers and outer-ring correlations the rolling-element diameter, the oil-housing
  flat plate the height of the subspace;
* mesh pumping joins the pinion and wheel chambers of every stage, axial exchange every
  other pair of touching subspaces (:mod:`thermal_core.network.enthalpy`).

With ``[boundaries]`` in the configuration, the boundary nodes (drive coupling and
machine, external node, adapter plate or motor housing) come after the housing segments,
before the ambient, and their contacts after the geometry's
(:mod:`thermal_core.network.boundaries`); prescribed temperatures are in
``ThermalNetwork.fixed_C``.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from thermal_core.motor.coupling import drive_unit_set
from thermal_core.network.boundaries import boundary_set
from thermal_core.network.links import link_table
from thermal_core.network.model import ThermalNetwork
from thermal_core.properties.solids import get_material

__all__ = ["build_network", "material_props"]


def material_props(name: str) -> tuple[float, float, float]:
    """Conductivity [W/(m K)], density [kg/m3], specific heat [J/(kg K)] of a material."""
    m = get_material(name)
    return m.k_W_per_mK, m.rho_kg_per_m3, m.c_J_per_kgK


def _nodes(geo) -> tuple[pd.DataFrame, dict]:
    reg = geo.registry
    oil = {o.name: o for o in geo.oil_spaces}
    seg = {s.name: s for s in geo.segments}
    rows, info = [], {}
    for n in reg.nodes:
        if n.kind == "ambient":
            continue
        if n.kind == "oil_space":
            if n.name not in oil:
                continue  # a subspace without free volume is no node
            o = oil[n.name]
            x, y, z = o.centroid
            rows.append(dict(name=n.name, kind="oil_space", role="oil_space", group=n.group,
                             element="", mass_kg=0.0, c_J_per_kgK=np.nan, k_W_per_mK=np.nan,
                             x_m=x, y_m=y, z_m=z))
            info[n.name] = o
        elif n.kind == "housing_segment":
            s = seg[n.name]
            k, _, c = material_props(s.material)
            x, y, z = s.centroid
            rows.append(dict(name=n.name, kind="housing_segment", role="housing_segment",
                             group=n.group, element=f"{s.group},{s.element}", mass_kg=s.mass,
                             c_J_per_kgK=c, k_W_per_mK=k, x_m=x, y_m=y, z_m=z))
            info[n.name] = s
        else:
            p = reg.parts[n.id]
            body = geo.elements[p.body]
            k, _, c = material_props(p.material)
            role = p.name if n.kind in ("gear", "bearing") else n.kind
            rows.append(dict(name=n.name, kind=n.kind, role=role, group=n.group,
                             element=body.element, mass_kg=p.mass, c_J_per_kgK=c, k_W_per_mK=k,
                             x_m=p.axis[0], y_m=p.y_mid, z_m=p.axis[1] + p.r_mean))
            info[n.name] = (p, body)
    rows.append(dict(name="ambient", kind="ambient", role="ambient", group=0, element="",
                     mass_kg=0.0, c_J_per_kgK=np.nan, k_W_per_mK=np.nan, x_m=np.nan, y_m=np.nan,
                     z_m=np.nan))
    df = pd.DataFrame(rows)
    df.insert(0, "node_id", np.arange(1, len(df) + 1))
    return df, info


def build_network(gearbox, geo, layout) -> ThermalNetwork:
    """The :class:`ThermalNetwork` of a gearbox from its geometry and oil layout.

    Parameters
    ----------
    gearbox : thermal_core.gearbox.Gearbox
    geo : thermal_core.geometry.GearboxGeometry
    layout : thermal_core.geometry.oil_layout.OilLayout
        The chambers of the gears (for the node of each gear's oil and the mesh pumping).
    """
    cfg = gearbox.config
    nodes_all, info = _nodes(geo)
    bnd = boundary_set(gearbox, geo, nodes_all, drive_unit_set(gearbox, nodes_all, layout))
    nodes_all = bnd.nodes_table(nodes_all)
    shafts = tuple(s.name for s in cfg.shafts)
    col = {s: i for i, s in enumerate(shafts)}
    oil_names = [o.name for o in geo.oil_spaces]
    oil_index = {n: i for i, n in enumerate(oil_names)}
    stir = _stirring(gearbox, geo, col)
    links, lt = link_table(gearbox, geo, nodes_all, info, col, oil_index, stir,
                           contacts=bnd.contact_table(geo.contacts))

    nodes = nodes_all.iloc[:-1].reset_index(drop=True)
    oil_nodes = nodes.index[nodes["kind"] == "oil_space"].to_numpy()
    if nodes["name"].iloc[oil_nodes].tolist() != oil_names:
        raise RuntimeError("oil-space nodes out of the geometry's order")
    solid_cap = np.nan_to_num(nodes["mass_kg"].to_numpy() * nodes["c_J_per_kgK"].to_numpy())
    nodes_all["capacity_J_per_K"] = np.append(solid_cap, np.nan)
    ff, ft, kind, par = _flows(gearbox, geo, layout, oil_nodes, oil_index, col, stir)
    comp = nodes.index[nodes["kind"].isin(("shaft_segment", "gear", "bearing",
                                            "seal"))].to_numpy()
    name_idx = {n: i for i, n in enumerate(nodes["name"].tolist())}
    for a, b, cdot in bnd.flows:      # the drive unit's coolant loop (kind 2)
        ff.append(name_idx[a])
        ft.append(name_idx[b])
        kind.append(2)
        par.append((cdot, 0.0, 0.0, 0.0))
    return ThermalNetwork(
        nodes=nodes_all.iloc[:-1].reset_index(drop=True),
        links=links,
        link_table=lt,
        shafts=shafts,
        oil_nodes=oil_nodes,
        flow_from=np.array(ff, dtype=np.int64),
        flow_to=np.array(ft, dtype=np.int64),
        flow_kind=np.array(kind, dtype=np.int64),
        flow_param=np.array(par, dtype=float).reshape(-1, 4),
        solid_capacity=solid_cap,
        bearing_node=np.array([name_idx[f"{b.name}.rollers"] for b in cfg.bearings]),
        seal_node=np.array([name_idx[s.name] for s in cfg.seals]),
        gear_oil_node=oil_nodes[layout.gear_oil],
        gear_oil_name=layout.gear_oil_name,
        component_nodes=comp,
        fixed_C=bnd.fixed_C(nodes["name"].tolist()),
    )


def _stirring(gearbox, geo, col: dict) -> dict:
    """Per oil space: (shaft column, radius) of the fastest gear bounding it (largest tip
    speed), which sweeps the housing wall; its shaft when it holds no gear."""
    gears = {g.name for g in gearbox.config.gears}
    stir = {}
    for o in geo.oil_spaces:
        best = None
        for e in o.bounding_elements:
            if e in gears:
                b = geo.elements[e]
                u = abs(gearbox.speed_factor(b.shaft)) * b.info["r_a"]
                if best is None or u > best[0]:
                    best = (u, col[b.shaft], b.info["r_a"])
        if best is None:
            segs = [e for e in o.bounding_elements if e in geo.elements.bodies
                    and geo.elements[e].kind == "shaft_segment"]
            if segs:
                b = geo.elements[segs[0]]
                best = (0.0, col[b.shaft], b.r_out)
            else:
                best = (0.0, 0, 0.0)
        stir[o.name] = best[1:]
    return stir


def _flows(gearbox, geo, layout, oil_nodes, oil_index: dict, col: dict, stir: dict):
    """Enthalpy flows: mesh pumping between the chambers of every stage, axial exchange
    between every other pair of touching subspaces (:mod:`.enthalpy`)."""
    shafts = tuple(col)
    ff, ft, kind, par = [], [], [], []
    chamber_pairs = set()
    for st, (pi, wi) in zip(gearbox.stages, layout.stage_chambers, strict=True):
        if pi == wi:
            continue
        chamber_pairs.add(frozenset((pi, wi)))
        for g, (src, dst) in ((st.pinion, (pi, wi)), (st.wheel, (wi, pi))):
            b = geo.elements[g.name]
            p = (col[g.shaft], 2 * b.info["r_a"], 2 * b.info["r_f"], g.face_width)
            for s_, d_ in ((src, dst), (dst, src)):
                ff.append(oil_nodes[s_])
                ft.append(oil_nodes[d_])
                kind.append(0)
                par.append(p)
    for o in geo.oil_spaces:
        for other, area in o.interfaces.items():
            if other not in oil_index:
                continue
            i, j = oil_index[o.name], oil_index[other]
            if i >= j or frozenset((i, j)) in chamber_pairs:
                continue
            cands = [stir[o.name], stir[other]]
            sh, rad = max(cands, key=lambda s: abs(gearbox.speed_factor(shafts[s[0]])) * s[1])
            for s_, d_ in ((i, j), (j, i)):
                ff.append(oil_nodes[s_])
                ft.append(oil_nodes[d_])
                kind.append(1)
                par.append((sh, area, 0.0, rad))
    return ff, ft, kind, par
