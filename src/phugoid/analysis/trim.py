"""Trim: steady flight states of an :class:`~phugoid.dynamics.AircraftDynamics`.

A trim is a state and a control setting at which the six rigid-body accelerations
``u_dot, v_dot, w_dot`` [m/s^2] and ``p_dot, q_dot, r_dot`` [rad/s^2] (body axes)
vanish, plus any extra *targets* (load factor, rate of climb ...). It is posed in
*trim variables*, each either fixed or free:

=============  =======  ==========================================================
``airspeed``   m/s      true airspeed V (relative to the air mass)
``alpha``      rad      angle of attack of the body x axis
``beta``       rad      sideslip angle
``phi``        rad      bank angle (3-2-1 Euler roll)
``gamma``      rad      flight-path angle relative to the air mass (+ climbing)
``turn_rate``  rad/s    heading rate psi_dot (steady turn)
``pitch_rate`` rad/s    theta_dot (a steady, wings-level pull-up)
controls       rad, 1   ``elevator aileron rudder`` [rad] and ``throttle`` [0-1] (or
                        ``throttle_1 ..``; ``throttle`` then sets every live engine)
=============  =======  ==========================================================

(``theta`` may be named too: free, it means ``gamma``; fixed, it becomes a target.)

Quick start::

    dyn = AircraftDynamics.from_aircraft(load_aircraft("cessna-182"))
    trim_level(dyn, altitude=1524.0, airspeed=61.7)         # straight and level
    trim_turn(dyn, load_factor=2.0)                         # coordinated level turn
    trim(dyn, fixed={"throttle": 0.0}, free=["alpha", "elevator", "aileron", "rudder",
                                             "phi", "gamma"])  # idle glide

The attitude and body rates follow from them exactly (Stevens, Lewis & Johnson,
*Aircraft Control and Simulation*, 3rd ed., sec. 3.6):

* rate-of-climb constraint ``sin(gamma) = a sin(theta) - b cos(theta)`` with
  ``a = cos(alpha) cos(beta)``, ``b = sin(phi) sin(beta) + cos(phi) sin(alpha) cos(beta)``,
  solved here as ``theta = atan2(b, a) + asin(sin(gamma) / hypot(a, b))`` (the root with
  |theta| < 90 deg of S&L's eq. 3.6-3);
* body rates from the Euler rates ``(phi_dot, theta_dot, psi_dot) = (0, pitch_rate,
  turn_rate)``: ``p = -psi_dot sin(theta)``, ``q = theta_dot cos(phi) + psi_dot sin(phi)
  cos(theta)``, ``r = -theta_dot sin(phi) + psi_dot cos(phi) cos(theta)``.

With wind (the dynamics' wind at the trim point, taken as uniform and steady), the force
equations are those of the air-relative velocity ``s = v - C_bn W``:
``s_dot = v_dot + omega x (C_bn W) = 0``, so a turn is steady relative to the air mass
(it drifts over the ground) and the air-relative trim is the same as in calm air.

Targets (extra equations): ``load_factor`` n = specific force normal to the flight
path in the plane of symmetry (wind-axis -z) over g0 (``n = 1/cos(bank)`` in a level
coordinated turn); ``nz``, ``ny`` body-axis load factors at the CG
(:class:`~phugoid.dynamics.PointAcceleration`; ``ny = 0`` is a coordinated, ball-centred
flight); ``climb_rate`` [m/s] (Earth-relative); ``theta`` [rad].

Scaling: force equations in g (``u_dot / g0``), moment equations as the tangential
acceleration they give at the radius of gyration of their axis, in g
(``p_dot sqrt(Ixx/m) / g0`` ...), load factors as they are, ``climb_rate / V``,
``theta`` in rad. A trim succeeds when every scaled residual is below ``tolerance``.

Solvers (``method``): ``"newton"`` (damped Newton on the square system, box-projected,
with a central-difference Jacobian evaluated in one vectorized call), ``"trf"`` and
``"dogbox"`` (:func:`scipy.optimize.least_squares`, bounded), and ``"auto"`` (the
default: Newton, then ``trf`` from Newton's best point if Newton does not converge).
Bounds are the control limits of the aircraft (:class:`~phugoid.model.ControlLimits`)
and :data:`DEFAULT_BOUNDS`. When a trim cannot be met, the result says which equation
is left unbalanced, which free variables sit at a bound, and what that means
physically; :class:`~phugoid.errors.TrimError` is raised with that message unless
``check=False``.

Surface deflections are those of :mod:`phugoid.dynamics`: changes from the reference
condition's trim deflection, signs of :mod:`phugoid.model.derivatives`.
"""

from __future__ import annotations

import copy
import functools
import math
from dataclasses import dataclass, field
from typing import Callable, Mapping, Sequence

import numpy as np
from scipy.optimize import least_squares

from ..constants import G0
from ..core import rotations as rot
from ..core.atmosphere import ALTITUDE_MAX, ALTITUDE_MIN, atmosphere
from ..core import airdata
from ..errors import InputError, TrimError, check_finite
from ..units import FT, KT

__all__ = [
    "TrimResult",
    "TrimIteration",
    "trim",
    "trim_level",
    "trim_climb",
    "trim_turn",
    "trim_pull_up",
    "trim_sideslip",
    "trim_engine_out",
    "theta_from_gamma",
    "FLIGHT_VARIABLES",
    "TARGETS",
    "EQUATIONS",
    "DEFAULT_BOUNDS",
    "METHODS",
]

#: Flight trim variables: name -> (unit, meaning).
FLIGHT_VARIABLES = {
    "airspeed": ("m/s", "true airspeed"),
    "alpha": ("rad", "angle of attack"),
    "beta": ("rad", "sideslip angle"),
    "phi": ("rad", "bank angle"),
    "gamma": ("rad", "flight-path angle"),
    "turn_rate": ("rad/s", "turn rate"),
    "pitch_rate": ("rad/s", "pull-up pitch rate"),
}
#: Extra equations a trim may be asked to meet: name -> (unit, meaning).
TARGETS = {
    "load_factor": ("1", "normal load factor"),
    "nz": ("1", "body-axis normal load factor"),
    "ny": ("1", "body-axis lateral load factor"),
    "climb_rate": ("m/s", "rate of climb"),
    "theta": ("rad", "pitch attitude"),
}
#: The six equilibrium equations: name -> (unit, what an imbalance means).
EQUATIONS = {
    "u_dot": ("m/s^2", "the axial force balance (thrust against drag and the weight component)"),
    "v_dot": ("m/s^2", "the side-force balance"),
    "w_dot": ("m/s^2", "the normal force balance (lift against weight and the manoeuvre's acceleration)"),
    "p_dot": ("rad/s^2", "the rolling-moment balance"),
    "q_dot": ("rad/s^2", "the pitching-moment balance"),
    "r_dot": ("rad/s^2", "the yawing-moment balance"),
}
#: Bounds of the free flight variables (controls: the aircraft's limits); override with ``bounds=``.
DEFAULT_BOUNDS = {
    "airspeed": (1.0, 2000.0),
    "alpha": (math.radians(-20.0), math.radians(30.0)),
    "beta": (math.radians(-30.0), math.radians(30.0)),
    "phi": (math.radians(-85.0), math.radians(85.0)),
    "gamma": (math.radians(-80.0), math.radians(80.0)),
    "turn_rate": (-2.0, 2.0),
    "pitch_rate": (-2.0, 2.0),
}
_SURFACES = ("elevator", "aileron", "rudder")
_UNIT_SUFFIX = {"m/s": "_m_s", "rad": "_rad", "rad/s": "_rad_s", "m/s^2": "_m_s2", "rad/s^2": "_rad_s2", "1": "",
                "m": "_m", "N": "_N", "Pa": "_Pa"}


