"""Declaring an overhead contact line (a catenary) and the pantographs that run along it (SI units: m, N, kg, Pa,
N/m, N·s/m, s): the core expands a line into ordinary beams, springs, loads and joints named after it and finds its
droppers' lengths by statics, and a pantograph into bodies, drivers, springs, a load and a point contact
(``CatenarySpec`` and ``PantographSpec`` in the core's model description; docs/catenary.md)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from flexmbd.model.declarations import Declarations, plain
from flexmbd.model.sections import Material, Section


@dataclass(frozen=True)
class Wire:
    """A wire of the line: ``tension`` T [N] held by a balance weight, its ``section`` and ``material`` (ρA its line
    mass, EI its bending stiffness), Kelvin–Voigt ``damping_beta`` [s] and the mass of a dropper's clamp on it
    ``clamp_mass`` [kg]."""

    tension: float
    section: Section
    material: Material
    damping_beta: float = 0.0
    clamp_mass: float = 0.0

    def to_spec(self) -> dict[str, Any]:
        """The core's description."""
        return {
            "tension": self.tension,
            "youngs_modulus": self.material.youngs_modulus,
            "density": self.material.density,
            "section": self.section.to_spec(),
            "damping_beta": self.damping_beta,
            "clamp_mass": self.clamp_mass,
        }


@dataclass(frozen=True)
class Droppers:
    """The droppers of every span: ``positions`` [m] from the span's first support, one-way springs of
    ``stiffness`` [N/m] in tension (slack, they carry nothing), ``damping`` [N·s/m] and ``mass`` [kg] each, half
    lumped at each end."""

    positions: Sequence[float]
    stiffness: float
    damping: float = 0.0
    mass: float = 0.0

    def to_spec(self) -> dict[str, Any]:
        """The core's description."""
        positions = plain(self.positions)
        return {"positions": positions, "stiffness": self.stiffness, "damping": self.damping, "mass": self.mass}


@dataclass(frozen=True)
class Support:
    """A wire's support between the line's ends: a ``mass`` [kg] lumped on the wire and a vertical ``stiffness``
    [N/m] and ``damping`` [N·s/m] to the ground, preloaded by the force that holds the wire at its height."""

    mass: float = 0.0
    stiffness: float = 0.0
    damping: float = 0.0

    def to_spec(self) -> dict[str, Any]:
        """The core's description."""
        return {"mass": self.mass, "stiffness": self.stiffness, "damping": self.damping}


class Catenaries(Declarations):
    """The ``add_catenary`` and ``add_pantograph`` declarations."""

    def add_catenary(
        self,
        name: str,
        *,
        spans: int,
        span_length: float,
        encumbrance: float,
        contact_wire: Wire,
        messenger: Wire,
        droppers: Droppers,
        presag: float = 0.0,
        start: Sequence[float] = (0.0, 0.0),
        steady_arm: Support | None = None,
        messenger_support: Support | None = None,
        elements_per_interval: int = 4,
        clamp_element_length: float | None = None,
        evaluation_spans: Sequence[int] | None = None,
    ) -> dict[str, Any]:
        """Adds a contact line of ``spans`` spans of ``span_length`` [m] along +x from the contact wire's point
        ``start`` [m] at the first support: the contact wire hung from the ``messenger`` by ``droppers``, the
        messenger ``encumbrance`` [m] above it at the supports. Both wires are held at the first support and
        tensioned by a balance weight at the last (free to move along x there); at the supports between, the
        contact wire hangs on a ``steady_arm`` and the messenger on its ``messenger_support`` (None: held at its
        height). Each wire has ``elements_per_interval`` elements between neighbouring droppers and supports.

        Its droppers' lengths are found so that the static equilibrium under gravity has the contact wire at its
        designed heights, sagging by ``presag`` [m] at mid-span (a parabola over each span), and the line starts in
        that equilibrium: ``assemble().catenaries`` gives each dropper's length, rest length and force and the
        largest height error of the whole line's equilibrium.

        The line's items are named ``NAME.contact_wire`` and ``NAME.messenger`` (beams), ``NAME.dropper.S.J`` (span
        S, dropper J, from 1; springs), ``NAME.steady_arm.K`` and ``NAME.messenger_support.K`` (support K from 0:
        a spring where it has stiffness or damping, a ``.preload`` force) and ``NAME.contact_wire.tension`` …;
        sensors, contacts and loads address them as any other. Its sensors are ``NAME.support.K`` (position [m]),
        ``NAME.clamp_stress.S.J.top|bottom`` and ``NAME.steady_arm_stress.K.top|bottom`` (fibre stress [Pa]).
        Returns the core's description of the line."""
        item = self._add(
            "catenaries",
            {
                "name": name,
                "spans": plain(spans),
                "span_length": plain(span_length),
                "start": plain(start),
                "encumbrance": plain(encumbrance),
                "presag": plain(presag),
                "contact_wire": contact_wire.to_spec(),
                "messenger": messenger.to_spec(),
                "droppers": droppers.to_spec(),
                "steady_arm": (steady_arm or Support()).to_spec(),
                "messenger_support": None if messenger_support is None else messenger_support.to_spec(),
                "elements_per_interval": plain(elements_per_interval),
            }
            | ({} if clamp_element_length is None else {"clamp_element_length": plain(clamp_element_length)})
            | ({} if evaluation_spans is None else {"evaluation_spans": plain(evaluation_spans)}),
        )
        return item

    def add_pantograph(
        self,
        name: str,
        wire: str,
        *,
        start: float,
        speed: float,
        masses: Sequence[float],
        stiffnesses: Sequence[float],
        dampings: Sequence[float],
        static_force: float,
        aerodynamic: Sequence[float] = (0.0, 0.0, 0.0),
        contact_stiffness: float = 5e4,
        contact_damping: float = 0.0,
    ) -> dict[str, Any]:
        """Adds a pantograph running at ``speed`` v [m/s] along the contact ``wire`` (a beam along +x), its head at
        arc length ``start`` [m] at t = 0: lumped ``masses`` m₁ (the head) … m_N [kg] stacked below it, spring i
        (``stiffnesses`` [N/m], ``dampings`` [N·s/m]) joining mass i to mass i + 1 and the last to the base that rides
        along; the uplift F = ``static_force`` F₀ + a v² + b v + c (``aerodynamic`` = (a, b, c)) lifts the lowest
        mass, the masses' weights compensated, so that the head presses the wire with F at standstill, through a
        point contact of ``contact_stiffness`` [N/m] and ``contact_damping`` [N·s/m] (a loss of contact: no force).
        It starts in its own equilibrium on the wire's start shape: ``solve_static()`` lets the wire take the uplift,
        then ``simulate(initial=…)`` runs it at speed.

        Its items are the bodies ``NAME.mass.I`` (I from 1, the head) and ``NAME.base``, their drivers, the springs
        ``NAME.spring.I``, the load ``NAME.uplift`` and the point contact ``NAME.contact``, which a stress sensor may
        follow. It records the sensors ``NAME.contact`` (the contact's gap, forces [N] and arc length [m]) and
        ``NAME.head`` (the head's position [m]). Returns the core's description of the pantograph."""
        return self._add(
            "pantographs",
            {
                "name": name,
                "wire": wire,
                "start": plain(start),
                "speed": plain(speed),
                "masses": plain(masses),
                "stiffnesses": plain(stiffnesses),
                "dampings": plain(dampings),
                "static_force": plain(static_force),
                "aerodynamic": plain(aerodynamic),
                "contact_stiffness": plain(contact_stiffness),
                "contact_damping": plain(contact_damping),
            },
        )
