"""A point pressing a beam where it runs along it (``Model.add_point_contact``, ``[point_contact.NAME]``): a head
pressed up into a tensioned wire against the beam-string's closed form, and a head of negligible mass run along the
wire against the moving force it carries (SI units)."""

from __future__ import annotations

import math

import flexmbd as fm
import numpy as np
import pytest

TENSION, LINE_MASS, EI, E, AREA = 20e3, 1.35, 195.0, 1.2e11, 1.5e-4
SECTION = fm.Section(AREA, EI / E, 0.006, -0.006)
COPPER = fm.Material(youngs_modulus=E, density=LINE_MASS / AREA)


def wire(model: fm.Model, length: float, elements: int) -> None:
    """The contact wire, pinned at both ends and tensioned to T by its pre-strain."""
    model.add_beam("wire", [(0, 0), (length, 0)], elements, SECTION, COPPER, prestrain=TENSION / (E * AREA))
    model.add_pin_to_ground("left", fm.BeamPoint("wire", 0.0))
    model.add_pin_to_ground("right", fm.BeamPoint("wire", length))


def test_a_head_pressed_into_a_tensioned_wire_lifts_it_as_the_beam_string_says() -> None:
    """A head on a vertical guide pushed up by P = 120 N under the middle of a 20 m wire (no gravity), k = 50 kN/m:
    the wire rises by w = P/(2Tλ)(λL/2 − tanh(λL/2)), λ = √(T/EI) (a tensioned beam under a point load), its
    tension T grown by the stretch EA(√((L/2)² + w²) − L/2)/(L/2) of the lifted wire (81 N, 0.4 % of w), and the head
    sits P/k into the wire's surface."""
    length, push, k = 20.0, 120.0, 5e4
    model = fm.Model(gravity=(0.0, 0.0))
    wire(model, length, 80)
    model.add_rigid_body("head", mass=1.0, inertia=1e-3, position=(length / 2, -0.004))  # 2 mm into the wire
    model.add_prismatic("guide", fm.Ground((length / 2, -1.0)), fm.BodyPoint("head"), axis_angle=math.pi / 2)
    model.add_force("push", fm.BodyPoint("head"), (0.0, push))
    model.add_point_contact("shoe", fm.BodyPoint("head"), "wire", fm.Constant(length / 2), stiffness=k)
    model.add_contact_sensor("shoe_state", "shoe")
    model.add_sensor("mid", "position", fm.BeamPoint("wire", length / 2))
    static = model.solve_static()
    rise, tension = 0.0, TENSION
    for _ in range(20):
        tension = TENSION + E * AREA * (math.hypot(length / 2, rise) - length / 2) / (length / 2)
        lam = math.sqrt(tension / EI)
        rise = push / (2 * tension * lam) * (lam * length / 2 - math.tanh(lam * length / 2))
    assert static.sensors["mid_y"] == pytest.approx(rise, rel=2e-4)
    assert static.sensors["shoe_state_normal_force"] == pytest.approx(push, rel=1e-9)
    assert static.sensors["shoe_state_gap"] == pytest.approx(-push / k, rel=1e-6)
    assert static.sensors["shoe_state_arc_length"] == length / 2


def test_a_head_of_negligible_mass_runs_along_the_wire_as_the_force_it_carries() -> None:
    """A 10 g head pushed up by a constant 100 N and run at 40 m/s along a 60 m wire of 240 elements under gravity
    (its suspension as soft as can be: none), against the same wire under a moving force of 100 N: the wire at
    mid-span follows the moving force's within 2e-3 of its swing (3.4e-4 measured), and the contact force is 100 N
    within 1e-3 on average and 0.5 % averaged over 25 ms (0.2 % measured). Its raw value ripples by ±9 %: the head
    on its contact spring (356 Hz) is shaken by the element crossings (160 Hz), where the wire's curvature jumps;
    EN 50318 filters the contact force at 20 Hz."""
    length, push, speed, x0 = 60.0, 100.0, 40.0, 10.0
    runs = {}
    for carrier in ("head", "force"):
        model = fm.Model()
        wire(model, length, 240)
        drive = fm.Linear(speed, offset=x0)
        if carrier == "head":
            model.add_rigid_body("head", mass=0.01, inertia=1e-6, position=(x0, -0.004), velocity=(speed, 0.0, 0.0))
            model.add_prescribed_motion("run", "head", x=drive, theta=fm.Constant(0.0))
            model.add_force("push", fm.BodyPoint("head"), (0.0, push + 0.01 * 9.81))
            model.add_point_contact("shoe", fm.BodyPoint("head"), "wire", drive, stiffness=5e4)
            model.add_contact_sensor("shoe_state", "shoe")
        else:
            model.add_moving_force("push", "wire", drive, (0.0, push))
        model.add_sensor("mid", "position", fm.BeamPoint("wire", length / 2))
        static = model.solve_static()
        runs[carrier] = model.simulate(0.8, fm.SolverOptions(dt=5e-4, output_interval=5e-4), initial=static)
    head, force = runs["head"], runs["force"]
    swing = np.ptp(force.sensors["mid_y"])
    assert np.max(np.abs(head.sensors["mid_y"] - force.sensors["mid_y"])) < 2e-3 * swing
    contact = head.sensors["shoe_state_normal_force"]
    assert contact.mean() == pytest.approx(push, rel=1e-3)
    window = 50  # outputs, 25 ms
    averaged = np.convolve(contact, np.ones(window) / window, mode="valid")
    assert np.max(np.abs(averaged - push)) < 5e-3 * push