# ----------------------------------------------------------------------------- kinematics
def theta_from_gamma(gamma, alpha, beta, phi):
    """Pitch angle [rad] giving flight-path angle ``gamma`` (air-mass relative) at ``alpha,
    beta, phi`` [rad]: the rate-of-climb constraint of Stevens & Lewis sec. 3.6 (module doc).

    Returns NaN where no attitude gives ``gamma`` (``|sin(gamma)| > hypot(a, b)``).
    """
    ca, sa, cb, sb = np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta)
    a = ca * cb
    b = np.sin(phi) * sb + np.cos(phi) * sa * cb
    with np.errstate(invalid="ignore"):
        return np.arctan2(b, a) + np.arcsin(np.sin(gamma) / np.hypot(a, b))


# ----------------------------------------------------------------------------- results
@dataclass(frozen=True)
class TrimIteration:
    """One solver iteration: the 2-norm and the largest scaled residual, and its equation."""

    iteration: int
    method: str
    residual_norm: float
    max_residual: float
    worst: str


@dataclass(frozen=True, eq=False)
class TrimResult:
    """The outcome of :func:`trim`.

    ``x``, ``u``: state and inputs of the dynamics (its layout and input names);
    ``variables``: every trim variable [SI] (free and fixed) plus ``theta``, ``psi``
    [rad]; ``outputs``: derived quantities at the trim (``load_factor nz ny`` [-],
    ``climb_rate`` [m/s], ``mach``, ``eas cas`` [m/s], ``thrust`` [N], ``altitude`` [m]);
    ``residuals``: each equation's remaining value [SI, :attr:`residual_units`];
    ``iterations``: the solver's history; ``saturated``: free variables at a bound, e.g.
    ``("elevator", "lower")``; ``warnings``: caveats of a successful trim (model range,
    control margins). ``dynamics`` is the model trimmed (with failed engines for
    :func:`trim_engine_out`).
    """

    success: bool
    message: str
    x: np.ndarray
    u: np.ndarray
    state_names: tuple[str, ...]
    input_names: tuple[str, ...]
    variables: Mapping[str, float]
    free: tuple[str, ...]
    targets: Mapping[str, float]
    residuals: Mapping[str, float]
    residual_units: Mapping[str, str]
    scaled_residual_max: float
    iterations: tuple[TrimIteration, ...]
    saturated: tuple[tuple[str, str], ...]
    warnings: tuple[str, ...]
    method: str
    request: str = ""
    altitude: float = math.nan
    dynamics: object = field(default=None, repr=False)

    @functools.cached_property
    def outputs(self) -> dict[str, float]:
        """Derived quantities at the trim (computed on first use from the dynamics)."""
        dyn = self.dynamics
        ok, _ = dyn.validity(self.x, self.u)
        if not (bool(ok) and np.all(np.isfinite(self.x))):
            return {"altitude": self.altitude}
        out = dyn.outputs(0.0, self.x, self.u)
        a = float(out["alpha"])
        res = {"load_factor": math.sin(a) * float(out["nx"]) + math.cos(a) * float(out["nz"])}
        for name in ("nz", "ny", "nx", "climb_rate", "mach", "eas", "cas", "thrust", "qbar", "altitude"):
            res[name] = float(out[name])
        return res

    # --- convenient views -----------------------------------------------------------
    def __getattr__(self, name):  # variables by name: result.alpha, result.turn_rate ...
        variables = self.__dict__.get("variables", {})
        if name in variables:
            return variables[name]
        raise AttributeError(f"TrimResult has no attribute {name!r}")

    @property
    def controls(self) -> dict[str, float]:
        """The control inputs by name [rad, throttle 0-1]."""
        return {n: float(v) for n, v in zip(self.input_names, self.u)}

    @property
    def n_iterations(self) -> int:
        return len(self.iterations)

    def raise_if_failed(self) -> "TrimResult":
        """Return ``self``; :class:`TrimError` with the diagnosis if the trim failed."""
        if not self.success:
            err = TrimError(self.message)
            err.result = self
            raise err
        return self

    def to_dict(self) -> dict:
        """Plain data for JSON, SI units in the key names."""
        v = self.variables
        out = {"success": bool(self.success), "message": self.message, "request": self.request,
               "method": self.method, "altitude_m": self.altitude}
        for name in ("airspeed", "alpha", "beta", "theta", "phi", "psi", "gamma", "turn_rate", "pitch_rate"):
            unit = FLIGHT_VARIABLES.get(name, ("rad",))[0]
            out[name + _UNIT_SUFFIX[unit]] = float(v[name])
        for name, unit in (("load_factor", "1"), ("nz", "1"), ("ny", "1"), ("climb_rate", "m/s"), ("mach", "1"),
                           ("eas", "m/s"), ("cas", "m/s"), ("thrust", "N")):
            if name in self.outputs:
                out[name + _UNIT_SUFFIX[unit]] = float(self.outputs[name])
        units = dict(zip(self.input_names, _input_units(self.input_names)))
        out["controls"] = {n + _UNIT_SUFFIX[units[n]]: float(val) for n, val in self.controls.items()}
        out["free"] = list(self.free)
        out["targets"] = {k + _UNIT_SUFFIX[TARGETS[k][0]]: float(val) for k, val in self.targets.items()}
        out["residuals"] = {k + _UNIT_SUFFIX[self.residual_units[k]]: float(val) for k, val in self.residuals.items()}
        out["scaled_residual_max"] = float(self.scaled_residual_max)
        out["iterations"] = [{"iteration": it.iteration, "method": it.method, "residual_norm": it.residual_norm,
                              "max_residual": it.max_residual, "worst": it.worst} for it in self.iterations]
        out["saturated"] = [{"variable": n, "bound": side} for n, side in self.saturated]
        out["warnings"] = list(self.warnings)
        out["state"] = dict(zip(self.state_names, (float(s) for s in self.x)))
        return out

    def __str__(self) -> str:
        v = self.variables
        head = f"trim {'converged' if self.success else 'FAILED'}: {self.request}"
        lines = [head, f"  {self.message}" if not self.success else
                 f"  {self.method}, {self.n_iterations} iterations, max scaled residual {self.scaled_residual_max:.2g}"]
        lines.append(f"  airspeed {v['airspeed']:.4g} m/s ({v['airspeed'] / KT:.4g} kt), altitude "
                     f"{self.altitude:.5g} m ({self.altitude / FT:.5g} ft)")
        lines.append("  " + ", ".join(f"{n} {math.degrees(v[n]):.4g} deg" for n in
                                      ("alpha", "beta", "theta", "phi", "gamma")))
        if v["turn_rate"] or v["pitch_rate"]:
            lines.append(f"  turn rate {math.degrees(v['turn_rate']):.4g} deg/s, pitch rate "
                         f"{math.degrees(v['pitch_rate']):.4g} deg/s")
        if "load_factor" in self.outputs:
            lines.append(f"  load factor {self.outputs['load_factor']:.4g}, thrust "
                         f"{self.outputs.get('thrust', math.nan):.5g} N")
        ctl = [f"{n} {math.degrees(val):.4g} deg" if n in _SURFACES else f"{n} {val:.4g}"
               for n, val in self.controls.items()]
        lines.append("  controls: " + ", ".join(ctl))
        lines += [f"  warning: {w}" for w in self.warnings]
        return "\n".join(lines)


