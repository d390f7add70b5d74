"""Steady and transient solution of any lumped thermal network (method paper, section 3).

The network has ``n`` nodes with heat capacities ``C_i``, undirected conductances
``L_ij`` between nodes or between a node and the ambient (paper Eq. 2), directed
capacity (enthalpy) flows ``Cdot`` (paper Eq. 8: the receiving node ``to`` gets
``Cdot (T_from - T_to)``), heat sources ``P_i`` (losses) and nodes with a prescribed
temperature. The ambient is not a node: it is the implicit reference (index ``-1`` in the
link and flow arrays), as in the paper, where the ``n``-th node is the environment. Each free
node obeys the power balance of paper Eqs. (3)-(4)::

    C_i dT_i/dt = P_i(T_i) + sum_j L_ij (T_j - T_i) + sum_(flows f -> i) Cdot_f (T_from - T_i)

with ``P_i(T) = P_i0 (1 + c_i (T_i - T_ref,i))``. Written as ``C dT/dt = -K T + f(t)``,
``K`` is the conductance matrix with the ambient and the prescribed nodes eliminated
(symmetric positive definite without flows, an M-matrix with them) and ``f`` holds the
sources and the couplings to ambient and prescribed nodes.

Inputs are piecewise constant over a step: step ``k`` covers ``[t_k, t_k+1)`` and uses row
``k // substeps`` of every per-step array (conductances, flows, powers, coefficients,
prescribed temperatures; ``substeps`` solver steps per input step, default 1). The ambient
temperature is given at the grid points and is linear in between.

Methods (registry :data:`METHODS`):

``trbdf2`` (default)
    TR-BDF2 of Bank et al. (1985) with ``gamma = 2 - sqrt(2)`` (Hosea and Shampine 1996):
    a trapezoidal stage to ``t_k + gamma h`` followed by a BDF2 stage to ``t_k + h``. One-step,
    L-stable and second order; both stages use the step-``k`` inputs, so the method stays second
    order when inputs jump at step boundaries. With this ``gamma`` both stages have the same
    matrix ``C/(gamma h/2) + K``, which is factorised once per step (and not again in a
    step whose input row and step size are those of a kept factor).
``euler``
    Backward (implicit) Euler, first order, L-stable.
``paper``
    The update of paper Eqs. (5)-(12): the link of each node to the ambient is integrated
    exponentially, all other exchanges implicitly (the system ``A_TA theta = b_TA`` of Eq. 9),
    ``L_eps,n = 1e-9 W/K`` for nodes without an ambient link. First order; exact for a single
    node with an ambient link and constant inputs. See "The paper method" below for the
    corrections needed to make Eqs. (10)-(12) consistent.

Energy account. Every scheme is written as ``C (T_k+1 - T_k) = h * sum_j w_j F(T_j)`` with its
own quadrature weights (TR-BDF2: ``w = (1/(2 sqrt 2), 1/(2 sqrt 2), 1 - 1/sqrt 2)`` at ``t_k,
t_k + gamma h, t_k+1``; backward Euler: ``w = 1`` at ``t_k+1``; ``paper``: below). The heat
flows of each category (losses, to ambient, to prescribed nodes) are evaluated at the same
points with the same weights at every step, so the energy balance closes to round-off for any
network whose capacity flows are mass balanced at every node (ambient and prescribed nodes
included). A non-balanced set of flows shows up in ``energy_residual_J`` as the enthalpy it
creates or destroys.

The paper method (Eqs. 5-12).
Eq. (5) integrates the link of node ``e`` to the ambient exactly over a step while the
rest of the energy term ``E_e`` (Eq. 6: losses, enthalpy flows Eq. 8, heat flows Eq. 7) is
held constant. Eqs. (9)-(12) make ``E_e`` implicit (evaluated at ``t+1``)::

    theta_e,t+1 = theta_e,t exp(-lambda_e) + phi_e / L_e,n * E_e,t+1,
    lambda_e = L_e,n dt / C_e,  phi_e = 1 - exp(-lambda_e),

with ``theta = T - T_ambient``. Collecting the unknowns gives Eqs. (10)-(12). Corrections
and choices made to obtain a consistent scheme:

1. Eq. (12) writes ``T_e,t`` in ``b_TA``; the system is written in temperature differences
   to the ambient (Eq. 9), so ``b_TA`` must contain ``theta_e,t = T_e,t - T_amb``. Read in
   absolute temperatures, the update would miss the pull ``T_amb (1 - exp(-lambda))``
   towards the ambient at every step, unless the ambient is at 0 C.
2. The signs of Eqs. (10)-(11) are consistent (diagonal ``1 + sum(L + Cdot)/L_n phi``,
   off-diagonal ``-(L + Cdot)/L_n phi``); the flow sum of the diagonal runs over the
   flows *into* node ``e`` (Eq. 8). The diagonal sum of Eq. (10) stops at ``n - 1``; a
   capacity flow from the ambient into node ``e`` contributes ``-Cdot theta_e`` to
   ``E_e`` and is therefore added to the diagonal as well.
3. The temperature coefficient of a loss is kept implicit: ``P = s + q T`` contributes
   ``-q phi/L_n`` to the diagonal of ``A_TA`` and ``(s + q T_amb) phi/L_n`` to ``b_TA``.
4. ``phi = 1 - exp(-lambda)`` is evaluated as ``-expm1(-lambda)``; with
   ``L_n = 1e-9 W/K`` the literal form loses about four digits to cancellation.
5. Each row of Eq. (9) is multiplied by ``L_e,n / phi_e = C_e / h_eff,e`` (``h_eff,e =
   C_e phi_e / L_e,n``), which gives the same solution with an M-matrix that the other
   methods share. Prescribed-temperature nodes are eliminated as in the other methods, and
   a time-varying ambient is taken at the step midpoint.

Energy account of the update: over a step, node ``e`` exchanges ``dt E_e,t+1`` with the
rest of the network, and its ambient link carries the heat of the local exponential
``Q_amb,e = dt E_e - C_e dtheta_e = (dt - h_eff,e) E_e + h_eff,e L_e,n theta_e,t``, which
is what :func:`solve_transient` books as heat to ambient (the ``1e-9 W/K`` links
included). Since all nodes use the same ``dt`` for their mutual exchanges, the scheme is
conservative and the residual is at round-off.

Implementation. The sparsity pattern is fixed per topology. :class:`CompiledNetwork` chooses a
fill-reducing ordering once (reverse Cuthill-McKee from ``scipy.sparse.csgraph``, minimum degree
or the natural order, whichever needs the fewest operations), computes the symbolic LU
factorisation (the envelope of the band for RCM) and the map of every link and flow to its
matrix positions. The whole time loop (assembly, LU without pivoting, a forward and a backward
substitution per stage, energy account, outputs) runs in one numba-compiled call. Pivoting
is not needed: the matrix is a row diagonally dominant M-matrix (Plemmons 1977), unless a
positive temperature coefficient of a loss exceeds the conductances around a node (thermal
runaway), which is reported as an error.

References
----------
Bank, R. E., Coughran, W. M., Fichtner, W., Grosse, E. H., Rose, D. J., Smith, R. K. (1985).
Transient simulation of silicon devices and circuits. IEEE Trans. Computer-Aided Design 4(4),
436-451. doi:10.1109/TCAD.1985.1270142

Hosea, M. E., Shampine, L. F. (1996). Analysis and implementation of TR-BDF2. Applied
Numerical Mathematics 20(1-2), 21-37. doi:10.1016/0168-9274(95)00115-8

Plemmons, R. J. (1977). M-matrix characterizations I: nonsingular M-matrices. Linear Algebra
and its Applications 18(2), 175-188. doi:10.1016/0024-3795(77)90073-8

George, A., Liu, J. W. H. (1989). The evolution of the minimum degree ordering algorithm.
SIAM Review 31(1), 1-19. doi:10.1137/1031001

Modules
-------
:mod:`~thermal_core.solver.problem`
    :class:`NetworkProblem`, :func:`make_problem`, :func:`time_grid` and input validation.
:mod:`~thermal_core.solver.methods`
    The registry :data:`METHODS` and the constants of the schemes.
:mod:`~thermal_core.solver.ordering`
    Orderings, symbolic factorisation and the factor storage layout.
:mod:`~thermal_core.solver.kernels`
    The numba kernels (LU, assembly, forcing, fluxes, energy terms, time loop).
:mod:`~thermal_core.solver.transient`
    :class:`CompiledNetwork`, :func:`prepare`, :func:`solve_transient`,
    :class:`TransientResult`.
:mod:`~thermal_core.solver.steady`
    :func:`steady_system`, :func:`solve_steady`, :func:`ungrounded_nodes`,
    :func:`node_heat_flows`.
:mod:`~thermal_core.solver.json_format`
    The generic JSON network format (:func:`~thermal_core.solver.json_format.load_network`).
"""

from __future__ import annotations

from thermal_core.solver.methods import (
    METHODS,
    PAPER_AMBIENT_EPS_W_PER_K,
    TRBDF2_GAMMA,
    Method,
)
from thermal_core.solver.problem import AMBIENT, NetworkProblem, make_problem, time_grid
from thermal_core.solver.steady import (
    node_heat_flows,
    solve_steady,
    steady_system,
    ungrounded_nodes,
)
from thermal_core.solver.transient import (
    CompiledNetwork,
    TransientResult,
    prepare,
    solve_transient,
)

__all__ = [
    "AMBIENT",
    "METHODS",
    "PAPER_AMBIENT_EPS_W_PER_K",
    "TRBDF2_GAMMA",
    "CompiledNetwork",
    "Method",
    "NetworkProblem",
    "TransientResult",
    "make_problem",
    "node_heat_flows",
    "prepare",
    "solve_steady",
    "solve_transient",
    "steady_system",
    "time_grid",
    "ungrounded_nodes",
]