def _input_units(names) -> list[str]:
    return ["rad" if n in _SURFACES else "1" for n in names]


# ----------------------------------------------------------------------------- the problem
class _Problem:
    """The square system r(z) = 0 in the free variables z (vectorized over rows of Z)."""

    def __init__(self, dyn, *, altitude: float, heading: float, values: dict, free: Sequence[str],
                 targets: Mapping[str, float], bounds: Mapping[str, tuple], tied_throttles: Sequence[int]):
        self.dyn = dyn
        self.altitude = altitude
        self.heading = heading
        self.values = dict(values)
        self.free = tuple(free)
        self.targets = dict(targets)
        self.tied = tuple(tied_throttles)  # input indices that "throttle" drives (per-engine dynamics)
        self.equations = tuple(EQUATIONS) + tuple(self.targets)
        m = float(np.mean(dyn.mass_properties.mass))
        J = np.asarray(dyn.mass_properties.inertia, dtype=float)
        radius = np.sqrt(np.diag(J) / m)
        V = max(self.values["airspeed"], 1.0)
        self.eq_scale = np.concatenate([np.full(3, 1.0 / G0), radius / G0,
                                        [1.0 / V if k == "climb_rate" else 1.0 for k in self.targets]])
        self.lo = np.array([bounds[n][0] for n in self.free])
        self.hi = np.array([bounds[n][1] for n in self.free])
        typical = {"airspeed": V, "turn_rate": G0 / V, "pitch_rate": G0 / V}
        self.typical = np.array([typical.get(n, 1.0) for n in self.free])
        self.fd_step = 1e-6 * self.typical
        pos = np.array([0.0, 0.0, -altitude])
        self.position = pos
        self.wind = None if dyn.wind is None else np.asarray(dyn.wind(0.0, pos), dtype=float)
        self.g = float(np.asarray(dyn.gravity(altitude)))
        self.input_names = dyn.input_names
        #: inputs with an actuator state ("<input>_actuator" after the rigid-body states)
        self.actuated = [dyn.input_names.index(n[:-len("_actuator")]) for n in dyn.state_names[dyn.layout.size:]]

    # -- assembly (vectorized over leading axes: z (n,) -> one state, Z (k, n) -> k states) ----
    def expand(self, Z) -> dict:
        Z = np.asarray(Z, dtype=float)
        vals = {n: float(v) if Z.ndim == 1 else np.full(Z.shape[0], float(v)) for n, v in self.values.items()}
        for j, n in enumerate(self.free):
            vals[n] = Z[..., j]
        return vals

    def assemble(self, Z):
        """States ``x`` (..., nx), inputs ``u`` (..., nu) and kinematic quantities for ``Z`` (..., n)."""
        v = self.expand(Z)
        dyn = self.dyn
        V, al, be, ph = v["airspeed"], v["alpha"], v["beta"], v["phi"]
        th = theta_from_gamma(v["gamma"], al, be, ph)
        ps = np.full(np.shape(V), self.heading)
        omega = np.stack(np.broadcast_arrays(*rot.body_rates_from_euler_rates(ph, th, 0.0, v["pitch_rate"],
                                                                                 v["turn_rate"])), axis=-1)
        vb = rot.body_velocity(V, al, be)
        C = rot.dcm_from_euler(ph, th, ps)
        if self.wind is not None:
            vb = vb + np.einsum("...ij,j->...i", C, self.wind)
        x = dyn.layout.state(vb, omega, ph, th, ps, np.broadcast_to(self.position, vb.shape))
        u = np.empty(np.shape(V) + (dyn.nu,))
        for i, name in enumerate(self.input_names):
            u[..., i] = v[name]
        for i in self.tied:
            u[..., i] = v["throttle"]
        if self.actuated:  # actuator states rest at their command
            x = np.concatenate([x, u[..., self.actuated]], axis=-1)
        return x, u, {"theta": th, "psi": ps, "C": C, "omega": omega, "vb": vb, "alpha": al}

    def residuals(self, Z, *, raw: bool = False):
        """Scaled residuals (..., n_eq); with ``raw`` also the unscaled ones, x, u and the kinematics."""
        x, u, kin = self.assemble(Z)
        xdot = self.dyn.derivatives(0.0, x, u)
        acc = xdot[..., 0:3]
        if self.wind is not None:  # steady relative to the air mass: s_dot = v_dot + omega x (C_bn W)
            acc = acc + np.cross(kin["omega"], np.einsum("...ij,j->...i", kin["C"], self.wind))
        parts = [acc, xdot[..., 3:6]]
        if self.targets:
            f = xdot[..., 0:3] + np.cross(kin["omega"], kin["vb"]) - self.g * kin["C"][..., :, 2]
            nx, ny, nz = f[..., 0] / G0, f[..., 1] / G0, -f[..., 2] / G0
            al = kin["alpha"]
            quantities = {"load_factor": np.sin(al) * nx + np.cos(al) * nz, "ny": ny, "nz": nz,
                          "climb_rate": -xdot[..., self.dyn.layout.position][..., 2], "theta": kin["theta"]}
            parts.append(np.stack(np.broadcast_arrays(*(quantities[k] - t for k, t in self.targets.items())),
                                  axis=-1))
        r_raw = np.concatenate(parts, axis=-1)
        r = r_raw * self.eq_scale
        r = np.where(np.isfinite(r), r, 1e6)
        if raw:
            return r, r_raw, x, u, kin
        return r

    def jacobian(self, z):
        """(r(z), J) by central differences in one vectorized call (one-sided at bounds)."""
        n = len(z)
        h = self.fd_step
        plus, minus = z + h, z - h
        fwd = minus < self.lo
        bwd = plus > self.hi
        plus = np.where(bwd, z, plus)
        minus = np.where(fwd, z, minus)
        Z = np.tile(z, (2 * n + 1, 1))
        idx = np.arange(n)
        Z[1 + idx, idx] = plus
        Z[1 + n + idx, idx] = minus
        R = self.residuals(Z)
        J = (R[1:n + 1] - R[n + 1:]).T / (plus - minus)
        return R[0], J


# ----------------------------------------------------------------------------- solvers
def _interior(problem: _Problem, z):
    span = problem.hi - problem.lo
    margin = np.minimum(1e-9 * span, 1e-10 * np.maximum(problem.typical, 1.0))
    return np.clip(z, problem.lo + margin, problem.hi - margin)


def _record(history: list, method: str, problem: _Problem, r):
    k = int(np.argmax(np.abs(r)))
    history.append(TrimIteration(len(history), method, float(np.linalg.norm(r)), float(abs(r[k])),
                                 problem.equations[k]))


def _newton(problem: _Problem, z0, *, tol: float, max_iterations: int, history: list):
    """Newton's method with box projection and a backtracking line search. The full step's
    residual comes with its Jacobian in one vectorized call (it is accepted almost always);
    shorter steps are tried one by one. Returns (z, converged)."""
    z = np.clip(z0, problem.lo, problem.hi)
    r, J = problem.jacobian(z)
    _record(history, "newton", problem, r)
    for _ in range(max_iterations):
        if np.max(np.abs(r)) < tol:
            return z, True
        norm = np.linalg.norm(r)
        try:
            dz = np.linalg.solve(J, -r)
        except np.linalg.LinAlgError:
            dz = np.linalg.lstsq(J, -r, rcond=None)[0]
        zn = np.clip(z + dz, problem.lo, problem.hi)
        rn, Jn = problem.jacobian(zn)
        t = 1.0
        while np.linalg.norm(rn) >= (1.0 - 1e-4 * t) * norm and t > 1.0 / 64:
            t *= 0.5
            zn = np.clip(z + t * dz, problem.lo, problem.hi)
            rn, Jn = problem.residuals(zn), None
        if np.linalg.norm(rn) >= (1.0 - 1e-4 * t) * norm or np.array_equal(zn, z):
            break  # no descent along the Newton direction: stalled at a bound or an infeasible request
        z, r = zn, rn
        J = Jn if Jn is not None else problem.jacobian(z)[1]
        _record(history, "newton", problem, r)
    return z, bool(np.max(np.abs(r)) < tol)


def _least_squares(kind: str):
    def solve(problem: _Problem, z0, *, tol: float, max_iterations: int, history: list):
        def fun(z):
            r = problem.residuals(z)
            _record(history, kind, problem, r)
            return r

        def jac(z):
            return problem.jacobian(z)[1]

        res = least_squares(fun, _interior(problem, z0), jac=jac, bounds=(problem.lo, problem.hi),
                            x_scale=0.1 * problem.typical, method=kind, ftol=1e-15, xtol=1e-15, gtol=1e-15,
                            max_nfev=max(10, 3 * max_iterations))
        r = problem.residuals(res.x)
        return res.x, bool(np.max(np.abs(r)) < tol)
    return solve


def _auto(problem: _Problem, z0, *, tol: float, max_iterations: int, history: list):
    z, ok = _newton(problem, z0, tol=tol, max_iterations=max_iterations, history=history)
    if ok:
        return z, True
    return _least_squares("trf")(problem, z, tol=tol, max_iterations=max_iterations, history=history)


#: Trim solvers by name: ``solve(problem, z0, *, tol, max_iterations, history) -> (z, converged)``.
METHODS: dict[str, Callable] = {"auto": _auto, "newton": _newton, "trf": _least_squares("trf"),
                                "dogbox": _least_squares("dogbox")}


# ----------------------------------------------------------------------------- the request
def _angle(name: str, value, *, limit: float = math.pi) -> float:
    x = check_finite(name, value)
    if abs(x) > limit:
        raise InputError(f"{name} must be an angle in radians within ±{limit:.4g}, got {x!r} "
                         f"({math.degrees(x):.4g} deg); convert degrees with math.radians")
    return x


def _speed_text(V: float) -> str:
    return f"{V:.4g} m/s ({V / KT:.4g} kt)"


def _true_airspeed(dyn, altitude, airspeed, eas, cas, mach) -> float:
    given = {k: v for k, v in (("airspeed", airspeed), ("eas", eas), ("cas", cas), ("mach", mach)) if v is not None}
    if len(given) > 1:
        raise InputError(f"give one speed: airspeed (TAS), eas, cas or mach; got {sorted(given)}")
    if not given:
        return float(dyn.reference.airspeed)
    (kind, value), = given.items()
    value = check_finite(kind, value, positive=True, fix="speeds are in m/s (Mach dimensionless)")
    if kind == "airspeed":
        return value
    if kind == "mach":
        return value * float(atmosphere(altitude).speed_of_sound)
    if kind == "eas":
        rho = float(atmosphere(altitude).density) * dyn.density_ratio
        return value / math.sqrt(rho / airdata.RHO_SL)
    return float(airdata.tas_from_cas(value, altitude))


def _names_check(kind: str, names, valid) -> None:
    bad = sorted(set(names) - set(valid))
    if bad:
        raise InputError(f"{kind}: unknown name(s) {bad}; valid names are {sorted(valid)}")


def trim(dynamics, *, altitude: float | None = None, airspeed: float | None = None, eas: float | None = None,
         cas: float | None = None, mach: float | None = None, gamma: float | None = None,
         climb_rate: float | None = None, bank: float | None = None, turn_rate: float | None = None,
         load_factor: float | None = None, pull_up_load_factor: float | None = None,
         sideslip: float | None = None, heading: float = 0.0, free: Sequence[str] | None = None,
         fixed: Mapping[str, float] | None = None, targets: Mapping[str, float] | None = None,
         bounds: Mapping[str, tuple] | None = None, x_guess=None, method: str = "auto",
         tolerance: float = 1e-10, max_iterations: int = 50, check: bool = True) -> TrimResult:
    """Steady flight of ``dynamics`` (see the module doc for variables, targets and scaling).

    Flight: ``altitude`` [m] (default: the reference); one speed ``airspeed`` (TAS), ``eas``,
    ``cas`` [m/s] or ``mach`` (default: the reference airspeed); ``gamma`` [rad] or
    ``climb_rate`` [m/s] (default level); at most one of ``bank`` [rad], ``turn_rate``
    [rad/s], ``load_factor`` [-] (steady turn, coordinated ``ny = 0`` unless ``sideslip``
    is given) and ``pull_up_load_factor`` [-] (wings-level pull-up); ``sideslip`` [rad]
    (straight flight: steady sideslip, bank solved); ``heading`` [rad].

    General form: ``fixed`` maps variables (flight variables or inputs) to values
    (``theta`` too: it becomes a target and gamma is solved),
    ``free`` names exactly the variables to solve for (default: the case's natural set:
    alpha, the controls and the lateral unknowns), ``targets`` adds equations
    (:data:`TARGETS`), ``bounds`` overrides :data:`DEFAULT_BOUNDS` or control limits.
    ``theta`` in ``free`` means ``gamma`` (theta follows from gamma, alpha, beta, phi).
    The free variables must be as many as the equations (6 + targets).
    ``x_guess``: a :class:`TrimResult` or a mapping of variable values to start from.
    ``method``: a key of :data:`METHODS`. ``tolerance``: on the scaled residuals.
    ``check``: raise :class:`TrimError` (``.result`` holds the failed result) when the
    trim fails; with ``check=False`` the failed :class:`TrimResult` is returned.
    """
    dyn = dynamics
    if getattr(dyn, "turbulence", None) is not None:
        dyn = copy.copy(dyn)
        dyn.turbulence = None  # trim the mean flow
    if method not in METHODS:
        raise InputError(f"method must be one of {sorted(METHODS)}, got {method!r}")
    tol = check_finite("tolerance", tolerance, positive=True)
    altitude = float(dyn.reference.altitude) if altitude is None else check_finite("altitude", altitude)
    if not ALTITUDE_MIN <= altitude <= ALTITUDE_MAX:
        raise InputError(f"altitude {altitude:.6g} m is outside the US 1976 atmosphere "
                         f"({ALTITUDE_MIN:.0f} .. {ALTITUDE_MAX:.0f} m)")
    V = _true_airspeed(dyn, altitude, airspeed, eas, cas, mach)
    heading = _angle("heading", heading, limit=2 * math.pi)
    inputs = tuple(dyn.input_names)
    per_engine = getattr(dyn, "throttle_inputs", "common") == "per_engine"
    failed = _failed_engines(dyn)
    throttle_names = inputs[3:]
    live = [i for i, n in enumerate(throttle_names) if not (per_engine and i in failed)]
    all_names = tuple(FLIGHT_VARIABLES) + inputs + (("throttle",) if per_engine else ())
    fixed = dict(fixed or {})
    user_targets = dict(targets or {})
    # theta follows from gamma (rate-of-climb constraint): a free theta is a free gamma, a fixed
    # theta is a theta target with gamma free
    if free is not None:
        free = ["gamma" if n == "theta" else n for n in free]
    theta_fixed = "theta" in fixed
    if theta_fixed:
        user_targets["theta"] = fixed.pop("theta")
    _names_check("fixed", fixed, all_names)
    _names_check("targets", user_targets, TARGETS)
    if bounds is not None:
        _names_check("bounds", bounds, all_names)

    # ---- the case: fixed values, free variables, targets, words for messages
    ref = dyn.reference
    values = {"airspeed": V, "alpha": ref.alpha, "beta": 0.0, "phi": 0.0, "gamma": 0.0, "turn_rate": 0.0,
              "pitch_rate": 0.0}
    for i, name in enumerate(inputs):
        values[name] = ref.throttle if i >= 3 else 0.0
    if per_engine:
        values["throttle"] = ref.throttle
        for i in failed:
            values[throttle_names[i]] = 0.0
    case_free = ["alpha", "elevator", "aileron", "rudder"] + (["throttle"] if per_engine or "throttle" in inputs
                                                              else [])
    case_targets: dict[str, float] = {}
    words = []  # the request, in words, for messages
    if gamma is not None and climb_rate is not None:
        raise InputError("give gamma or climb_rate, not both")
    if climb_rate is not None:
        cr = check_finite("climb_rate", climb_rate)
        if abs(cr) >= V:
            raise InputError(f"climb_rate {cr:.4g} m/s must be smaller in magnitude than the airspeed {V:.4g} m/s")
        case_free.append("gamma")
        case_targets["climb_rate"] = cr
        values["gamma"] = math.asin(cr / V)
        path = f"climbing at {cr:.4g} m/s" if cr >= 0 else f"descending at {-cr:.4g} m/s"
    else:
        values["gamma"] = 0.0 if gamma is None else _angle("gamma", gamma, limit=math.pi / 2)
        g_deg = math.degrees(values["gamma"])
        path = "level" if g_deg == 0 else (f"climbing at {g_deg:.3g} deg" if g_deg > 0 else
                                           f"descending at {-g_deg:.3g} deg")
    turn_specs = {k: v for k, v in (("bank", bank), ("turn_rate", turn_rate), ("load_factor", load_factor),
                                    ("pull_up_load_factor", pull_up_load_factor)) if v is not None}
    if len(turn_specs) > 1:
        raise InputError(f"give at most one of bank, turn_rate, load_factor, pull_up_load_factor; "
                         f"got {sorted(turn_specs)}")
    if load_factor is not None and check_finite("load_factor", load_factor) == 1.0:
        turn_specs = {}  # n = 1 is straight flight
    if "pull_up_load_factor" in turn_specs:
        n = check_finite("pull_up_load_factor", pull_up_load_factor)
        values["pitch_rate"] = (n - math.cos(values["gamma"])) * G0 / V
        values["beta"] = 0.0 if sideslip is None else _angle("sideslip", sideslip, limit=math.pi / 2)
        case_free += ["pitch_rate", "phi"]
        case_targets["load_factor"] = n
        words.append(f"a {n:.3g} g pull-up ({{path}})")
    elif turn_specs:
        if sideslip is None:  # coordinated: ball centred
            case_free.append("beta")
            case_targets["ny"] = 0.0
        else:
            values["beta"] = _angle("sideslip", sideslip, limit=math.pi / 2)
        if bank is not None:
            values["phi"] = _angle("bank", bank, limit=math.radians(89.0))
            values["turn_rate"] = G0 * math.tan(values["phi"]) / V
            case_free.append("turn_rate")
            words.append(f"a {math.degrees(values['phi']):.3g} deg banked turn ({{path}})")
        elif turn_rate is not None:
            values["turn_rate"] = check_finite("turn_rate", turn_rate)
            values["phi"] = math.atan(V * values["turn_rate"] / G0)
            case_free.append("phi")
            words.append(f"a {math.degrees(values['turn_rate']):.3g} deg/s turn ({{path}})")
        else:
            n = load_factor
            if abs(n) < 1.0 and values["gamma"] == 0.0:
                raise InputError(f"load_factor {n:.4g}: a level turn needs n >= 1 (n = 1/cos(bank)); "
                                 "for n < 1 use pull_up_load_factor (a push-over) or a descending turn")
            values["phi"] = math.acos(min(1.0, 1.0 / abs(n))) if abs(n) >= 1.0 else 0.1
            values["turn_rate"] = G0 * math.tan(values["phi"]) / V
            case_free += ["phi", "turn_rate"]
            case_targets["load_factor"] = n
            words.append(f"a {n:.3g} g turn ({{path}})")
        if sideslip is not None:
            words.append(f"sideslip {math.degrees(values['beta']):.3g} deg")
    elif sideslip is not None:  # straight flight: sideslip given, bank solved
        values["beta"] = _angle("sideslip", sideslip, limit=math.pi / 2)
        case_free.append("phi")
        words.append(f"a steady {math.degrees(values['beta']):.3g} deg sideslip ({{path}})")
    else:  # straight flight: zero sideslip (bank solved), or a fixed bank (sideslip solved)
        case_free.append("beta" if "phi" in fixed else "phi")
        words.append("{straight}")
    if failed:
        words.append(f"engine(s) {', '.join(str(i + 1) for i in sorted(failed))} out")

    # ---- user overrides
    if theta_fixed and gamma is None and climb_rate is None and "gamma" not in fixed:
        case_free.append("gamma")
    for name, val in fixed.items():
        values[name] = check_finite(f"fixed[{name!r}]", val)
        if name in case_free:
            case_free.remove(name)
    free_names = list(case_free if free is None else free)
    if free is not None:
        _names_check("free", free_names, all_names)
        clash = sorted(set(free_names) & set(fixed))
        if clash:
            raise InputError(f"{clash} are both fixed and free; remove them from one of the two")
    if per_engine:
        free_names = [n for n in free_names if not (n in throttle_names and throttle_names.index(n) in failed)]
    tied = [3 + i for i in live if throttle_names[i] not in fixed and throttle_names[i] not in free_names] \
        if per_engine and "throttle" in free_names + list(fixed) else []
    all_targets = {**case_targets, **{k: check_finite(f"targets[{k!r}]", v) for k, v in user_targets.items()}}
    if "gamma" in free_names and "climb_rate" not in all_targets:
        path = "flight-path angle solved"
    straight = "level flight" if path == "level" else f"straight flight, {path}"
    words = [w.format(path=path, straight=straight) for w in words]
    request = f"{', '.join(words)} at {_speed_text(V)}, altitude {altitude:.5g} m ({altitude / FT:.5g} ft)"
    n_eq = 6 + len(all_targets)
    if len(free_names) != n_eq:
        more = len(free_names) - n_eq
        hint = (f"fix {more} of them (fixed={{...}}) or add {more} target(s)" if more > 0 else
                f"free {-more} more variable(s) among "
                f"{sorted(set(all_names) - set(free_names) - set(fixed))}")
        raise InputError(f"trim of {request}: {len(free_names)} free variables {free_names} for {n_eq} equations "
                         f"{list(EQUATIONS) + list(all_targets)}; {hint}")
    all_bounds = dict(DEFAULT_BOUNDS)
    lim = dyn.limits
    for name in inputs:
        all_bounds[name] = lim.throttle if name.startswith("throttle") else getattr(lim, name)
    all_bounds["throttle"] = lim.throttle
    for name, b in (bounds or {}).items():
        lo, hi = (check_finite(f"bounds[{name!r}]", v) for v in b)
        if not lo < hi:
            raise InputError(f"bounds[{name!r}] must be (low, high) with low < high, got {b!r}")
        all_bounds[name] = (lo, hi)

    # ---- initial guess
    if x_guess is not None:
        guess = x_guess.variables | x_guess.controls if isinstance(x_guess, TrimResult) else dict(x_guess)
        for name in free_names:
            if name in guess:
                values[name] = float(guess[name])
    problem = _Problem(dyn, altitude=altitude, heading=heading, values=values, free=free_names,
                       targets=all_targets, bounds=all_bounds, tied_throttles=tied)
    z0 = np.array([values[n] for n in free_names], dtype=float)
    z0 = np.clip(z0, problem.lo, problem.hi)
    history: list[TrimIteration] = []
    z, converged = METHODS[method](problem, z0, tol=tol, max_iterations=max_iterations, history=history)
    result = _result(problem, z, converged, tol, method, history, request, dyn, failed)
    if check:
        result.raise_if_failed()
    return result


def _failed_engines(dyn) -> set[int]:
    engines = getattr(dyn.propulsion, "engines", ())
    return {i for i, e in enumerate(engines) if getattr(e, "failed", False)}


# ----------------------------------------------------------------------------- outcome
def _result(problem: _Problem, z, converged: bool, tol: float, method: str, history, request: str, dyn,
            failed) -> TrimResult:
    r, r_raw, x, u, kin = problem.residuals(z, raw=True)
    vals = {k: float(v) for k, v in problem.expand(z).items()}
    vals["theta"], vals["psi"] = float(kin["theta"]), float(kin["psi"])
    residual_units = {k: EQUATIONS[k][0] for k in EQUATIONS} | {k: TARGETS[k][0] for k in problem.targets}
    residuals = dict(zip(problem.equations, (float(v) for v in r_raw)))
    near = 1e-7 * np.maximum(problem.typical, 1e-3)
    saturated = tuple((n, "lower" if z[j] - problem.lo[j] <= near[j] else "upper")
                      for j, n in enumerate(problem.free)
                      if min(z[j] - problem.lo[j], problem.hi[j] - z[j]) <= near[j])
    finite = bool(np.all(np.isfinite(x)) and np.isfinite(vals["theta"]))
    ok, reason = dyn.validity(x, u)
    success = bool(converged and finite and bool(ok) and np.max(np.abs(r)) < tol)
    warnings: list[str] = []
    if success:
        message = (f"trimmed: {request}; max scaled residual {np.max(np.abs(r)):.2g} after {len(history)} "
                   f"iterations ({method})")
        warnings = _warnings(problem, vals, saturated, dyn)
    elif not finite:
        message = (f"trim of {request} failed: no attitude gives the flight-path angle "
                   f"{math.degrees(vals['gamma']):.3g} deg at alpha {math.degrees(vals['alpha']):.3g} deg, "
                   f"beta {math.degrees(vals['beta']):.3g} deg, bank {math.degrees(vals['phi']):.3g} deg")
    elif not bool(ok):
        message = f"trim of {request} failed: the state left the model's domain ({np.asarray(reason).item()})"
    else:
        message = _diagnose(problem, z, r, r_raw, saturated, vals, request, dyn, failed)
    return TrimResult(success, message, x, u, tuple(dyn.state_names), tuple(dyn.input_names), vals,
                      problem.free, dict(problem.targets), residuals, residual_units, float(np.max(np.abs(r))),
                      tuple(history), saturated, tuple(warnings), method, request, problem.altitude, dyn)


def _warnings(problem: _Problem, vals, saturated, dyn) -> list[str]:
    out = []
    aero = dyn.aero
    if hasattr(aero, "alpha_reference") and hasattr(aero, "derivatives"):
        da = vals["alpha"] - aero.alpha_reference
        if abs(da) > math.radians(10.0):
            out.append(f"alpha is {math.degrees(da):+.3g} deg from the reference condition's: the derivative model "
                       "is linear in alpha (no stall); check the result against data")
        ratio = vals["airspeed"] / aero.airspeed
        if abs(ratio - 1.0) > 0.3:
            out.append(f"the airspeed is {ratio:.3g} times the reference condition's: the derivative model "
                       "extrapolates its speed derivatives linearly")
        mach = vals["airspeed"] / float(atmosphere(problem.altitude).speed_of_sound)
        if abs(mach - aero.mach) > 0.05 and max(mach, aero.mach) > 0.6:
            out.append(f"Mach {mach:.3g} differs from the reference Mach {aero.mach:.3g}: the derivative "
                       "model holds its derivatives constant through compressibility changes")
    for name, side in saturated:
        out.append(f"{name} is at its {side} bound: the trim holds but leaves no margin on that control")
    lim = dyn.limits
    for name in _SURFACES:
        if name in problem.free and (name, "lower") not in saturated and (name, "upper") not in saturated:
            lo, hi = getattr(lim, name)
            val = vals[name]
            if min(val - lo, hi - val) < 0.05 * (hi - lo):
                out.append(f"{name} {math.degrees(val):.3g} deg is within 5 % of its travel from a limit "
                           f"({math.degrees(lo):.3g} .. {math.degrees(hi):.3g} deg): little control margin")
    return out


def _diagnose(problem: _Problem, z, r, r_raw, saturated, vals, request, dyn, failed) -> str:
    """What cannot be met and why (the message of a failed trim)."""
    order = np.argsort(-np.abs(r))
    unmet = [problem.equations[k] for k in order if abs(r[k]) >= 1e-6 * max(1.0, abs(r[order[0]])) and
             abs(r[k]) > 0][:2]
    V = vals["airspeed"]
    causes = []
    for name, side in saturated:
        j = problem.free.index(name)
        bound = problem.lo[j] if side == "lower" else problem.hi[j]
        causes.append(_cause(problem, name, side, bound, vals, V, dyn, failed, lambda: problem.jacobian(z)[1]))
    unmet_text = "; ".join(
        f"{EQUATIONS[k][1] if k in EQUATIONS else 'the ' + TARGETS[k][1] + ' target'} is not met "
        f"({k} = {r_raw[problem.equations.index(k)]:.3g} {(EQUATIONS.get(k) or TARGETS[k])[0]})" for k in unmet)
    if causes:
        return f"{'; '.join(causes)} -- {unmet_text} (trim of {request})"
    return (f"trim of {request} did not converge: {unmet_text}, with no control or variable at a bound: the "
            "request may be inconsistent (targets that contradict each other, or a free variable that cannot act "
            "on an unmet equation), or the guess is too far; try x_guess=, another method, or fewer targets")


def _cause(problem: _Problem, name, side, bound, vals, V, dyn, failed, jac) -> str:
    deg = math.degrees(bound)
    where = f"{_speed_text(V)} at {problem.altitude:.5g} m"
    n_text = f" at {problem.targets['load_factor']:.3g} g" if "load_factor" in problem.targets else ""
    if name == "elevator":
        J = jac()
        dq = J[problem.equations.index("q_dot"), problem.free.index("elevator")]
        nose_up = (dq < 0) == (side == "lower")
        if nose_up:
            return (f"elevator at its {deg:+.3g} deg limit (full nose-up): the pitching moment cannot be balanced"
                    f"{n_text}: {_speed_text(V)} is below the trimmable speed for this CG")
        return (f"elevator at its {deg:+.3g} deg limit (full nose-down): the pitching moment cannot be balanced: "
                f"{_speed_text(V)} is above the trimmable speed for this CG (or the CG is too far aft)")
    if name.startswith("throttle"):
        thrust = _thrust(dyn, problem, vals)
        if side == "upper":
            deficit = _axial_deficit(problem, vals)
            need = f", about {thrust + deficit:.4g} N needed" if math.isfinite(deficit) and deficit > 0 else ""
            what = _maneuver(problem, vals)
            return (f"throttle at its maximum ({bound:.3g}): thrust insufficient for {what} at this altitude "
                    f"({problem.altitude:.5g} m): full throttle gives {thrust:.4g} N{need}")
        return (f"throttle at idle ({bound:.3g}): even idle thrust ({thrust:.4g} N) is more than "
                f"{_maneuver(problem, vals)} allows at {_speed_text(V)}: descend more steeply, fly faster "
                "or add drag")
    if name == "alpha":
        if side == "upper":
            return (f"angle of attack at its {deg:.3g} deg bound: the lift needed{n_text} at {_speed_text(V)} is "
                    "not available within the model's range (speed too low or load factor too high)")
        return (f"angle of attack at its {deg:.3g} deg bound: the (negative) lift needed{n_text} at "
                f"{_speed_text(V)} is not available within the model's range")
    if name in ("aileron", "rudder"):
        axis = "rolling" if name == "aileron" else "yawing"
        if failed:
            engines = ", ".join(str(i + 1) for i in sorted(failed))
            why = (f"the {axis} moment of the asymmetric thrust (engine(s) {engines} out) exceeds the control "
                   f"power at {where}: below the minimum control speed for this configuration, or fly with some "
                   "bank towards the live engines")
        elif vals["beta"] and "beta" not in problem.free:
            why = f"the {math.degrees(vals['beta']):.3g} deg sideslip asks for more {name} than it has"
        elif vals["turn_rate"]:
            why = f"the {axis} moment in the turn at {where} exceeds the {name}'s power"
        else:
            why = f"the {axis} moment cannot be balanced at {where}"
        return f"{name} at its {deg:+.3g} deg limit: {why}"
    if name == "phi":
        return (f"bank angle at its {deg:+.3g} deg bound: the turn or side force asked for needs more bank")
    if name == "beta":
        return f"sideslip at its {deg:+.3g} deg bound: the side force and yawing moment cannot be balanced"
    if name == "gamma":
        return f"flight-path angle at its {deg:+.3g} deg bound: no steeper flight path balances the forces"
    if name == "airspeed":
        return f"airspeed at its {bound:.4g} m/s bound"
    unit = FLIGHT_VARIABLES.get(name, ("",))[0]
    return f"{name} at its {side} bound ({bound:.4g} {unit})"


def _maneuver(problem: _Problem, vals) -> str:
    g = vals["gamma"]
    if "climb_rate" in problem.targets:
        return f"a climb at {problem.targets['climb_rate']:.4g} m/s"
    if g > 0:
        return f"a {math.degrees(g):.3g} deg climb"
    if g < 0:
        return f"a {math.degrees(-g):.3g} deg descent"
    if "load_factor" in problem.targets:
        return f"a {problem.targets['load_factor']:.3g} g manoeuvre"
    return "level flight"


def _thrust(dyn, problem: _Problem, vals) -> float:
    x, u, _ = problem.assemble(np.array([vals[n] for n in problem.free]))
    try:
        return float(dyn.outputs(0.0, x, u)["thrust"])
    except Exception:  # noqa: BLE001 - a diagnosis must not fail
        return math.nan


def _axial_deficit(problem: _Problem, vals) -> float:
    """Force [N] missing along the flight path at the final point (m times the deceleration)."""
    z = np.array([vals[n] for n in problem.free])
    x, u, kin = problem.assemble(z)
    xdot = problem.dyn.derivatives(0.0, x, u)
    vb = kin["vb"]
    V = float(np.linalg.norm(vb))
    vdot_along = float(np.dot(xdot[0:3], vb) / V)
    return -float(np.mean(problem.dyn.mass_properties.mass)) * vdot_along


# ----------------------------------------------------------------------------- named cases
def trim_level(dynamics, *, altitude: float | None = None, airspeed: float | None = None, **kwargs) -> TrimResult:
    """Straight, level, unaccelerated flight at ``altitude`` [m] and ``airspeed`` [m/s TAS]
    (or ``eas=``, ``cas=``, ``mach=``); other keywords as :func:`trim`."""
    return trim(dynamics, altitude=altitude, airspeed=airspeed, gamma=0.0, **kwargs)


def trim_climb(dynamics, *, gamma: float | None = None, climb_rate: float | None = None, **kwargs) -> TrimResult:
    """Straight climb (or descent, negative) at flight-path angle ``gamma`` [rad] or at
    ``climb_rate`` [m/s]; other keywords as :func:`trim`."""
    if (gamma is None) == (climb_rate is None):
        raise InputError("trim_climb needs exactly one of gamma [rad] and climb_rate [m/s]")
    return trim(dynamics, gamma=gamma, climb_rate=climb_rate, **kwargs)


def trim_turn(dynamics, *, bank: float | None = None, turn_rate: float | None = None,
              load_factor: float | None = None, **kwargs) -> TrimResult:
    """Steady coordinated turn (``ny = 0``; or at a given ``sideslip=``) given one of ``bank``
    [rad], ``turn_rate`` [rad/s] (positive right) or ``load_factor`` [-]; level unless
    ``gamma=`` / ``climb_rate=``; other keywords as :func:`trim`."""
    if sum(v is not None for v in (bank, turn_rate, load_factor)) != 1:
        raise InputError("trim_turn needs exactly one of bank [rad], turn_rate [rad/s] and load_factor [-]")
    return trim(dynamics, bank=bank, turn_rate=turn_rate, load_factor=load_factor, **kwargs)


def trim_pull_up(dynamics, *, load_factor: float, **kwargs) -> TrimResult:
    """Wings-level steady pull-up at ``load_factor`` n [-] (the bottom of a loop when level):
    pitch rate ``q = (n - cos(gamma)) g / V``; other keywords as :func:`trim`."""
    return trim(dynamics, pull_up_load_factor=load_factor, **kwargs)


def trim_sideslip(dynamics, *, sideslip: float, **kwargs) -> TrimResult:
    """Straight steady sideslip at ``sideslip`` [rad] (positive: wind from the right): the
    aileron, rudder and bank that hold it; other keywords as :func:`trim`."""
    return trim(dynamics, sideslip=_angle("sideslip", sideslip, limit=math.pi / 2), **kwargs)


def trim_engine_out(dynamics, *, engines_out: Sequence[int], sideslip: float | None = None,
                    bank: float | None = None, throttle: float | None = None, **kwargs) -> TrimResult:
    """Straight flight with the engines at indices ``engines_out`` (0-based) failed.

    The asymmetric thrust is balanced by rudder, aileron and bank: at zero sideslip
    (default, bank solved), at a given ``sideslip`` [rad] (bank solved) or at a given
    ``bank`` [rad] (sideslip solved; e.g. 5 deg towards the live engines, 14 CFR 25.149).
    ``throttle`` [-]: fixed throttle of the live engines, the flight-path angle is then
    solved (a drift-down); by default the throttle is solved for level flight. The engine-out
    model is ``dynamics.with_engines_out(*engines_out)``
    (:meth:`phugoid.dynamics.AircraftDynamics.with_engines_out`); it is the result's
    ``dynamics``. Other keywords as :func:`trim`.
    """
    indices = tuple(int(i) for i in engines_out)
    if not indices:
        raise InputError("engines_out must name at least one engine index (0-based)")
    n_engines = getattr(dynamics.propulsion, "n_engines", None)
    if n_engines is not None and len(set(indices)) >= n_engines:
        raise InputError(f"engines_out {list(indices)} fails every engine of {dynamics.propulsion!r}: that is a "
                         "glide; use trim(..., fixed={'throttle': 0}, free=[..., 'gamma'])")
    dyn = dynamics.with_engines_out(*indices)
    fixed = dict(kwargs.pop("fixed", {}) or {})
    if sideslip is not None and bank is not None:
        raise InputError("give sideslip or bank for the engine-out trim, not both")
    if bank is not None:
        fixed["phi"] = _angle("bank", bank, limit=math.radians(89.0))
    extra_free = []
    if throttle is not None:
        fixed["throttle"] = check_finite("throttle", throttle)
        extra_free.append("gamma")
    free = kwargs.pop("free", None)
    if free is None and extra_free:
        lateral = ["beta"] if bank is not None else ["phi"]
        free = ["alpha", "elevator", "aileron", "rudder"] + lateral + extra_free
    return trim(dyn, sideslip=sideslip, fixed=fixed, free=free, **kwargs)
